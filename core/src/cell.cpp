#include "granet/core/cell.hpp"

#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>

#include "granet/core/error.hpp"

namespace granet {

Cell::Cell() : Cell(Eigen::Matrix3d::Identity()) {}

Cell::Cell(const Eigen::Matrix3d& h, const Eigen::Vector3d& origin) : h_(h), origin_(origin) {
  GRANET_REQUIRE(h.allFinite() && origin.allFinite(), "cell: cell vectors and origin must be finite");
  volume_ = h.determinant();
  GRANET_REQUIRE(volume_ > 0.0, "cell: cell vectors must be right-handed with positive volume");
  h_inverse_ = h.inverse();
}

Cell Cell::orthogonal(double length1, double length2, double length3, const Eigen::Vector3d& origin) {
  GRANET_REQUIRE(length1 > 0.0 && length2 > 0.0 && length3 > 0.0,
                 "cell: lengths must be positive");
  return Cell(Eigen::Vector3d(length1, length2, length3).asDiagonal(), origin);
}

bool Cell::is_orthogonal() const {
  const Eigen::Matrix3d off = h_ - Eigen::Matrix3d(h_.diagonal().asDiagonal());
  return off.cwiseAbs().maxCoeff() == 0.0;
}

Eigen::Vector3d Cell::widths() const {
  Eigen::Vector3d w;
  for (int k = 0; k < 3; ++k) {
    const Eigen::Vector3d a = h_.col((k + 1) % 3);
    const Eigen::Vector3d b = h_.col((k + 2) % 3);
    w[k] = volume_ / a.cross(b).norm();
  }
  return w;
}

Eigen::Vector3d Cell::to_fractional(const Eigen::Vector3d& r) const { return h_inverse_ * (r - origin_); }

Eigen::Vector3d Cell::to_cartesian(const Eigen::Vector3d& s) const { return origin_ + h_ * s; }

Eigen::Vector3d Cell::min_image(const Eigen::Vector3d& dr, Eigen::Vector3i* image) const {
  const Eigen::Vector3d s = h_inverse_ * dr;
  const Eigen::Vector3i shift(-static_cast<int>(std::lround(s[0])), -static_cast<int>(std::lround(s[1])),
                              -static_cast<int>(std::lround(s[2])));
  if (image) *image = shift;
  return dr + h_ * shift.cast<double>();
}

Eigen::Vector3d Cell::wrap(const Eigen::Vector3d& r, Eigen::Vector3i* image) const {
  const Eigen::Vector3d s = to_fractional(r);
  Eigen::Vector3i shift;
  for (int k = 0; k < 3; ++k) shift[k] = -static_cast<int>(std::floor(s[k]));
  Eigen::Vector3d wrapped = r + h_ * shift.cast<double>();
  // Rounding can leave a coordinate exactly on the upper face; fold it back.
  const Eigen::Vector3d sw = to_fractional(wrapped);
  for (int k = 0; k < 3; ++k) {
    if (sw[k] >= 1.0) {
      shift[k] -= 1;
      wrapped -= h_.col(k);
    }
  }
  if (image) *image = shift;
  return wrapped;
}

bool Cell::contains(const Eigen::Vector3d& r) const {
  const Eigen::Vector3d s = to_fractional(r);
  return (s.array() >= 0.0).all() && (s.array() < 1.0).all();
}

}  // namespace granet
