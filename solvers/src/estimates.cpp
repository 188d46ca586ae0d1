#include "granet/solvers/estimates.hpp"

#include <cmath>

namespace granet::solvers {

ClosedFormEstimates closed_form_estimates(const Packing& packing, const network::ContactNetwork& network,
                                          const network::StateSummary& s) {
  ClosedFormEstimates e;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::size_t nb = network.backbone.size();
  if (nb == 0 || !(s.pressure > 0.0)) {
    e = {nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan, nan};
    return e;
  }
  const Material& material = packing.material;
  const double alpha = material.stiffness_ratio(), e_tilde = material.effective_modulus();
  // Diameter moments over all grains.
  double d1 = 0, d3 = 0;
  for (double d : packing.diameter) {
    d1 += d;
    d3 += d * d * d;
  }
  d1 /= static_cast<double>(packing.n_grains());
  d3 /= static_cast<double>(packing.n_grains());
  // Contact averages over the backbone.
  double f_mean = 0, f13 = 0, d73 = 0, dm13 = 0;
  Eigen::Vector3d a = Eigen::Vector3d::Zero();
  Eigen::Matrix3d b = Eigen::Matrix3d::Zero();
  for (std::size_t c : network.backbone) f_mean += network.normal_force[c];
  f_mean /= static_cast<double>(nb);
  double z53 = 0;
  for (std::size_t c : network.backbone) {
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
  e.c11 = e.c0 * ((1 - alpha) * b(0, 0) + alpha * a[0]);
  e.c22 = e.c0 * ((1 - alpha) * 0.5 * (b(1, 1) + b(2, 2)) + alpha * 0.5 * (a[1] + a[2]));
  e.c12 = e.c0 * (1 - alpha) * 0.5 * (b(0, 1) + b(0, 2));
  e.c23 = e.c0 * (1 - alpha) * b(1, 2);
  e.c44 = e.c0 * ((1 - alpha) * b(1, 2) + 0.5 * alpha * 0.5 * (a[1] + a[2]));
  const double a_lateral = 0.5 * (a[1] + a[2]);
  e.c55 = e.c0 * ((1 - alpha) * 0.5 * (b(0, 1) + b(0, 2)) + alpha * a[0] * a_lateral / (a[0] + a_lateral));
  e.c55_affine = e.c0 * ((1 - alpha) * 0.5 * (b(0, 1) + b(0, 2)) + alpha * 0.25 * (a[0] + a_lateral));
  e.bulk = e.c0 * e.z13 / 9.0;
  e.proportional_compliance = 2.0 * std::pow(3.0 * M_PI / z_phi, 2.0 / 3.0) * std::pow(d3, 2.0 / 3.0) * dm13 /
                              std::pow(d1, 5.0 / 3.0) * e.z53_tilde /
                              (std::pow(e_tilde, 2.0 / 3.0) * std::cbrt(s.pressure));
  const double x = s.c2 + s.f2;
  e.k0_first_order = (2.0 - 3.0 * x) / (2.0 + 6.0 * x);
  return e;
}

}  // namespace granet::solvers
