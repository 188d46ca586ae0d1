// granet: elasticity of granular contact networks. The one place where errors are caught
// (docs/errors.md).
#include <CLI/CLI.hpp>

#include "granet/core/error.hpp"
#include "granet/version.hpp"
#include "granet/solvers/trilinos_session.hpp"
#include "compress_command.hpp"
#include "floppy_command.hpp"
#include "info_command.hpp"
#include "moduli_command.hpp"
#include "modes_command.hpp"
#include "mpi_session.hpp"
#include "prepare_command.hpp"
#include "probe_command.hpp"
#include "relax_command.hpp"
#include "replicate_command.hpp"
#include "run_outcome.hpp"
#include "study_command.hpp"

int main(int argc, char** argv) {
  granet::apps::MpiSession mpi(&argc, &argv);
  granet::solvers::TrilinosSession trilinos(&argc, &argv);
  CLI::App app{"granet: elastic moduli of granular contact networks"};
  app.set_version_flag("--version", std::string("granet ") + granet::version_string);
  app.require_subcommand(1);
  granet::apps::register_info_command(app, mpi);
  granet::apps::register_moduli_command(app, mpi);
  granet::apps::register_modes_command(app, mpi);
  granet::apps::register_floppy_command(app, mpi);
  granet::apps::register_relax_command(app, mpi);
  granet::apps::register_probe_command(app, mpi);
  granet::apps::register_prepare_command(app, mpi);
  granet::apps::register_compress_command(app, mpi);
  granet::apps::register_study_command(app, mpi);
  granet::apps::register_replicate_command(app, mpi);
  // Every failure, on any rank, ends in finish_run: one status on all ranks, one message.
  granet::network::Failure failure;
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version requests exit 0 and are printed by rank 0 only. Every other parse error
    // is bad input (status 2, not CLI11's own codes), in one line.
    if (e.get_exit_code() == 0) return mpi.is_root() ? app.exit(e) : 0;
    failure = {granet::network::FailureKind::input, std::string(e.what()) + " (see --help)", 0};
  } catch (...) {
    failure = granet::network::describe_failure(std::current_exception(), mpi.rank());
  }
  return granet::apps::finish_run(mpi, failure);
}
