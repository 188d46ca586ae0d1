#pragma once
// Results of commands called as functions under MPI (the Python module): rank 0's outcome,
// its JSON or its error, on every rank, so that each rank returns or raises the same.
#include <functional>

#include <nlohmann/json.hpp>

namespace granet::apps {

/// Whether this process is rank 0 of MPI_COMM_WORLD (MPI initialised).
bool is_root_rank();

/// Runs `command` on every rank (collectively) and returns rank 0's JSON on every rank; if
/// rank 0 threw, every rank throws an exception of the same granet type with its message.
nlohmann::json result_from_root(const std::function<nlohmann::json()>& command);

}  // namespace granet::apps
