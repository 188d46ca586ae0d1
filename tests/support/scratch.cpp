#include <mpi.h>

#include <unistd.h>

#include <filesystem>

#include "lattice_factory.hpp"

namespace granet::testing {

std::string scratch_path(const std::string& name) {
  int rank = 0, initialised = 0;
  MPI_Initialized(&initialised);
  if (initialised) MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "granet-tests";
  std::filesystem::create_directories(dir);
  return (dir / (std::to_string(::getpid()) + "-r" + std::to_string(rank) + "-" + name)).string();
}

}  // namespace granet::testing
