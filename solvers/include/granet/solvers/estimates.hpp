#pragma once
// Closed-form estimates of the seed's Sec. VI.A from the contact network's statistics:
// Voigt (eqs. 26-32, 34) and the Reuss estimate of the proportional-load compliance
// (eqs. 37-38). Trilinos-free; formulas and the corrections of NOTES.md in docs/moduli.md.
#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::solvers {

struct ClosedFormEstimates {
  double c0 = 0;          ///< C0 of eq. (27) [Pa]
  double d_tilde = 0;     ///< D~ of eq. (26) [m]
  double z13 = 0;         ///< Z(1/3) = <F^{1/3}> / <F>^{1/3} (eq. 17)
  double z53_tilde = 0;   ///< Z~(5/3) of eq. (38)
  double c11 = 0, c22 = 0, c12 = 0, c23 = 0, c44 = 0;  ///< eqs. (29)-(31)
  double c55 = 0;         ///< with the common spin, eq. (32)
  double c55_affine = 0;  ///< without it
  double bulk = 0;        ///< B^V = C0 Z(1/3) / 9 (eq. 34, corrected: NOTES 2)
  double proportional_compliance = 0;  ///< S_P^R of eq. (37) [1/Pa]
  double k0_first_order = 0;  ///< K0 from c2 and f2 (eq. 13, corrected: NOTES 3)
};

ClosedFormEstimates closed_form_estimates(const Packing& packing, const network::ContactNetwork& network,
                                          const network::StateSummary& summary);

}  // namespace granet::solvers
