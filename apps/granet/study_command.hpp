#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet study --out DIR [--config FILE] [options]`: the seed's study end to end (docs/study.md).
void register_study_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
