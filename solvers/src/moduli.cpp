#include "granet/solvers/moduli.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include <chrono>

#include "granet/core/error.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/matrix_export.hpp"
#include "granet/solvers/schur_complement.hpp"
#include "granet/solvers/solver_choice.hpp"
#include "multigrid_solver.hpp"

namespace granet::solvers {
namespace {

using Clock = std::chrono::steady_clock;

Teuchos::ParameterList solver_parameters(const ModuliOptions& options, const tpetra::Comm& comm) {
  const Teuchos::ParameterList given = read_solver_parameter_file(options.parameter_file, comm);
  Teuchos::ParameterList parameters = merged_solver_parameters(given, options.parameter_file);
  // granet moduli chooses by default; the library's default stays the direct solver.
  if (!given.isParameter("Solver")) parameters.set("Solver", "auto");
  if (!options.method.empty()) {
    GRANET_REQUIRE(options.method == "auto" || options.method == "direct" || options.method == "iterative" ||
                       options.method == "multigrid" || options.method == "mumps",
                   "moduli solver: expected auto, direct, iterative, multigrid or mumps, got '" + options.method + "'");
    // mumps is the direct solver with the distributed factorization.
    parameters.set("Solver", options.method == "mumps" ? std::string("direct") : options.method);
    if (options.method == "mumps") parameters.sublist("Direct").set("Factorization", std::string("mumps"));
  }
  return parameters;
}

/// "auto" resolved on rank 0's memory, the same on every rank.
SolverChoice resolve_solver(const std::string& requested, std::size_t backbone_grains, const tpetra::Comm& comm) {
  if (requested != "auto") return {requested, "requested", estimated_direct_bytes(backbone_grains), 0.0};
  double available = available_memory_bytes();
  Teuchos::broadcast<int, double>(comm, 0, 1, &available);
  return choose_solver(backbone_grains, available);
}

}  // namespace

ModuliReport compute_moduli(MPI_Comm mpi_comm, const Packing& packing, const network::ContactNetwork& network,
                            const ModuliOptions& options) {
  const auto start = Clock::now();
  const tpetra::CommPtr comm = Teuchos::rcp(new Teuchos::MpiComm<int>(mpi_comm));
  const Teuchos::ParameterList parameters = solver_parameters(options, *comm);
  // Of a part of the network, its rank's backbone may be empty where the whole's is not.
  double backbone = static_cast<double>(network.backbone.size());
  network::sum_over_parts(network, &backbone, 1);
  GRANET_REQUIRE(backbone > 0.0, "moduli: the packing has no force-carrying contacts (every grain is a rattler)");
  const network::ElasticSystem system = network::assemble_elastic_system(comm, packing, network, options.contact_law);
  ModuliReport report;
  report.assembly_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const SolverChoice choice = resolve_solver(parameters.get<std::string>("Solver"), system.dofs.n_nodes(), *comm);
  report.solver_choice = choice.solver;
  report.solver_reason = choice.reason;
  Teuchos::ParameterList resolved = parameters;
  resolved.set("Solver", choice.solver);
  const std::unique_ptr<LinearSolver> solver =
      choice.solver == "multigrid" ? make_multigrid_solver(system, packing, network, parameters.sublist("Multigrid"))
                                   : make_linear_solver(system.k_tilde, resolved);
  const SchurComplement schur = schur_complement(system, *solver, parameters.get<double>("Residual Tolerance"));
  report.moduli = schur.moduli;
  report.voigt = schur.voigt;
  report.symmetry_error = schur.symmetry_error;
  report.solve = schur.report;
  report.ranks = comm->getSize();
  report.n_nodes = system.dofs.n_nodes();
  report.n_dofs = system.dofs.n_dofs();
  report.n_contacts = system.n_contacts;
  report.n_two_coordinated = system.n_two_coordinated;
  const auto stiffness = network::backbone_stiffnesses(packing, network, options.contact_law);
  double means[2] = {0.0, 0.0};  // K_N, d over the backbone contacts (a part's counted ones)
  for (std::size_t b = 0; b < stiffness.size(); ++b) {
    if (!network.counts(network.backbone[b])) continue;
    means[0] += stiffness[b].normal / static_cast<double>(system.n_contacts);
    means[1] += network.contacts[network.backbone[b]].contact_diameter / static_cast<double>(system.n_contacts);
  }
  network::sum_over_parts(network, means, 2);
  report.mean_normal_stiffness = means[0];
  report.mean_contact_diameter = means[1];
  if (!options.export_directory.empty()) {
    const auto matrices = network::build_rigidity_matrices(comm, packing, network, options.contact_law);
    network::write_matrices(options.export_directory, matrices, packing);
  }
  report.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace granet::solvers
