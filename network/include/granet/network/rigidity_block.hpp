#pragma once
// The rigidity matrix G, one contact at a time (seed eq. A3). For contact i-j with unit
// normal n (from i to j), branch vector r_ij and radii R_i, R_j, the relative displacement is
//   du = u_i + theta_i x (R_i n) - u_j + theta_j x (R_j n) + eps . r_ij,
// expressed in the contact's frame (n, t1, t2), so that its first component is the increase of
// the overlap and the local stiffness is diag(K_N, K_T, K_T) (eq. A2).
// Strains are Voigt 6-vectors (11, 22, 33, 23, 31, 12) with engineering shear; compression > 0.
#include <Eigen/Core>

#include "granet/core/matrix6.hpp"
#include "granet/network/contact_network.hpp"

namespace granet::network {

using Matrix3x12 = Eigen::Matrix<double, 3, 12>;
using Matrix3x6 = Eigen::Matrix<double, 3, 6>;

/// Rows n, t1, t2: an orthonormal right-handed frame; t1 is built from the coordinate axis least
/// aligned with n, so the frame is a deterministic function of n.
Eigen::Matrix3d contact_frame(const Eigen::Vector3d& normal);

/// d(eps . r)/d(strain): the 3x6 matrix E(r) with eps . r = E(r) e for the Voigt strain e.
Matrix3x6 strain_columns(const Eigen::Vector3d& branch);

struct RigidityBlock {
  Eigen::Matrix3d frame;  ///< rows n, t1, t2
  Matrix3x12 grains;      ///< columns u_i (3), theta_i (3), u_j (3), theta_j (3)
  Matrix3x6 strain;       ///< columns: the six Voigt strains
};

RigidityBlock rigidity_block(const Contact& contact, double radius_i, double radius_j);

}  // namespace granet::network
