#pragma once
#include <CLI/CLI.hpp>

#include "granet/core/packing.hpp"
#include "granet/network/state_summary.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

/// `granet compress IN.h5 --sigma1 LIST | --decades a:b:n [--unload] --out PATH.h5`.
/// The quantities of the seed's tables, stored under run/ with each state of a path (phi, z,
/// z_star, x0, K0, c2, f2, sigma_measured_a).
void describe_state(PackingState& state, const network::StateSummary& summary);

void register_compress_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
