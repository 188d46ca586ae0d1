#pragma once
// What is imposed on the periodic cell: each of the six components of the stress tensor (Voigt
// order 11, 22, 33, 23, 31, 12) is either strain-rate- or stress-controlled. Compression
// positive (docs/conventions.md): a positive strain rate shortens the cell. The cell's velocity
// gradient stays symmetric under shear-stress control (it tilts, it does not spin).
#include <array>
#include <string>

#include <Eigen/Core>

namespace granet::dynamics {

enum class Control { strain_rate, stress };

/// The axes (a, b) of shear component k = 0, 1, 2: 23, 31, 12 (Voigt 4, 5, 6).
constexpr std::array<std::array<int, 2>, 3> kShearAxes{{{1, 2}, {2, 0}, {0, 1}}};

struct CellControl {
  std::array<Control, 3> mode{Control::strain_rate, Control::strain_rate, Control::strain_rate};
  /// Imposed sigma_aa on stress-controlled directions [Pa]; ignored elsewhere.
  Eigen::Vector3d stress = Eigen::Vector3d::Zero();
  /// Imposed strain rate [1/s] (tensor components, symmetric); the entries of
  /// stress-controlled components are ignored. The cell's velocity gradient is -strain_rate.
  Eigen::Matrix3d strain_rate = Eigen::Matrix3d::Zero();
  /// The shear components 23, 31, 12 (kShearAxes): stress- or strain-rate-controlled.
  std::array<Control, 3> shear_mode{Control::strain_rate, Control::strain_rate, Control::strain_rate};
  /// Imposed sigma_23, sigma_31, sigma_12 on stress-controlled shear components [Pa].
  Eigen::Vector3d shear_stress = Eigen::Vector3d::Zero();

  /// The cell held fixed.
  static CellControl fixed() { return {}; }
  /// sigma_11 = sigma_22 = sigma_33 = pressure, no shear stress.
  static CellControl isotropic(double pressure) { return triaxial(Eigen::Vector3d::Constant(pressure)); }
  /// All three normal stresses imposed, no shear stress.
  static CellControl triaxial(const Eigen::Vector3d& sigma) {
    CellControl c = with_shear_stress(Eigen::Vector3d::Zero());
    c.mode = {Control::stress, Control::stress, Control::stress};
    c.stress = sigma;
    return c;
  }
  /// The whole tensor imposed, in Voigt order 11, 22, 33, 23, 31, 12.
  static CellControl stress_tensor(const Eigen::Matrix<double, 6, 1>& voigt) {
    CellControl c = triaxial(voigt.head<3>());
    c.shear_stress = voigt.tail<3>();
    return c;
  }
  /// Oedometric: sigma_11 imposed, epsilon_22 = epsilon_33 = 0 exactly, no shear stress.
  static CellControl oedometric(double sigma1) {
    CellControl c = with_shear_stress(Eigen::Vector3d::Zero());
    c.mode = {Control::stress, Control::strain_rate, Control::strain_rate};
    c.stress = Eigen::Vector3d(sigma1, 0.0, 0.0);
    return c;
  }
  /// The same normal control with the shear strains held (shear strain rate 0): the cell does
  /// not tilt, whatever shear stress the assembly develops (as granet did before shear-stress control; --fixed-shear).
  CellControl with_fixed_shear() const {
    CellControl c = *this;
    c.shear_mode = {Control::strain_rate, Control::strain_rate, Control::strain_rate};
    return c;
  }
  bool stress_controlled(int axis) const { return mode[static_cast<std::size_t>(axis)] == Control::stress; }
  bool shear_stress_controlled(int k) const { return shear_mode[static_cast<std::size_t>(k)] == Control::stress; }
  bool any_stress_controlled() const {
    for (int k = 0; k < 3; ++k)
      if (stress_controlled(k) || shear_stress_controlled(k)) return true;
    return false;
  }
  /// The imposed stress tensor, zero on strain-rate-controlled components.
  Eigen::Matrix3d imposed_stress() const;
  /// "sigma11 = 10000 Pa, ..., sigma12 = 0 Pa", for reports and stored states.
  std::string describe() const;

private:
  static CellControl with_shear_stress(const Eigen::Vector3d& shear) {
    CellControl c;
    c.shear_mode = {Control::stress, Control::stress, Control::stress};
    c.shear_stress = shear;
    return c;
  }
};

}  // namespace granet::dynamics
