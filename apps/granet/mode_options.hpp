#pragma once
// Options shared by `granet modes` and `granet floppy`: which network, which problem, which solver.
#include <string>

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "granet/network/vibration_network.hpp"
#include "granet/solvers/vibration_modes.hpp"

namespace granet::apps {

struct ModeCommandOptions {
  std::string springs = "backbone";
  bool frictionless = false;
  std::string law = "hertz";
  std::string method = "auto";
  std::size_t dense_limit = 4000;
  double tolerance = 1e-9;
  double zero_threshold = 1e-10;
  int max_restarts = 500;
  int block_size = 0;  // 0: the method's default
  std::string factorization = "cholmod";
  std::string parameter_file;  // --solver-params

  /// Declares --springs, --frictionless, --law, --method, --dense-limit, --tolerance,
  /// --zero-threshold, --max-restarts, --block-size, --factorization, --solver-params.
  void declare(CLI::App& command);
  network::VibrationOptions vibration(bool mass_weighted) const;
  solvers::ModesOptions modes() const;
  /// The settings a result was computed with, for its JSON report.
  nlohmann::json settings_json() const;
};

}  // namespace granet::apps
