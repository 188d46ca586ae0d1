#pragma once
// Private to solvers/: what is measured on every mode, whichever eigensolver found it.
//   participation     (sum_g a_g)^2 / (N sum_g a_g^2), a_g = |y_g|^2, N all grains;
//   rotational share  the part of |y|^2 in rotations: of the kinetic energy when mass-weighted;
//   displacements     v = S^-1 y, normalised to v^T M v = 1 (plain stiffness: |v| = 1).
// Trilinos-free: the sums run over a block of whole grains (one rank's rows), and a
// distributed caller adds the blocks' sums over the ranks before finish_mode().
#include <cstddef>

#include <Eigen/Core>

#include "granet/network/vibration_system.hpp"
#include "granet/solvers/vibration_modes.hpp"

namespace granet::solvers::detail {

/// Partial sums of one mode over a block of whole grains: |y|^2, sum_g a_g^2, rotational |y|^2.
struct ModeSums {
  double norm2 = 0.0, grain_sq = 0.0, rotational = 0.0;
};

/// `y`: `rows` entries, node-major, `per_grain` per grain (rotations after the 3 translations).
ModeSums mode_sums(const double* y, std::size_t rows, int per_grain);

/// Participation, rotational share and angular frequency of `mode` from its eigenvalue and the
/// sums over all grains of the matrix; `n_grains` counts every grain of the packing.
void finish_mode(Mode& mode, const ModeSums& sums, std::size_t n_grains);

/// The displacements of the columns of `y` (rows in the order of system.dofs).
Eigen::MatrixXd displacements(const network::VibrationSystem& system, Eigen::MatrixXd y);

/// Whether omega lies in the requested window (always, without one).
bool in_window(const ModesOptions& options, double angular_frequency);

}  // namespace granet::solvers::detail
