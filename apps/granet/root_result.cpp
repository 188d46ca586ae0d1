#include "root_result.hpp"

#include <mpi.h>

#include <string>

#include "granet/network/rank_agreement.hpp"

namespace granet::apps {

bool is_root_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank == 0;
}

nlohmann::json result_from_root(const std::function<nlohmann::json()>& command) {
  network::Failure failure;
  std::string text;
  try {
    text = command().dump();
  } catch (...) {
    failure = network::describe_failure(std::current_exception(), 0);
    text = failure.message;
  }
  // Rank 0's kind of failure (or none), then its text: the JSON or the message.
  int kind = static_cast<int>(failure.kind);
  MPI_Bcast(&kind, 1, MPI_INT, 0, MPI_COMM_WORLD);
  long size = static_cast<long>(text.size());
  MPI_Bcast(&size, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(size));
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (kind != static_cast<int>(network::FailureKind::none))
    network::throw_failure({static_cast<network::FailureKind>(kind), text, 0});
  return nlohmann::json::parse(text);
}

}  // namespace granet::apps
