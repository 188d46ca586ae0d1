#pragma once
// Mass and moment of inertia of a solid spherical grain: one definition for the DEM, the
// vibration problem and the state summary.
namespace granet {

/// V = pi D^3 / 6 [m^3].
inline double grain_volume(double diameter) {
  constexpr double kPi = 3.14159265358979323846;
  return kPi * diameter * diameter * diameter / 6.0;
}

/// m = rho pi D^3 / 6 [kg].
inline double grain_mass(double diameter, double density) {
  constexpr double kPi = 3.14159265358979323846;
  return density * kPi * diameter * diameter * diameter / 6.0;
}

/// I = m D^2 / 10 [kg m^2] (a homogeneous sphere: 2/5 m R^2).
inline double grain_moment_of_inertia(double mass, double diameter) { return 0.1 * mass * diameter * diameter; }

}  // namespace granet
