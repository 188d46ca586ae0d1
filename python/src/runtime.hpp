#pragma once
// MPI and Kokkos for the Python module's lifetime. MPI is initialised at import unless someone
// (mpi4py, LAMMPS) already did, and then finalised at exit only by us; Kokkos (under Tpetra)
// is initialised after MPI and finalised before it.
namespace granet::python {

/// At import.
void start_runtime();
/// At exit (registered with atexit by the package); idempotent.
void stop_runtime();

int world_rank();
int world_size();

}  // namespace granet::python
