#include "granet/solvers/trilinos_session.hpp"

#include <Tpetra_Core.hpp>

namespace granet::solvers {

TrilinosSession::TrilinosSession(int* argc, char*** argv) {
  // Tpetra hands the command line to Kokkos, which would answer --help with its own text and
  // consume --kokkos-* options; granet's command line is granet's, so Kokkos sees the program
  // name only. (MPI is already initialized by the caller; Tpetra then leaves it alone.)
  static int kokkos_argc = 1;
  static char* kokkos_argv_storage[2] = {nullptr, nullptr};
  kokkos_argv_storage[0] = (argc && *argc > 0 && argv && *argv) ? (*argv)[0] : nullptr;
  static char** kokkos_argv = kokkos_argv_storage;
  if (kokkos_argv_storage[0] == nullptr) kokkos_argc = 0;
  Tpetra::initialize(&kokkos_argc, &kokkos_argv);
}

TrilinosSession::~TrilinosSession() { Tpetra::finalize(); }

}  // namespace granet::solvers
