#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

/// `granet info PACKING`: describes a stored packing (docs/info.md).
void register_info_command(CLI::App& app, const MpiSession& mpi);

/// The same as a function (for the Python module), printing nothing: `args` as after
/// `granet info` (the packing's path first, or its name when `in_memory`
/// gives the packing); returns on rank 0 what `--json` prints (null on the other ranks).
nlohmann::json info_json(const std::vector<std::string>& args, const ReadResult* in_memory = nullptr);

}  // namespace granet::apps
