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

/// --pressure P | --sigma s11,s22,s33[,s23,s31,s12] | --oedometric s11 (one of them, else an
/// error); shear stresses imposed (0 unless given) unless --fixed-shear holds the shear strains.
struct ImposedState {
  std::optional<double> pressure;
  std::vector<double> sigma;
  std::optional<double> oedometric;
  bool fixed_shear = false;
  void declare(CLI::App& command);
  dynamics::CellControl control() const;

private:
  dynamics::CellControl normal_control() const;
};

}  // namespace granet::apps
