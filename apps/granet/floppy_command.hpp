#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet floppy PACKING`: zero modes by kind, mechanisms, hyperstaticity (docs/modes.md).
void register_floppy_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
