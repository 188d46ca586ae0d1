#include "granet/solvers/moduli.hpp"

#include <Teuchos_DefaultMpiComm.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include <chrono>
#include <filesystem>

#include "granet/core/error.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/matrix_export.hpp"
#include "granet/solvers/schur_complement.hpp"

namespace granet::solvers {
namespace {

using Clock = std::chrono::steady_clock;

Teuchos::ParameterList solver_parameters(const ModuliOptions& options, const tpetra::Comm& comm) {
  Teuchos::ParameterList given;
  if (!options.parameter_file.empty()) {
    GRANET_REQUIRE(std::filesystem::exists(options.parameter_file), options.parameter_file + ": no such file");
    try {
      Teuchos::updateParametersFromXmlFileAndBroadcast(options.parameter_file, Teuchos::ptrFromRef(given), comm);
    } catch (const std::exception& e) {
      throw InputError(options.parameter_file + ": not a valid Teuchos XML parameter list: " + e.what());
    }
  }
  Teuchos::ParameterList parameters;
  try {
    parameters = merged_solver_parameters(given);
  } catch (const InputError& e) {
    throw InputError(options.parameter_file + ": " + e.what());
  }
  if (!options.method.empty()) {
    GRANET_REQUIRE(options.method == "direct" || options.method == "iterative",
                   "moduli solver: expected direct or iterative, got '" + options.method + "'");
    parameters.set("Solver", options.method);
  }
  return parameters;
}

}  // namespace

ModuliReport compute_moduli(MPI_Comm mpi_comm, const Packing& packing, const network::ContactNetwork& network,
                            const ModuliOptions& options) {
  const auto start = Clock::now();
  const tpetra::CommPtr comm = Teuchos::rcp(new Teuchos::MpiComm<int>(mpi_comm));
  const Teuchos::ParameterList parameters = solver_parameters(options, *comm);
  GRANET_REQUIRE(!network.backbone.empty(), "moduli: the packing has no force-carrying contacts (every grain is a rattler)");
  const network::ElasticSystem system = network::assemble_elastic_system(comm, packing, network, options.contact_law);
  ModuliReport report;
  report.assembly_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  const SchurComplement schur = schur_complement(system, parameters);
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
  for (std::size_t b = 0; b < stiffness.size(); ++b) {
    report.mean_normal_stiffness += stiffness[b].normal / static_cast<double>(stiffness.size());
    report.mean_contact_diameter += network.contacts[network.backbone[b]].contact_diameter / static_cast<double>(stiffness.size());
  }
  if (!options.export_directory.empty()) {
    const auto matrices = network::build_rigidity_matrices(comm, packing, network, options.contact_law);
    network::write_matrices(options.export_directory, matrices, packing);
  }
  report.total_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return report;
}

}  // namespace granet::solvers
