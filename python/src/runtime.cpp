#include "runtime.hpp"

#include <mpi.h>

#include <memory>

#include "granet/solvers/trilinos_session.hpp"
#include "mpi_session.hpp"

namespace granet::python {
namespace {

bool we_initialised_mpi = false;
std::unique_ptr<solvers::TrilinosSession> trilinos;

}  // namespace

void start_runtime() {
  int initialised = 0;
  MPI_Initialized(&initialised);
  if (!initialised) {
    apps::prefer_singleton_transport();
    int provided = 0;
    // What mpi4py asks for by default, so that the two agree whichever is imported first.
    MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided);
    we_initialised_mpi = true;
  }
  int argc = 0;
  char** argv = nullptr;
  trilinos = std::make_unique<solvers::TrilinosSession>(&argc, &argv);
}

void stop_runtime() {
  trilinos.reset();
  int finalised = 0;
  MPI_Finalized(&finalised);
  if (we_initialised_mpi && !finalised) MPI_Finalize();
  we_initialised_mpi = false;
}

int world_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank;
}

int world_size() {
  int size = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  return size;
}

}  // namespace granet::python
