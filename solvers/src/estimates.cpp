#include "granet/solvers/estimates.hpp"

#include <cmath>
#include <limits>
#include <vector>

namespace granet::solvers {
namespace {

/// Voigt index of the engineering shear strain gamma_bc (b != c): 23 -> 3, 31 -> 4, 12 -> 5.
int shear_index(int b, int c) { return 6 - b - c; }

}  // namespace

ClosedFormEstimates closed_form_estimates(const Packing& packing, const network::ContactNetwork& network,
                                          const network::StateSummary& s) {
  ClosedFormEstimates e;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t nb = s.n_backbone_contacts;  // of the whole network, if this is a part
  if (nb == 0 || !(s.pressure > 0.0) || !(s.stress(0, 0) > 0.0)) {
    e.c0 = e.d_tilde = e.z13 = e.z53_tilde = nan;
    e.voigt.setConstant(nan);
    e.voigt_common_spin.setConstant(nan);
    e.c11 = e.c22 = e.c12 = e.c23 = e.c44 = e.c55 = e.c55_affine = e.bulk = nan;
    e.proportional_compliance = e.k0_first_order = nan;
    return e;
  }
  const Material& material = packing.material;
  const double alpha = material.stiffness_ratio(), e_tilde = material.effective_modulus();
  // Diameter moments over all grains (of a part, its home grains', summed over the ranks).
  double moments[2] = {0.0, 0.0};
  for (std::size_t k = 0; k < packing.n_grains(); ++k) {
    if (!network.is_home(k)) continue;
    const double d = packing.diameter[k];
    moments[0] += d;
    moments[1] += d * d * d;
  }
  network::sum_over_parts(network, moments, 2);
  const double d1 = moments[0] / static_cast<double>(network.n_whole_grains(packing));
  const double d3 = moments[1] / static_cast<double>(network.n_whole_grains(packing));
  // Contact averages over the backbone.
  double f_mean = 0, f13 = 0, d73 = 0, dm13 = 0;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  // A part's contacts are the ones it counts, the sums summed over the ranks.
  std::vector<std::size_t> counted;
  for (std::size_t c : network.backbone)
    if (network.counts(c)) counted.push_back(c);
  for (std::size_t c : counted) f_mean += network.normal_force[c];
  network::sum_over_parts(network, &f_mean, 1);
  f_mean /= static_cast<double>(nb);
  double z53 = 0;
  for (std::size_t c : counted) {
    const network::Contact& contact = network.contacts[c];
    const double f = network.normal_force[c];
    const double fn13 = std::cbrt(f / f_mean);
    f13 += std::cbrt(f);
    const double sum = packing.diameter[contact.i] + packing.diameter[contact.j];
    d73 += 0.25 * sum * sum * std::cbrt(contact.contact_diameter);
    dm13 += 1.0 / std::cbrt(contact.contact_diameter);
    const double rt = f > 0 ? network.tangential_force[c].norm() / f : 0.0;
    z53 += std::pow(f, 5.0 / 3.0) * (1.0 + rt * rt / alpha);
    const Eigen::Vector3d n2 = contact.normal.cwiseProduct(contact.normal);
    a += fn13 * n2;
    b += fn13 * n2 * n2.transpose();
  }
  double sums[16] = {f13, d73, dm13, z53};
  Eigen::Map<Eigen::Vector3d>(sums + 4) = a;
  Eigen::Map<Eigen::Matrix3d>(sums + 7) = b;
  network::sum_over_parts(network, sums, 16);
  f13 = sums[0], d73 = sums[1], dm13 = sums[2], z53 = sums[3];
  a = Eigen::Map<Eigen::Vector3d>(sums + 4);
  b = Eigen::Map<Eigen::Matrix3d>(sums + 7);
  const double count = static_cast<double>(nb);
  a /= count;
  b /= count;
  d73 /= count;
  dm13 /= count;
  e.z13 = (f13 / count) / std::cbrt(f_mean);
  e.z53_tilde = (z53 / count) / std::pow(f_mean, 5.0 / 3.0);
  e.d_tilde = std::pow(d73, 3.0 / 7.0);
  const double z_phi = s.coordination * s.solid_fraction;
  e.c0 = std::pow(3.0, 4.0 / 3.0) / (2.0 * std::pow(M_PI, 2.0 / 3.0)) * std::pow(z_phi, 2.0 / 3.0) * d73 /
         (std::pow(d3, 2.0 / 3.0) * std::cbrt(d1)) * std::pow(e_tilde, 2.0 / 3.0) * std::cbrt(s.pressure);
  for (int p = 0; p < 3; ++p) {
    e.voigt(p, p) = e.c0 * ((1 - alpha) * b(p, p) + alpha * a[p]);  // eq. (29)
    for (int q = p + 1; q < 3; ++q) {
      e.voigt(p, q) = e.voigt(q, p) = e.c0 * (1 - alpha) * b(p, q);  // eq. (30)
      const int g = shear_index(p, q);
      e.voigt(g, g) = e.c0 * ((1 - alpha) * b(p, q) + alpha * 0.25 * (a[p] + a[q]));  // eq. (31)
    }
  }
  e.voigt_common_spin = e.voigt;
  for (int p = 0; p < 3; ++p)
    for (int q = p + 1; q < 3; ++q) {
      const int g = shear_index(p, q);
      e.voigt_common_spin(g, g) = e.c0 * ((1 - alpha) * b(p, q) + alpha * a[p] * a[q] / (a[p] + a[q]));  // eq. (32)
    }
  const Matrix6& v = e.voigt;
  e.c11 = v(0, 0);
  e.c22 = 0.5 * (v(1, 1) + v(2, 2));
  e.c12 = 0.5 * (v(0, 1) + v(0, 2));
  e.c23 = v(1, 2);
  e.c44 = v(3, 3);
  e.c55 = 0.5 * (e.voigt_common_spin(4, 4) + e.voigt_common_spin(5, 5));
  e.c55_affine = 0.5 * (v(4, 4) + v(5, 5));
  e.bulk = e.c0 * e.z13 / 9.0;
  // Eq. (37) is the energy of the trial increments divided by Omega delta^2 P^2 / 2; the measured
  // S_P divides by Omega delta^2 sigma11^2 / 2 (docs/moduli.md derives both).
  const double p_over_s11 = s.pressure / s.stress(0, 0);
  e.proportional_compliance = 2.0 * std::pow(3.0 * M_PI / z_phi, 2.0 / 3.0) * std::pow(d3, 2.0 / 3.0) * dm13 /
                              std::pow(d1, 5.0 / 3.0) * e.z53_tilde /
                              (std::pow(e_tilde, 2.0 / 3.0) * std::cbrt(s.pressure)) * p_over_s11 * p_over_s11;
  e.k0_first_order = s.k0_first_order;
  return e;
}

}  // namespace granet::solvers
