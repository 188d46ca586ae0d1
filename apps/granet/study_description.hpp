#pragma once
// What `granet study` computes (docs/study.md): the seed's states, samples, N, the sigma1 levels
// of the oedometric cycle and the contact laws; read from a JSON file and/or options, the
// defaults the seed's. The path of every series is the same list of levels.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace granet::apps {

struct StudyDescription {
  std::vector<std::string> states;  ///< any of DHi, DHo, DLi, DLo, LLi, LLo (default: all six)
  std::size_t samples = 1;          ///< per state, seeds first_seed, first_seed + 1, ...
  std::size_t n = 1000;             ///< grains per sample
  std::uint64_t first_seed = 1;
  std::vector<double> sigma1;       ///< loading levels [Pa] (default: the seed's 10 kPa ... 31.2 MPa)
  bool unload = true;               ///< then back down through the same levels
  std::vector<std::string> laws = {"hertz", "linear"};  ///< contact laws of the moduli
  double preparation_inertia = 1e-3;  ///< inertia number of the preparation (docs/preparation.md)
  double path_inertia = 1e-3;         ///< inertia number of the path (granet compress --inertia)
  std::int64_t stabilization_steps = 2000;
  std::string solver = "direct";      ///< of the moduli: direct or iterative
  /// Hold the shear strains in preparation and path instead of imposing zero shear stress (the
  /// studies made before shear-stress control: their study.json lacks the field).
  bool fixed_shear = false;
  /// DLo dilated along axis 1 only, the protocol until 24 December 2026 (the studies made before
  /// it: their study.json lacks the field).
  bool axial_dilation = false;
  /// Frictionless stages by the damped dynamics instead of FIRE (prepare --damped-dynamics), the
  /// route until 24 December 2026 (the studies made before: their study.json lacks the field).
  bool damped_dynamics = false;
  /// The DEM's time step in preparation and path (prepare/compress --dt-fraction); 0.1 until
  /// 24 December 2026 (the studies made before: their study.json lacks the field).
  double time_step_fraction = 0.2;

  StudyDescription();
  /// Throws InputError naming the field for a bad value.
  void validate() const;
};

/// One stored state of every series: its place on the path.
struct PathPoint {
  double sigma1;  ///< [Pa]
  bool loading;
};
/// The prepared state (at sigma1[0]), the rest of the loading branch, then the unloading one.
std::vector<PathPoint> study_path(const StudyDescription& description);

/// Reads the fields present in `json` over `description`; an unknown key is an InputError
/// naming `source`.
void read_study_description(const nlohmann::json& json, const std::string& source, StudyDescription& description);
nlohmann::json to_json(const StudyDescription& description);

}  // namespace granet::apps
