#include "granet/solvers/network_modes.hpp"

#include <Teuchos_DefaultMpiComm.hpp>

#include <chrono>

namespace granet::solvers {

NetworkModes analyse_network_modes(MPI_Comm mpi_comm, const Packing& packing, const network::ContactNetwork& network,
                                   const network::VibrationOptions& vibration, const ModesOptions& modes) {
  const auto start = std::chrono::steady_clock::now();
  const tpetra::CommPtr comm = Teuchos::rcp(new Teuchos::MpiComm<int>(mpi_comm));
  NetworkModes out;
  out.ranks = comm->getSize();
  out.system = network::assemble_vibration_system(comm, packing, network, vibration);
  out.kernel = network::structural_kernel(packing, out.system.springs, out.system.dofs, vibration, out.system.scale);
  out.assembly_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  out.spectrum = compute_modes(out.system, out.kernel, modes);
  out.floppy = floppy_report(packing, out.system, out.kernel, out.spectrum);
  return out;
}

}  // namespace granet::solvers
