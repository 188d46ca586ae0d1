#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet probe PACKING`: the moduli by strain probes of the DEM (a cross-check of `moduli`).
void register_probe_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
