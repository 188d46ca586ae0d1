#include "study_description.hpp"

#include <algorithm>
#include <cmath>

#include "granet/core/error.hpp"
#include "granet/dynamics/compression.hpp"
#include "granet/dynamics/preparation.hpp"
#include "granet/network/contact_stiffness.hpp"

namespace granet::apps {

StudyDescription::StudyDescription()
    : states(dynamics::preparation_states()), sigma1(dynamics::seed_levels()) {}

void StudyDescription::validate() const {
  GRANET_REQUIRE(!states.empty(), "study: states: at least one state");
  for (const std::string& s : states) {
    const auto& known = dynamics::preparation_states();
    GRANET_REQUIRE(std::find(known.begin(), known.end(), s) != known.end(),
                   "study: states: '" + s + "' is not one of DHi, DHo, DLi, DLo, LLi, LLo");
    GRANET_REQUIRE(std::count(states.begin(), states.end(), s) == 1, "study: states: '" + s + "' given twice");
  }
  GRANET_REQUIRE(samples >= 1, "study: samples: at least 1");
  GRANET_REQUIRE(n >= 10, "study: n: at least 10 grains");
  GRANET_REQUIRE(!sigma1.empty(), "study: sigma1: at least one level");
  for (std::size_t k = 0; k < sigma1.size(); ++k) {
    GRANET_REQUIRE(std::isfinite(sigma1[k]) && sigma1[k] > 0.0, "study: sigma1: levels must be positive");
    GRANET_REQUIRE(k == 0 || sigma1[k] > sigma1[k - 1], "study: sigma1: levels must increase");
  }
  GRANET_REQUIRE(!laws.empty(), "study: laws: at least one contact law");
  for (const std::string& law : laws) network::parse_contact_law(law);
  GRANET_REQUIRE(preparation_inertia > 0.0 && path_inertia > 0.0, "study: inertia numbers must be positive");
  GRANET_REQUIRE(stabilization_steps >= 0, "study: stabilization_steps: not negative");
  // The engine's own check of the fraction, named as the study's field.
  dynamics::EngineParameters engine;
  engine.time_step_fraction = time_step_fraction;
  try {
    engine.validate();
  } catch (const InputError& e) {
    throw InputError(std::string("study: time_step_fraction: ") + e.what());
  }
  GRANET_REQUIRE(solver == "direct" || solver == "iterative", "study: solver: direct or iterative");
}

std::vector<PathPoint> study_path(const StudyDescription& d) {
  std::vector<PathPoint> path;
  for (double s : d.sigma1) path.push_back({s, true});
  if (d.unload)
    for (std::size_t k = d.sigma1.size() - 1; k-- > 0;) path.push_back({d.sigma1[k], false});
  return path;
}

void read_study_description(const nlohmann::json& j, const std::string& source, StudyDescription& d) {
  GRANET_REQUIRE(j.is_object(), source + ": a study description is one JSON object");
  try {
    for (const auto& [key, value] : j.items()) {
      if (key == "states") d.states = value.get<std::vector<std::string>>();
      else if (key == "samples") d.samples = value.get<std::size_t>();
      else if (key == "n") d.n = value.get<std::size_t>();
      else if (key == "first_seed") d.first_seed = value.get<std::uint64_t>();
      else if (key == "sigma1") d.sigma1 = value.get<std::vector<double>>();
      else if (key == "unload") d.unload = value.get<bool>();
      else if (key == "laws") d.laws = value.get<std::vector<std::string>>();
      else if (key == "preparation_inertia") d.preparation_inertia = value.get<double>();
      else if (key == "path_inertia") d.path_inertia = value.get<double>();
      else if (key == "stabilization_steps") d.stabilization_steps = value.get<std::int64_t>();
      else if (key == "solver") d.solver = value.get<std::string>();
      else if (key == "fixed_shear") d.fixed_shear = value.get<bool>();
      else if (key == "axial_dilation") d.axial_dilation = value.get<bool>();
      else if (key == "damped_dynamics") d.damped_dynamics = value.get<bool>();
      else if (key == "time_step_fraction") d.time_step_fraction = value.get<double>();
      else throw InputError(source + ": unknown field '" + key + "' (docs/study.md lists the fields)");
    }
  } catch (const nlohmann::json::exception& e) {
    throw InputError(source + ": " + e.what());
  }
}

nlohmann::json to_json(const StudyDescription& d) {
  return {{"states", d.states},
          {"samples", d.samples},
          {"n", d.n},
          {"first_seed", d.first_seed},
          {"sigma1", d.sigma1},
          {"unload", d.unload},
          {"laws", d.laws},
          {"preparation_inertia", d.preparation_inertia},
          {"path_inertia", d.path_inertia},
          {"stabilization_steps", d.stabilization_steps},
          {"solver", d.solver},
          {"fixed_shear", d.fixed_shear},
          {"axial_dilation", d.axial_dilation},
          {"damped_dynamics", d.damped_dynamics},
          {"time_step_fraction", d.time_step_fraction}};
}

}  // namespace granet::apps
