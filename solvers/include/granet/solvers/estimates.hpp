#pragma once
// Closed-form estimates of the seed's Sec. VI.A from the contact network's statistics:
// Voigt (eqs. 26-32, 34), the Reuss estimate of the proportional-load compliance (eqs. 37-38,
// normalised as the measured S_P) and K0 (eq. 13). Their references, the same estimates summed
// contact by contact, are in direct_estimates.hpp. Trilinos-free; formulas, their assumptions
// and the corrections of docs/seed-corrections.md in docs/moduli.md.
#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"
#include "granet/solvers/elastic_analysis.hpp"

namespace granet::solvers {

struct ClosedFormEstimates {
  double c0 = 0;          ///< C0 of eq. (27) [Pa]
  double d_tilde = 0;     ///< D~ of eq. (26) [m]
  double z13 = 0;         ///< Z(1/3) = <F^{1/3}> / <F>^{1/3} (eq. 17)
  double z53_tilde = 0;   ///< Z~(5/3) of eq. (38)
  /// Eqs. (29)-(31) written for every axis: C_aa, C_ab (a, b <= 3) and the shear diagonal
  /// C0 [(1 - alpha_T) B_bc + alpha_T (A_b + A_c)/4] for the strain gamma_bc; zero elsewhere.
  Matrix6 voigt = Matrix6::Zero();
  /// The shear diagonal with the common spin, eq. (32) for every axis:
  /// C0 [(1 - alpha_T) B_bc + alpha_T A_b A_c / (A_b + A_c)]; the rest as `voigt`.
  Matrix6 voigt_common_spin = Matrix6::Zero();
  /// TI equivalents of `voigt` averaged as the measured moduli (C22 ~ C33, C12 ~ C13): eqs. (29)-(31).
  double c11 = 0, c22 = 0, c12 = 0, c23 = 0, c44 = 0;
  double c55 = 0;         ///< (C55 + C66)/2 with the common spin, eq. (32)
  double c55_affine = 0;  ///< without it
  double bulk = 0;        ///< B^V = C0 Z(1/3) / 9 (eq. 34, corrected: docs/seed-corrections.md item 2)
  /// S_P^R of eq. (37) times (P / sigma11)^2: for the increment delta sigma, normalised as the
  /// measured S_P (docs/seed-corrections.md item 5); the printed eq. (37) holds for K0 = 1 only [1/Pa].
  double proportional_compliance = 0;
  double k0_first_order = 0;  ///< K0 from c2 and f2 (eq. 13, corrected: docs/seed-corrections.md item 3)
};

ClosedFormEstimates closed_form_estimates(const Packing& packing, const network::ContactNetwork& network,
                                          const network::StateSummary& summary);

}  // namespace granet::solvers
