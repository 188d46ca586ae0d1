#include "peak_memory.hpp"

#include <sys/resource.h>

namespace granet::apps {

PeakMemory peak_memory(MPI_Comm comm) {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  const double mine = 1024.0 * static_cast<double>(usage.ru_maxrss);  // kilobytes on Linux
  PeakMemory out;
  MPI_Allreduce(&mine, &out.largest_rank_bytes, 1, MPI_DOUBLE, MPI_MAX, comm);
  MPI_Allreduce(&mine, &out.all_ranks_bytes, 1, MPI_DOUBLE, MPI_SUM, comm);
  MPI_Comm_size(comm, &out.ranks);
  return out;
}

}  // namespace granet::apps
