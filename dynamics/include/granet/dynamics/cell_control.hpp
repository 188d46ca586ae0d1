#pragma once
// What is imposed on the periodic cell: each normal direction is either strain-rate- or
// stress-controlled; shear components are strain-rate-controlled. Compression positive
// (docs/conventions.md): a positive strain rate shortens the cell.
#include <array>
#include <string>

#include <Eigen/Core>

namespace granet::dynamics {

enum class Control { strain_rate, stress };

struct CellControl {
  std::array<Control, 3> mode{Control::strain_rate, Control::strain_rate, Control::strain_rate};
  /// Imposed sigma_aa on stress-controlled directions [Pa]; ignored elsewhere.
  Eigen::Vector3d stress = Eigen::Vector3d::Zero();
  /// Imposed strain rate [1/s] (tensor components, symmetric); diagonal entries of
  /// stress-controlled directions are ignored. The cell's velocity gradient is -strain_rate.
  Eigen::Matrix3d strain_rate = Eigen::Matrix3d::Zero();

  /// The cell held fixed.
  static CellControl fixed() { return {}; }
  /// sigma_11 = sigma_22 = sigma_33 = pressure.
  static CellControl isotropic(double pressure) { return triaxial(Eigen::Vector3d::Constant(pressure)); }
  /// All three normal stresses imposed.
  static CellControl triaxial(const Eigen::Vector3d& sigma) {
    CellControl c;
    c.mode = {Control::stress, Control::stress, Control::stress};
    c.stress = sigma;
    return c;
  }
  /// Oedometric: sigma_11 imposed, epsilon_22 = epsilon_33 = 0 exactly.
  static CellControl oedometric(double sigma1) {
    CellControl c;
    c.mode = {Control::stress, Control::strain_rate, Control::strain_rate};
    c.stress = Eigen::Vector3d(sigma1, 0.0, 0.0);
    return c;
  }
  bool stress_controlled(int axis) const { return mode[static_cast<std::size_t>(axis)] == Control::stress; }
  /// "stress 1e4,1e4,1e4", for reports and stored states.
  std::string describe() const;
};

}  // namespace granet::dynamics
