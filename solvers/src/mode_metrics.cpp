#include "mode_metrics.hpp"

#include <algorithm>
#include <cmath>

namespace granet::solvers::detail {

ModeSums mode_sums(const double* y, std::size_t rows, int per_grain) {
  ModeSums s;
  for (std::size_t first = 0; first + per_grain <= rows; first += per_grain) {
    double a = 0.0;
    for (int k = 0; k < per_grain; ++k) {
      const double v2 = y[first + k] * y[first + k];
      a += v2;
      if (k >= 3) s.rotational += v2;
    }
    s.norm2 += a;
    s.grain_sq += a * a;
  }
  return s;
}

void finish_mode(Mode& mode, const ModeSums& s, std::size_t n_grains) {
  mode.participation = s.grain_sq > 0.0 ? s.norm2 * s.norm2 / (static_cast<double>(n_grains) * s.grain_sq) : 0.0;
  mode.rotational_share = s.norm2 > 0.0 ? s.rotational / s.norm2 : 0.0;
  mode.angular_frequency = std::sqrt(std::max(0.0, mode.eigenvalue));
}

Eigen::MatrixXd displacements(const network::VibrationSystem& system, Eigen::MatrixXd y) {
  for (Eigen::Index r = 0; r < y.rows(); ++r) y.row(r) /= system.scale[static_cast<std::size_t>(r)];
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    double norm2 = 0.0;
    for (Eigen::Index r = 0; r < y.rows(); ++r) {
      const double s = system.options.mass_weighted ? system.scale[static_cast<std::size_t>(r)] : 1.0;
      norm2 += s * s * y(r, c) * y(r, c);
    }
    if (norm2 > 0.0) y.col(c) /= std::sqrt(norm2);
  }
  return y;
}

bool in_window(const ModesOptions& options, double angular_frequency) {
  return !options.window || (angular_frequency >= options.window->first && angular_frequency <= options.window->second);
}

}  // namespace granet::solvers::detail
