#include "granet/solvers/solver_choice.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace granet::solvers {
namespace {

/// Peak resident memory of `granet moduli --solver direct` at 4000 grains [bytes], and the
/// growth exponent of nested-dissection Cholesky in 3D.
constexpr double kDirectBytesAt4000 = 216e6;
constexpr double kDirectMemoryExponent = 1.4;

std::string gigabytes(double bytes) {
  char text[32];
  std::snprintf(text, sizeof text, "%.2g GB", bytes / 1e9);
  return text;
}

}  // namespace

double estimated_direct_bytes(std::size_t backbone_grains) {
  return kDirectBytesAt4000 * std::pow(static_cast<double>(backbone_grains) / 4000.0, kDirectMemoryExponent);
}

double available_memory_bytes() {
  std::ifstream meminfo("/proc/meminfo");
  std::string line;
  while (std::getline(meminfo, line)) {
    std::istringstream fields(line);
    std::string key;
    double kilobytes = 0.0;
    if (fields >> key >> kilobytes && key == "MemAvailable:") return kilobytes * 1024.0;
  }
  return 0.0;
}

SolverChoice choose_solver(std::size_t backbone_grains, double available_bytes) {
  SolverChoice choice;
  choice.estimated_direct_bytes = estimated_direct_bytes(backbone_grains);
  choice.available_bytes = available_bytes;
  const std::string memory = "direct solve needs about " + gigabytes(choice.estimated_direct_bytes) + " of " +
                             gigabytes(available_bytes) + " available";
  if (choice.estimated_direct_bytes > 0.5 * available_bytes) {
    choice.solver = "multigrid";
    choice.reason = std::to_string(backbone_grains) + " backbone grains: " + memory + ", more than half: multigrid";
  } else {
    // CHOLMOD was the quicker up to 4000 grains and on loose networks at 3.2e4; dense ones at
    // 3.2e4 grains were quicker by multigrid, which memory alone does not tell (docs/benchmarks.md).
    choice.solver = "direct";
    choice.reason = std::to_string(backbone_grains) + " backbone grains: " + memory + ", it fits: CHOLMOD";
  }
  return choice;
}

}  // namespace granet::solvers
