#include "json_output.hpp"

#include <cmath>

namespace granet::apps {

nlohmann::json to_json(double value) { return std::isfinite(value) ? nlohmann::json(value) : nlohmann::json(nullptr); }

namespace {

template <class Matrix>
nlohmann::json rows_of(const Matrix& matrix) {
  nlohmann::json rows = nlohmann::json::array();
  for (int a = 0; a < matrix.rows(); ++a) {
    nlohmann::json row = nlohmann::json::array();
    for (int b = 0; b < matrix.cols(); ++b) row.push_back(to_json(matrix(a, b)));
    rows.push_back(row);
  }
  return rows;
}

}  // namespace

nlohmann::json to_json(const Eigen::Matrix3d& matrix) { return rows_of(matrix); }
nlohmann::json to_json(const Matrix6& matrix) { return rows_of(matrix); }

nlohmann::json to_json(const network::StateSummary& s) {
  return {
      {"N", s.n_grains},
      {"Nc", s.n_backbone_contacts},
      {"z", to_json(s.coordination)},
      {"z_star", to_json(s.backbone_coordination)},
      {"x0", to_json(s.rattler_fraction)},
      {"phi", to_json(s.solid_fraction)},
      {"sigma", to_json(s.stress)},
      {"P", to_json(s.pressure)},
      {"K0", to_json(s.k0)},
      {"K0_normal_forces", to_json(s.k0_normal_forces)},
      {"K0_first_order", to_json(s.k0_first_order)},
      {"kappa", to_json(s.stiffness_level)},
      {"fabric", to_json(s.fabric)},
      {"c2", to_json(s.c2)},
      {"f2", to_json(s.f2)},
      {"force_imbalance", to_json(s.force_imbalance)},
      {"torque_imbalance", to_json(s.torque_imbalance)},
      {"n_rattlers", s.n_rattlers},
      {"n_geometric_contacts", s.n_geometric_contacts},
      {"n_stale_stored_contacts", s.n_stale_stored_contacts},
      {"volume", to_json(s.volume)},
      {"mean_diameter", to_json(s.mean_diameter)},
      {"mean_normal_force", to_json(s.mean_normal_force)},
      {"mean_overlap", to_json(s.mean_overlap)},
      {"kinetic_energy_per_grain", to_json(s.kinetic_energy_per_grain)},
      {"kinetic_ratio", to_json(s.kinetic_ratio)},
  };
}

}  // namespace granet::apps
