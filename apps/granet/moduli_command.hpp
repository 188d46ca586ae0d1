#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet moduli PACKING`: the 6x6 elastic moduli by the stiffness-matrix method (docs/moduli.md).
void register_moduli_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
