#include "granet/core/lammps_frame.hpp"

#include <Eigen/Geometry>

namespace granet {

bool is_lammps_frame(const Cell& cell) {
  const Eigen::Matrix3d& h = cell.h();
  return h(1, 0) == 0.0 && h(2, 0) == 0.0 && h(2, 1) == 0.0 && h(0, 0) > 0.0 && h(1, 1) > 0.0 && h(2, 2) > 0.0;
}

Eigen::Matrix3d lammps_frame_rotation(const Cell& cell) {
  if (is_lammps_frame(cell)) return Eigen::Matrix3d::Identity();
  const Eigen::Matrix3d& h = cell.h();
  const Eigen::Vector3d e1 = h.col(0).normalized();
  const Eigen::Vector3d e2 = (h.col(1) - h.col(1).dot(e1) * e1).normalized();
  Eigen::Matrix3d q;
  q.col(0) = e1;
  q.col(1) = e2;
  q.col(2) = e1.cross(e2);  // det h > 0, so c has a positive component along it
  return q;
}

Packing in_lammps_frame(const Packing& packing) {
  if (is_lammps_frame(packing.cell)) return packing;
  const Eigen::Matrix3d qt = lammps_frame_rotation(packing.cell).transpose();
  Packing p = packing;
  const Eigen::Vector3d& o = packing.cell.origin();
  Eigen::Matrix3d r = qt * packing.cell.h();
  r(1, 0) = r(2, 0) = r(2, 1) = 0.0;  // zero up to round-off by construction
  p.cell = Cell(r, o);
  for (auto& x : p.position) x = o + qt * (x - o);
  for (auto& v : p.velocity) v = qt * v;
  for (auto& w : p.angular_velocity) w = qt * w;
  for (auto& f : p.reported_force) f = qt * f;
  for (StoredContact& c : p.contacts) {
    c.tangential_force = qt * c.tangential_force;
    c.tangential_displacement = qt * c.tangential_displacement;
  }
  return p;
}

}  // namespace granet
