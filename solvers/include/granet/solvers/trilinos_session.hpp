#pragma once
// Kokkos (under Tpetra) must be initialised before any Tpetra object exists and finalised
// before MPI is. One TrilinosSession in main() (after MPI_Init) does both. Trilinos-free header.
namespace granet::solvers {

class TrilinosSession {
public:
  /// MPI must already be initialised; Tpetra then leaves MPI's finalisation to the caller.
  TrilinosSession(int* argc, char*** argv);
  ~TrilinosSession();
  TrilinosSession(const TrilinosSession&) = delete;
  TrilinosSession& operator=(const TrilinosSession&) = delete;
};

}  // namespace granet::solvers
