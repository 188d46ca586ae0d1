#include <gtest/gtest.h>

#include "granet/core/cell.hpp"
#include "granet/core/error.hpp"

namespace granet {

TEST(Cell, OrthogonalVolumeAndWidths) {
  const Cell cell = Cell::orthogonal(2.0, 3.0, 4.0, Eigen::Vector3d(1.0, -1.0, 0.5));
  EXPECT_DOUBLE_EQ(cell.volume(), 24.0);
  EXPECT_TRUE(cell.is_orthogonal());
  EXPECT_TRUE(cell.widths().isApprox(Eigen::Vector3d(2.0, 3.0, 4.0), 1e-15));
}

TEST(Cell, FractionalRoundTrip) {
  Eigen::Matrix3d h;
  h << 2.0, 0.3, 0.1, 0.0, 3.0, 0.2, 0.0, 0.0, 4.0;  // sheared: columns are cell vectors
  const Cell cell(h, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_FALSE(cell.is_orthogonal());
  const Eigen::Vector3d r(0.7, -2.0, 9.0);
  EXPECT_TRUE(cell.to_cartesian(cell.to_fractional(r)).isApprox(r, 1e-14));
}

TEST(Cell, MinimumImageGivesShortestSeparationAndItsShift) {
  const Cell cell = Cell::orthogonal(10.0, 10.0, 10.0);
  Eigen::Vector3i image;
  const Eigen::Vector3d dr = cell.min_image(Eigen::Vector3d(9.0, -6.0, 4.0), &image);
  EXPECT_TRUE(dr.isApprox(Eigen::Vector3d(-1.0, 4.0, 4.0), 1e-15));
  EXPECT_EQ(image, Eigen::Vector3i(-1, 1, 0));
}

TEST(Cell, WrapMapsIntoCellAndReportsShift) {
  const Cell cell = Cell::orthogonal(2.0, 2.0, 2.0);
  Eigen::Vector3i image;
  const Eigen::Vector3d r = cell.wrap(Eigen::Vector3d(-0.5, 4.5, 2.0), &image);
  EXPECT_TRUE(r.isApprox(Eigen::Vector3d(1.5, 0.5, 0.0), 1e-15));
  EXPECT_EQ(image, Eigen::Vector3i(1, -2, -1));
  EXPECT_TRUE(cell.contains(r));
}

TEST(Cell, RejectsDegenerateOrLeftHandedCells) {
  EXPECT_THROW(Cell::orthogonal(1.0, 0.0, 1.0), InputError);
  Eigen::Matrix3d left = Eigen::Matrix3d::Identity();
  left(2, 2) = -1.0;
  EXPECT_THROW(Cell{left}, InputError);
}

}  // namespace granet
