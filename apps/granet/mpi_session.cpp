#include "mpi_session.hpp"

#include <mpi.h>

#include <cstdlib>

#include "granet/core/test_failure.hpp"
#include "granet/network/rank_agreement.hpp"

namespace granet::apps {
namespace {
MPI_Comm session_agreement_comm = MPI_COMM_NULL;
}  // namespace

void prefer_singleton_transport() {
  // A process started without mpiexec is an MPI singleton. Telling Open MPI that it needs no
  // daemon and no network transport takes MPI_Init from 0.35 s to 0.04 s on this machine.
  // Only what the user has not set is set; other MPI implementations ignore these variables.
  const bool launched = std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMIX_RANK") || std::getenv("PMI_RANK");
  if (!launched) {
    setenv("OMPI_MCA_ess_singleton_isolated", "1", 0);
    setenv("OMPI_MCA_pml", "ob1", 0);
    setenv("OMPI_MCA_btl", "self", 0);
  }
}

MpiSession::MpiSession(int* argc, char*** argv) {
  prefer_singleton_transport();
  MPI_Init(argc, argv);
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm_dup(MPI_COMM_WORLD, &agreement_comm_);
  session_agreement_comm = agreement_comm_;
  set_test_failure_rank(rank_);
}

MpiSession::~MpiSession() {
  session_agreement_comm = MPI_COMM_NULL;
  MPI_Comm_free(&agreement_comm_);
  MPI_Finalize();
}

MPI_Comm agreement_comm() {
  return session_agreement_comm != MPI_COMM_NULL ? session_agreement_comm : MPI_COMM_WORLD;
}

void run_agreed(const std::function<void()>& step) { network::agreed_step(agreement_comm(), step); }

}  // namespace granet::apps
