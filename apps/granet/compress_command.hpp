#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "granet/core/packing.hpp"
#include "granet/network/state_summary.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

/// `granet compress IN.h5 --sigma1 LIST | --decades a:b:n [--unload] --out PATH.h5`.
/// The quantities of the seed's tables, stored under run/ with each state of a path (phi, z,
/// z_star, x0, K0, c2, f2, sigma_measured_a).
void describe_state(PackingState& state, const network::StateSummary& summary);

void register_compress_command(CLI::App& app, const MpiSession& mpi);

/// The same as a function (for the Python module), printing nothing: `args` as after
/// `granet compress` (the packing's path first, or its name when `in_memory`
/// gives the packing); returns on rank 0 what `--json` prints (null on the other ranks).
nlohmann::json compress_json(const std::vector<std::string>& args, const ReadResult* in_memory = nullptr);

}  // namespace granet::apps
