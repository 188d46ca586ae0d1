#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet replicate IN --times n1 n2 n3 --out OUT`: the packing repeated n1 x n2 x n3 times
/// with its contacts and tangential forces (core/replicate.hpp), for tests and benchmarks at
/// any size whose moduli are known exactly (the cell's).
void register_replicate_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
