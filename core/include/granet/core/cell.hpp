#pragma once
// The periodic simulation cell: a parallelepiped spanned by three cell vectors.
#include <Eigen/Core>

namespace granet {

/// Periodic cell. The cell vectors are the columns of `h`; a point with fractional
/// coordinates s in [0,1)^3 sits at r = origin + h s (the h-matrix convention of HOOMD's
/// BoxDim). Sheared cells are representable; the readers produce orthogonal ones for now.
class Cell {
public:
  /// Unit cube at the origin.
  Cell();
  /// Throws InputError unless h is finite with positive determinant.
  explicit Cell(const Eigen::Matrix3d& h, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());
  static Cell orthogonal(double length1, double length2, double length3,
                         const Eigen::Vector3d& origin = Eigen::Vector3d::Zero());

  const Eigen::Matrix3d& h() const { return h_; }
  const Eigen::Vector3d& origin() const { return origin_; }
  double volume() const { return volume_; }
  bool is_orthogonal() const;
  /// Distances between opposite faces (the lengths, for an orthogonal cell).
  Eigen::Vector3d widths() const;

  Eigen::Vector3d to_fractional(const Eigen::Vector3d& r) const;
  Eigen::Vector3d to_cartesian(const Eigen::Vector3d& s) const;

  /// Nearest periodic image of a separation vector dr = r_j - r_i: returns
  /// dr + h * image with the integer shift `image` that makes it shortest (exact for
  /// orthogonal cells). `image` may be null.
  Eigen::Vector3d min_image(const Eigen::Vector3d& dr, Eigen::Vector3i* image = nullptr) const;
  /// Maps r into the cell; r_wrapped = r + h * image. `image` may be null.
  Eigen::Vector3d wrap(const Eigen::Vector3d& r, Eigen::Vector3i* image = nullptr) const;
  bool contains(const Eigen::Vector3d& r) const;

private:
  Eigen::Matrix3d h_;
  Eigen::Matrix3d h_inverse_;
  Eigen::Vector3d origin_;
  double volume_;
};

}  // namespace granet
