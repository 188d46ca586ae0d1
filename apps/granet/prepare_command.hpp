#pragma once
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "granet/core/packing_io.hpp"
#include "mpi_session.hpp"

namespace granet::apps {

/// `granet prepare --state NAME --n N --seed S --out FILE.h5`: the seed's initial states.
void register_prepare_command(CLI::App& app, const MpiSession& mpi);

/// The same as a function (for the Python module), printing nothing: `args` as after
/// `granet prepare`; returns on rank 0 what `--json` prints (null on the other ranks).
nlohmann::json prepare_json(const std::vector<std::string>& args);

}  // namespace granet::apps
