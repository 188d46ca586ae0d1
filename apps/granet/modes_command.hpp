#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet modes PACKING`: eigenfrequencies, participation, density of states (docs/modes.md).
void register_modes_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
