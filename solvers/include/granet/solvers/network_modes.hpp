#pragma once
// Eigenmodes and floppy modes of a packing behind a Trilinos-free call: assemble A over the
// ranks of `comm`, find its structural kernel, solve, report.
#include <mpi.h>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/structural_kernel.hpp"
#include "granet/network/vibration_system.hpp"
#include "granet/solvers/floppy_modes.hpp"
#include "granet/solvers/vibration_modes.hpp"

namespace granet::solvers {

struct NetworkModes {
  network::VibrationSystem system;
  network::StructuralKernel kernel;
  ModeSpectrum spectrum;
  FloppyReport floppy;
  int ranks = 1;
  double assembly_seconds = 0.0;
};

/// Collective over `comm`.
NetworkModes analyse_network_modes(MPI_Comm comm, const Packing& packing, const network::ContactNetwork& network,
                                   const network::VibrationOptions& vibration, const ModesOptions& modes);

}  // namespace granet::solvers
