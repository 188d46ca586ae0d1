#pragma once
// Eigenmodes written by `granet modes --modes FILE.h5` (layout: docs/modes.md): a solver output,
// so it lives in solvers/. Trilinos-free; HDF5 stays in the .cpp.
#include <cstdint>
#include <string>
#include <vector>

namespace granet::solvers {

struct ModeFile {
  std::string problem;   ///< "mass" (K~ v = omega^2 M v) or "stiffness" (K~ v = lambda v)
  std::string method;    ///< eigensolver
  std::string springs;   ///< "backbone" or "all"
  int dofs_per_grain = 6;  ///< 6: u (m), theta (rad); 3 when frictionless: u only
  std::vector<std::int64_t> grain_id;  ///< every grain of the packing
  std::vector<double> eigenvalue, omega, participation, rotational_share;  ///< one per mode
  /// modes x grains x dofs_per_grain, row-major; rows of grains outside K~ (without a spring) are zero.
  std::vector<double> vectors;

  std::size_t n_modes() const { return eigenvalue.size(); }
};

/// Atomic (temporary file, then rename). Throws InputError on failure.
void write_mode_file(const std::string& path, const ModeFile& modes);
ModeFile read_mode_file(const std::string& path);

}  // namespace granet::solvers
