#include "granet/network/rigidity_block.hpp"

#include <Eigen/Geometry>

namespace granet::network {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& a) {
  Eigen::Matrix3d m;
  m << 0.0, -a[2], a[1], a[2], 0.0, -a[0], -a[1], a[0], 0.0;
  return m;
}

}  // namespace

Eigen::Matrix3d contact_frame(const Eigen::Vector3d& normal) {
  Eigen::Index least = 0;
  normal.cwiseAbs().minCoeff(&least);
  const Eigen::Vector3d t1 = normal.cross(Eigen::Vector3d::Unit(least)).normalized();
  const Eigen::Vector3d t2 = normal.cross(t1);
  Eigen::Matrix3d frame;
  frame.row(0) = normal.transpose();
  frame.row(1) = t1.transpose();
  frame.row(2) = t2.transpose();
  return frame;
}

Matrix3x6 strain_columns(const Eigen::Vector3d& r) {
  Matrix3x6 e = Matrix3x6::Zero();
  e(0, 0) = r[0];
  e(1, 1) = r[1];
  e(2, 2) = r[2];
  e(1, 3) = 0.5 * r[2];  // gamma23 = 2 eps23
  e(2, 3) = 0.5 * r[1];
  e(0, 4) = 0.5 * r[2];  // gamma31
  e(2, 4) = 0.5 * r[0];
  e(0, 5) = 0.5 * r[1];  // gamma12
  e(1, 5) = 0.5 * r[0];
  return e;
}

RigidityBlock rigidity_block(const Contact& contact, double radius_i, double radius_j) {
  RigidityBlock block;
  block.frame = contact_frame(contact.normal);
  // theta x (R n) = -R [n]x theta.
  const Eigen::Matrix3d n_cross = cross_matrix(contact.normal);
  block.grains.block<3, 3>(0, 0) = block.frame;
  block.grains.block<3, 3>(0, 3) = -radius_i * block.frame * n_cross;
  block.grains.block<3, 3>(0, 6) = -block.frame;
  block.grains.block<3, 3>(0, 9) = -radius_j * block.frame * n_cross;
  block.strain = block.frame * strain_columns(contact.branch);
  return block;
}

}  // namespace granet::network
