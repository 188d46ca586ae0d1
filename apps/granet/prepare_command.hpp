#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet prepare --state NAME --n N --seed S --out FILE.h5`: the seed's initial states.
void register_prepare_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
