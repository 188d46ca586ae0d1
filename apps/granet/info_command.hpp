#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet info PACKING`: describes a stored packing (docs/info.md).
void register_info_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
