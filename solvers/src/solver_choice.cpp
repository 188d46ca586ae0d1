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

/// From this many backbone grains on, multigrid is the quicker (docs/benchmarks.md, "Block
/// scaling and the largest networks"): at 4000 grains CHOLMOD took 1.5 s against 2.7 s on the
/// loose LLi replica (multigrid 1.6 s against 2.1 s on the dense DHi one), at 32 000 grains
/// multigrid 26 s against 32 s (LLi) and 13 s against 60 s (DHi), in a sixth of the memory or
/// less. Times grew like N^1.46 (CHOLMOD) and N^1.09 (multigrid) on LLi: they cross near 2e4.
constexpr std::size_t kMultigridFromGrains = 20000;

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
  const std::string grains = std::to_string(backbone_grains) + " backbone grains: ";
  if (choice.estimated_direct_bytes > 0.5 * available_bytes) {
    choice.solver = "multigrid";
    choice.reason = grains + memory + ", more than half: multigrid";
  } else if (backbone_grains >= kMultigridFromGrains) {
    choice.solver = "multigrid";
    choice.reason = grains + "multigrid is the quicker from " + std::to_string(kMultigridFromGrains) + " on (" + memory + ")";
  } else {
    choice.solver = "direct";
    choice.reason = grains + memory + ", fewer than " + std::to_string(kMultigridFromGrains) + ": CHOLMOD";
  }
  return choice;
}

SolverChoice choose_modes_method(std::size_t unknowns, std::size_t network_grains, std::size_t dense_limit,
                                 double available_bytes) {
  SolverChoice choice;
  choice.estimated_direct_bytes = estimated_direct_bytes(network_grains);
  choice.available_bytes = available_bytes;
  if (unknowns <= dense_limit) {
    choice.solver = "dense";
    choice.reason = std::to_string(unknowns) + " unknowns, at most " + std::to_string(dense_limit) + ": dense";
    return choice;
  }
  const std::string memory = std::to_string(network_grains) + " grains: the factor needs about " +
                             gigabytes(choice.estimated_direct_bytes) + " of " + gigabytes(available_bytes) + " available";
  if (available_bytes <= 0.0) {  // /proc/meminfo unreadable: no reason to leave the quicker path
    choice.solver = "krylov-schur";
    choice.reason = std::to_string(network_grains) + " grains, available memory unknown: krylov-schur";
    return choice;
  }
  const bool fits = choice.estimated_direct_bytes <= 0.5 * available_bytes;
  choice.solver = fits ? "krylov-schur" : "lobpcg-multigrid";
  choice.reason = memory + (fits ? ": krylov-schur on the factored shift and invert"
                                 : ", more than half: lobpcg-multigrid, no factorization");
  return choice;
}

}  // namespace granet::solvers
