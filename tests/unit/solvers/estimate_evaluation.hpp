#pragma once
// What the estimate tests compare on one packing: the measured moduli, the estimates by their
// definitions (direct sums) and their closed forms.
#include <mpi.h>

#include <Eigen/LU>

#include "granet/network/state_summary.hpp"
#include "granet/solvers/direct_estimates.hpp"
#include "granet/solvers/estimates.hpp"
#include "granet/solvers/moduli.hpp"

namespace granet::testing {

struct EstimateEvaluation {
  network::StateSummary state;
  solvers::ModuliReport moduli;
  solvers::DerivedModuli derived;  ///< S_P of eq. (36) with the TI moduli and K0
  solvers::DirectEstimates direct;
  solvers::ClosedFormEstimates closed;
  /// sigma^T C^-1 sigma / sigma11^2 with the whole stress (Voigt): the exact compliance of the
  /// increment delta sigma, which S_P reads through transverse isotropy.
  double full_compliance = 0;
};

/// Hertz law, moduli on MPI_COMM_WORLD.
inline EstimateEvaluation evaluate_estimates(const Packing& p) {
  const network::ContactNetwork net = network::build_contact_network(p);
  EstimateEvaluation e;
  e.state = network::summarize(p, net);
  e.moduli = solvers::compute_moduli(MPI_COMM_WORLD, p, net, solvers::ModuliOptions{});
  e.derived = solvers::derive(solvers::transversely_isotropic(e.moduli.moduli), e.state.k0, 1.0);
  e.direct = solvers::direct_estimates(p, net, network::ContactLawOptions{}, e.state.stress);
  e.closed = solvers::closed_form_estimates(p, net, e.state);
  const Eigen::Matrix3d& s = e.state.stress;
  Eigen::Matrix<double, 6, 1> sigma;
  sigma << s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(2, 0), s(0, 1);
  e.full_compliance = sigma.dot(e.moduli.moduli.inverse() * sigma) / (s(0, 0) * s(0, 0));
  return e;
}

}  // namespace granet::testing
