#pragma once
// What `granet info` reports about a packing: density, coordination, stress, fabric,
// anisotropy and equilibrium. Definitions and conventions: docs/info.md, docs/conventions.md.
#include <cstddef>

#include <Eigen/Core>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"

namespace granet::network {

/// Quantities that are undefined for a given network (e.g. the fabric of an empty backbone)
/// are NaN.
struct StateSummary {
  std::size_t n_grains = 0;               ///< N
  std::size_t n_backbone_contacts = 0;    ///< N_c, contacts of the force-carrying backbone
  std::size_t n_geometric_contacts = 0;   ///< all overlapping pairs
  std::size_t n_rattlers = 0;
  std::size_t n_stale_stored_contacts = 0;
  double coordination = 0.0;              ///< z = 2 N_c / N
  double rattler_fraction = 0.0;          ///< x0
  double backbone_coordination = 0.0;     ///< z* = z / (1 - x0)
  double solid_fraction = 0.0;            ///< Phi = sum of sphere volumes / cell volume
  double volume = 0.0;                    ///< Omega [m^3]
  Eigen::Matrix3d stress = Eigen::Matrix3d::Zero();  ///< sigma, eq. (5), compression > 0 [Pa]
  double pressure = 0.0;                  ///< P = tr(sigma) / 3
  double k0 = 0.0;                        ///< (sigma22 + sigma33) / (2 sigma11)
  /// The normal forces' share of sigma, sum_c F_N n (x) r / Omega [Pa]: what eq. (13) expands.
  Eigen::Matrix3d normal_stress = Eigen::Matrix3d::Zero();
  double k0_normal_forces = 0.0;          ///< K0 of normal_stress
  double k0_first_order = 0.0;            ///< K0 of eq. (13) from c2 and f2 (first_order_k0)
  double stiffness_level = 0.0;           ///< kappa = (E~ / sigma11)^(2/3)
  Eigen::Matrix3d fabric = Eigen::Matrix3d::Zero();  ///< <n (x) n> over backbone contacts
  double c2 = 0.0;                        ///< <n1^2> - 1/3, eq. (11)
  double f2 = 0.0;                        ///< eq. (12), docs/info.md
  double mean_normal_force = 0.0;         ///< <F_N> over backbone contacts [N]
  double mean_diameter = 0.0;             ///< <D> over all grains [m]
  double mean_overlap = 0.0;              ///< <h> / <D> over backbone contacts
  // The equilibrium measures of docs/equilibrium.md (the DEM's criteria), over all contacts.
  double force_imbalance = 0.0;           ///< max |net force| on a force-carrying grain / <F_N>
  double torque_imbalance = 0.0;          ///< max |net torque| / (<F_N> <D>)
  double kinetic_ratio = 0.0;             ///< kinetic energy per grain / elastic energy per contact
  double kinetic_energy_per_grain = 0.0;  ///< translational + rotational [J]
};

StateSummary summarize(const Packing& packing, const ContactNetwork& network);

/// Eq. (13) as corrected (docs/seed-corrections.md item 3): the normal forces' K0 to first
/// order in the anisotropies, (2 - 3(c2 + f2)) / (2 + 6(c2 + f2)).
double first_order_k0(double c2, double f2);

/// f2 of eq. (12) from per-contact normal forces (normalised by their mean) and the
/// components n1 of their normals; see docs/info.md for the estimator.
double force_anisotropy(const std::vector<double>& normalised_force, const std::vector<double>& n1);

}  // namespace granet::network
