#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

/// `granet replicate IN --times n1 n2 n3 --out OUT`: the packing repeated n1 x n2 x n3 times
/// with its contacts and tangential forces (core/replicate.hpp), for tests and benchmarks at
/// any size whose moduli are known exactly (the cell's).
void register_replicate_command(CLI::App& app, const MpiSession& mpi);

/// The same as a function, printing nothing: `args` as after `granet replicate`; returns on
/// rank 0 the written file's description (out, times, grains, cell_grains, contacts), null on
/// the other ranks.
nlohmann::json replicate_json(const std::vector<std::string>& args, const ReadResult* in_memory = nullptr);

}  // namespace granet::apps
