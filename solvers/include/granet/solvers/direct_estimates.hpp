#pragma once
// The estimates of the seed's Sec. VI.A evaluated from their definitions, contact by contact,
// with the stiffnesses of the moduli computation: the Voigt tensor (affine field), the Voigt
// tensor with a common spin of all grains, and the Reuss proportional-load compliance S_P^R
// (trial force increments proportional to the current forces). They are the references of the
// closed forms in estimates.hpp, which add the seed's decoupling approximations; derivations in
// docs/moduli.md. Trilinos-free.
#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/solvers/elastic_analysis.hpp"

namespace granet::solvers {

struct DirectEstimates {
  Matrix6 voigt = Matrix6::Zero();              ///< C^V = k / Omega [Pa]
  Matrix6 voigt_common_spin = Matrix6::Zero();  ///< affine strain plus the best common spin [Pa]
  /// S_P^R = sum_c (F_N^2 / K_N + |F_T|^2 / K_T) / (Omega sigma11^2) [1/Pa]: the energy of the
  /// trial increments dF_c = delta F_c, normalised as the measured S_P (docs/seed-corrections.md item 5).
  double reuss_compliance = 0;
};

/// `stress` is the network's sigma (eq. 5); S_P^R is NaN unless sigma11 > 0.
DirectEstimates direct_estimates(const Packing& packing, const network::ContactNetwork& network,
                                 const network::ContactLawOptions& contact_law, const Eigen::Matrix3d& stress);

}  // namespace granet::solvers
