#pragma once
#include <CLI/CLI.hpp>

#include "mpi_session.hpp"

namespace granet::apps {

/// `granet relax PACKING --out FILE.h5 --pressure P | --sigma ... | --oedometric s11`.
void register_relax_command(CLI::App& app, const MpiSession& mpi);

}  // namespace granet::apps
