#include "granet/solvers/direct_estimates.hpp"

#include <Eigen/Eigenvalues>
#include <limits>

#include "granet/network/rigidity_block.hpp"

namespace granet::solvers {
namespace {

/// Pseudo-inverse of a symmetric positive semi-definite matrix: a common spin that deforms no
/// contact (all normals parallel to it, e.g. a chain) carries no energy and is left out.
Eigen::Matrix3d pseudo_inverse(const Eigen::Matrix3d& m) {
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(m);
  const double cut = 1e-12 * eig.eigenvalues().cwiseAbs().maxCoeff();
  Eigen::Vector3d inverse = Eigen::Vector3d::Zero();
  for (int k = 0; k < 3; ++k)
    if (eig.eigenvalues()[k] > cut) inverse[k] = 1.0 / eig.eigenvalues()[k];
  return eig.eigenvectors() * inverse.asDiagonal() * eig.eigenvectors().transpose();
}

}  // namespace

DirectEstimates direct_estimates(const Packing& packing, const network::ContactNetwork& net,
                                 const network::ContactLawOptions& options, const Eigen::Matrix3d& stress) {
  DirectEstimates e;
  const auto stiffness = network::backbone_stiffnesses(packing, net, options);
  // Energy of the six strains and a common rotation theta of every grain (theta_i = theta_j),
  // summed over the contacts as in k = G^T Kloc G restricted to these nine unknowns.
  using Matrix9 = Eigen::Matrix<double, 9, 9>;
  Matrix9 energy = Matrix9::Zero();
  double complementary = 0;  // sum_c |F_c|^2 / K_c, normal and tangential parts
  for (std::size_t b = 0; b < net.backbone.size(); ++b) {
    const std::size_t c = net.backbone[b];
    if (!net.counts(c)) continue;  // a part's contacts of other ranks' grains
    const network::Contact& contact = net.contacts[c];
    const network::RigidityBlock block =
        network::rigidity_block(contact, 0.5 * packing.diameter[contact.i], 0.5 * packing.diameter[contact.j]);
    Eigen::Matrix<double, 3, 9> columns;
    columns.leftCols<6>() = block.strain;
    columns.rightCols<3>() = block.grains.block<3, 3>(0, 3) + block.grains.block<3, 3>(0, 9);
    const Eigen::Vector3d local(stiffness[b].normal, stiffness[b].tangential, stiffness[b].tangential);
    energy += columns.transpose() * local.asDiagonal() * columns;
    const double fn = net.normal_force[c];
    complementary += fn * fn / stiffness[b].normal + net.tangential_force[c].squaredNorm() / stiffness[b].tangential;
  }
  network::sum_over_parts(net, energy.data(), 81);
  network::sum_over_parts(net, &complementary, 1);
  const double volume = packing.cell.volume();
  const Matrix6 k = energy.topLeftCorner<6, 6>();
  const Eigen::Matrix<double, 6, 3> coupling = energy.topRightCorner<6, 3>();
  e.voigt = k / volume;
  e.voigt_common_spin = (k - coupling * pseudo_inverse(energy.bottomRightCorner<3, 3>()) * coupling.transpose()) / volume;
  const double sigma11 = stress(0, 0);
  e.reuss_compliance =
      sigma11 > 0.0 ? complementary / (volume * sigma11 * sigma11) : std::numeric_limits<double>::quiet_NaN();
  return e;
}

}  // namespace granet::solvers
