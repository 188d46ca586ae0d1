#include "root_result.hpp"

#include <mpi.h>

#include <string>

#include "exit_status.hpp"
#include "granet/core/error.hpp"

namespace granet::apps {

bool is_root_rank() {
  int rank = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  return rank == 0;
}

nlohmann::json result_from_root(const std::function<nlohmann::json()>& command) {
  int status = exit_ok;
  std::string text;
  try {
    text = command().dump();
  } catch (const InputError& e) {
    status = exit_input, text = e.what();
  } catch (const NumericalError& e) {
    status = exit_numerical, text = e.what();
  } catch (const std::exception& e) {
    status = exit_internal, text = e.what();
  }
  // Rank 0's status, then its text.
  MPI_Bcast(&status, 1, MPI_INT, 0, MPI_COMM_WORLD);
  long size = static_cast<long>(text.size());
  MPI_Bcast(&size, 1, MPI_LONG, 0, MPI_COMM_WORLD);
  text.resize(static_cast<std::size_t>(size));
  MPI_Bcast(text.data(), static_cast<int>(size), MPI_CHAR, 0, MPI_COMM_WORLD);
  if (status == exit_input) throw InputError(text);
  if (status == exit_numerical) throw NumericalError(text);
  if (status != exit_ok) throw std::runtime_error(text);
  return nlohmann::json::parse(text);
}

}  // namespace granet::apps
