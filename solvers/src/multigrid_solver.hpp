#pragma once
// Private to solvers/. The scalable path for K~ X = L^T: the structural zero modes removed
// (structural_reduction.hpp), each grain's diagonal block scaled to the identity
// (block_scaling.hpp), Belos block CG on the six right-hand sides at once, preconditioned by
// MueLu aggregation multigrid with 6 equations per grain, the rigid-body near-null space and
// the grain coordinates (rigid_body_modes.hpp). The residual it reports is that of the returned
// X on the original K~ and L^T.
#include <memory>

#include <Teuchos_ParameterList.hpp>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/solvers/linear_solver.hpp"

namespace granet::solvers {

/// The "Multigrid" sublist (docs/solvers.md): "Belos Solver", "Belos", "MueLu".
Teuchos::ParameterList default_multigrid_parameters();

/// `parameters`: the "Multigrid" sublist. Collective.
std::unique_ptr<LinearSolver> make_multigrid_solver(const network::ElasticSystem& system, const Packing& packing,
                                                    const network::ContactNetwork& network,
                                                    const Teuchos::ParameterList& parameters);

}  // namespace granet::solvers
