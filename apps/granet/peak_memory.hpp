#pragma once
// The peak resident memory of the ranks of a run, for the reports of the commands that can
// outgrow one machine (`granet moduli`): what each rank's process has held at most so far.
#include <mpi.h>

namespace granet::apps {

struct PeakMemory {
  double largest_rank_bytes = 0.0;  ///< the largest rank's peak resident set
  double all_ranks_bytes = 0.0;     ///< the ranks' peaks added
  int ranks = 0;
};

/// Collective over `comm`: every rank's peak resident set (getrusage's ru_maxrss), reduced.
PeakMemory peak_memory(MPI_Comm comm);

}  // namespace granet::apps
