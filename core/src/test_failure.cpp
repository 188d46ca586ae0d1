#include "granet/core/test_failure.hpp"

#include <cstdlib>
#include <new>
#include <string>

#include "granet/core/error.hpp"

namespace granet {
namespace {

int& injection_rank() {
  static int rank = 0;
  return rank;
}

}  // namespace

void set_test_failure_rank(int rank) { injection_rank() = rank; }

void inject_test_failure(const char* point) {
  const char* setting = std::getenv("GRANET_TEST_FAIL_RANK");
  if (!setting) return;
  const std::string wanted = std::to_string(injection_rank()) + ":" + point;
  if (wanted != setting) return;
  const std::string message = std::string("injected failure '") + point + "' on rank " + std::to_string(injection_rank()) +
                              " (GRANET_TEST_FAIL_RANK)";
  const std::string name = point;
  if (name == "read") throw InputError(message);
  if (name == "rename") throw IoError(message);
  if (name == "alloc") throw std::bad_alloc();
  throw NumericalError(message);
}

}  // namespace granet
