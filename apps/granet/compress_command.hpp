#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet compress IN.h5 --sigma1 LIST | --decades a:b:n [--unload] --out PATH.h5`.
void register_compress_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
