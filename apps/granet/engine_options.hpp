#pragma once
// Options of the commands that drive the DEM engine (relax, probe): parameters, equilibrium
// criteria and the imposed state.
#include <optional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "granet/dynamics/cell_control.hpp"
#include "granet/dynamics/relaxation.hpp"

namespace granet::apps {

struct EngineOptions {
  dynamics::EngineParameters parameters;
  dynamics::RelaxationOptions relaxation;
  void declare(CLI::App& command);
};

/// --pressure P | --sigma s11,s22,s33 | --oedometric s11 (one of them, else an error).
struct ImposedState {
  std::optional<double> pressure;
  std::vector<double> sigma;
  std::optional<double> oedometric;
  void declare(CLI::App& command);
  dynamics::CellControl control() const;
};

}  // namespace granet::apps
