#pragma once
// Private to solvers/. The scalable path for K~ X = L^T: the structural zero modes removed
// (structural_reduction.hpp), each grain's diagonal block scaled to the identity
// (block_scaling.hpp), Belos block CG on the six right-hand sides at once, preconditioned by
// MueLu aggregation multigrid with 6 equations per grain, the rigid-body near-null space and
// the grain coordinates (rigid_body_modes.hpp). The residual it reports is that of the returned
// X on the original K~ and L^T.
#include <functional>
#include <memory>
#include <string>

#include <Teuchos_ParameterList.hpp>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "rigid_body_modes.hpp"

namespace granet::solvers {

/// The "Multigrid" sublist (docs/solvers.md): "Belos Solver", "Belos", "MueLu".
Teuchos::ParameterList default_multigrid_parameters();

/// `parameters`: the "Multigrid" sublist. Collective.
std::unique_ptr<LinearSolver> make_multigrid_solver(const network::ElasticSystem& system, const Packing& packing,
                                                    const network::ContactNetwork& network,
                                                    const Teuchos::ParameterList& parameters);

namespace detail {

/// Runs the collective `step` (MueLu's set-up, Belos's iterations) on every rank; its failure
/// becomes one error every rank throws: a parameter MueLu or Belos rejects is bad input, a
/// breakdown numerical. What the step prints is held back (shown if `show_output` and it
/// succeeded). Collective.
void agreed_collective(const tpetra::Comm& comm, const std::string& what, bool show_output,
                       const std::function<void()>& step);

/// Hands MueLu's list what it cannot find itself (the near-null space, the coordinates) and
/// keeps the coarsest level on one rank for a matrix small enough to be its own coarsest.
void prepare_muelu_list(Teuchos::ParameterList& muelu, const RigidBodyModes& modes, const tpetra::CrsMatrix& matrix);

}  // namespace detail

}  // namespace granet::solvers
