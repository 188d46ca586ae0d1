#pragma once
// JSON forms of granet results. Undefined quantities (NaN) become null.
#include <nlohmann/json.hpp>

#include <Eigen/Core>

#include "granet/core/matrix6.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::apps {

nlohmann::json to_json(double value);
nlohmann::json to_json(const Eigen::Matrix3d& matrix);
/// A 6x6 Voigt matrix, row by row.
nlohmann::json to_json(const Matrix6& matrix);
/// The object printed by `granet info --json`, also embedded as "state" by other commands.
nlohmann::json to_json(const network::StateSummary& summary);

}  // namespace granet::apps
