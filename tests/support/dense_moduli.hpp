#pragma once
// An independent dense computation of the moduli for small networks, the reference of the
// solver tests. It re-derives the rigidity matrix from seed eq. (A3) in global coordinates
// (granet's assembly works in each contact's frame), forms K = G^T Kloc G densely and takes
// the Schur complement with a pseudo-inverse of K~ (eigen-decomposition), so the floppy modes
// are handled by a different method than granet's. It works in long double: the pseudo-inverse
// loses about cond(K~) * epsilon, and the reference must be more accurate than what it checks.
#include <Eigen/Dense>

#include "granet/core/matrix6.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"

namespace granet::testing {

struct DenseModuli {
  Matrix6 moduli;  ///< C [Pa]
  Matrix6 voigt;      ///< k / Omega
  int n_zero_modes;   ///< eigenvalues of K~ below 1e-9 of the largest (translations included)
};

inline Eigen::Matrix3d voigt_strain_tensor(const Eigen::Matrix<double, 6, 1>& e) {
  Eigen::Matrix3d eps;
  eps << e[0], e[5] / 2, e[4] / 2, e[5] / 2, e[1], e[3] / 2, e[4] / 2, e[3] / 2, e[2];
  return eps;
}

inline DenseModuli dense_moduli(const Packing& packing, const network::ContactNetwork& net,
                                const network::ContactLawOptions& options) {
  const auto stiffness = network::backbone_stiffnesses(packing, net, options);
  std::vector<long> node(packing.n_grains(), -1);
  long n_nodes = 0;
  for (std::size_t k = 0; k < packing.n_grains(); ++k)
    if (!net.is_rattler[k]) node[k] = n_nodes++;
  const long n = 6 * n_nodes + 6;
  Eigen::MatrixXd k_full = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t b = 0; b < net.backbone.size(); ++b) {
    const network::Contact& c = net.contacts[net.backbone[b]];
    const Eigen::Vector3d nrm = c.normal;
    const Eigen::Matrix3d a = stiffness[b].normal * nrm * nrm.transpose() +
                              stiffness[b].tangential * (Eigen::Matrix3d::Identity() - nrm * nrm.transpose());
    Eigen::MatrixXd d = Eigen::MatrixXd::Zero(3, n);
    const double ri = 0.5 * packing.diameter[c.i], rj = 0.5 * packing.diameter[c.j];
    for (int axis = 0; axis < 3; ++axis) {
      const Eigen::Vector3d unit = Eigen::Vector3d::Unit(axis);
      d.col(6 * node[c.i] + axis) = unit;
      d.col(6 * node[c.j] + axis) = -unit;
      d.col(6 * node[c.i] + 3 + axis) = unit.cross(ri * nrm);  // theta_i x R_i n
      d.col(6 * node[c.j] + 3 + axis) = unit.cross(rj * nrm);  // theta_j x R_j n
    }
    for (int s = 0; s < 6; ++s) {
      Eigen::Matrix<double, 6, 1> e = Eigen::Matrix<double, 6, 1>::Unit(s);
      d.col(6 * n_nodes + s) = voigt_strain_tensor(e) * c.branch;
    }
    k_full += d.transpose() * a * d;
  }
  using MatrixXl = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
  const long m = 6 * n_nodes;
  const MatrixXl kt = k_full.topLeftCorner(m, m).cast<long double>();
  const MatrixXl lt = k_full.topRightCorner(m, 6).cast<long double>();
  const Matrix6 k = k_full.bottomRightCorner(6, 6);
  Eigen::SelfAdjointEigenSolver<MatrixXl> eig(kt);
  const long double cut = 1e-9L * eig.eigenvalues().cwiseAbs().maxCoeff();
  Eigen::Matrix<long double, Eigen::Dynamic, 1> inverse = Eigen::Matrix<long double, Eigen::Dynamic, 1>::Zero(m);
  int zeros = 0;
  for (long q = 0; q < m; ++q) {
    if (eig.eigenvalues()[q] > cut) inverse[q] = 1.0L / eig.eigenvalues()[q];
    else ++zeros;
  }
  const MatrixXl projected = eig.eigenvectors().transpose() * lt;
  const Matrix6 correction = (projected.transpose() * inverse.asDiagonal() * projected).cast<double>();
  const double volume = packing.cell.volume();
  return {(k - correction) / volume, k / volume, zeros};
}

}  // namespace granet::testing
