// granet: elasticity of granular contact networks. The one place where errors are caught.
#include <CLI/CLI.hpp>
#include <iostream>

#include "granet/core/error.hpp"
#include "granet/version.hpp"
#include "granet/solvers/trilinos_session.hpp"
#include "compress_command.hpp"
#include "exit_status.hpp"
#include "floppy_command.hpp"
#include "info_command.hpp"
#include "moduli_command.hpp"
#include "modes_command.hpp"
#include "mpi_session.hpp"
#include "prepare_command.hpp"
#include "probe_command.hpp"
#include "relax_command.hpp"
#include "replicate_command.hpp"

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
  granet::apps::register_replicate_command(app, mpi);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    // Help and version requests exit 0 and are printed by rank 0 only.
    if (mpi.is_root() || e.get_exit_code() != 0) return app.exit(e);
    return e.get_exit_code();
  } catch (const granet::InputError& e) {
    if (mpi.is_root()) std::cerr << "granet: error: " << e.what() << '\n';
    return granet::apps::exit_input;
  } catch (const granet::NumericalError& e) {
    if (mpi.is_root()) std::cerr << "granet: numerical error: " << e.what() << '\n';
    return granet::apps::exit_numerical;
  } catch (const std::exception& e) {
    if (mpi.is_root()) std::cerr << "granet: internal error: " << e.what() << '\n';
    return granet::apps::exit_internal;
  }
  return granet::apps::command_exit_status();
}
