#include <gtest/gtest.h>

#include <Eigen/LU>

#include "granet/core/lammps_frame.hpp"
#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::expect_input_error;
using testing::text_file;

std::string frame(long step, const std::string& header, const std::string& atoms, int n = 2,
                  const std::string& box = "ITEM: BOX BOUNDS pp pp pp\n0 10\n-5 5\n0 20\n") {
  return "ITEM: TIMESTEP\n" + std::to_string(step) + "\nITEM: NUMBER OF ATOMS\n" + std::to_string(n) + "\n" + box +
         "ITEM: ATOMS " + header + "\n" + atoms;
}

TEST(LammpsDump, ReadsAnyColumnOrderAndOptionalColumns) {
  const std::string path = text_file(
      "cols.dump", frame(100, "x radius id type z y vx vy vz omegax omegay omegaz fx fy fz",
                         "1 0.5 7 1 2 3 0.1 0.2 0.3 1 2 3 -1 -2 -3\n4 0.25 8 2 5 -1 0 0 0 0 0 0 0 0 0\n"));
  const Packing p = read_lammps_dump(path);
  ASSERT_EQ(p.n_grains(), 2u);
  EXPECT_EQ(p.id[0], 7);
  EXPECT_TRUE(p.position[0].isApprox(Eigen::Vector3d(1, 3, 2)));
  EXPECT_DOUBLE_EQ(p.diameter[1], 0.5);
  EXPECT_TRUE(p.velocity[0].isApprox(Eigen::Vector3d(0.1, 0.2, 0.3)));
  EXPECT_TRUE(p.angular_velocity[0].isApprox(Eigen::Vector3d(1, 2, 3)));
  ASSERT_EQ(p.reported_force.size(), 2u);
  EXPECT_TRUE(p.reported_force[0].isApprox(Eigen::Vector3d(-1, -2, -3)));
  EXPECT_TRUE(p.cell.origin().isApprox(Eigen::Vector3d(0, -5, 0)));
  EXPECT_TRUE(p.cell.h().diagonal().isApprox(Eigen::Vector3d(10, 10, 20)));
}

TEST(LammpsDump, DiameterAndScaledCoordinates) {
  const std::string path = text_file("scaled.dump", frame(0, "id xs ys zs diameter", "1 0.5 0.5 0.25 2\n2 0 0.1 0 1\n"));
  const Packing p = read_lammps_dump(path);
  EXPECT_TRUE(p.position[0].isApprox(Eigen::Vector3d(5, 0, 5)));
  EXPECT_DOUBLE_EQ(p.diameter[0], 2.0);
  EXPECT_TRUE(p.velocity[0].isZero());
  EXPECT_TRUE(p.reported_force.empty());
}

TEST(LammpsDump, ReadsATriclinicBoxFromItsBoundingBox) {
  // LAMMPS writes the bounding box of the tilted cell: xlo_bound = xlo + min(0, xy, xz, xy + xz),
  // xhi_bound = xhi + max(...), ylo_bound = ylo + min(0, yz), yhi_bound = yhi + max(0, yz).
  const std::string box = "ITEM: BOX BOUNDS xy xz yz pp pp pp\n-1.5 11 1\n-2 5.5 -1.5\n0 20 0.5\n";
  const Packing p = read_lammps_dump(text_file("tilted.dump", frame(0, "id xs ys zs radius", "1 0.5 0.5 0.5 1\n2 0 0 0 1\n", 2, box)));
  Eigen::Matrix3d h;
  h << 10, 1, -1.5, 0, 7, 0.5, 0, 0, 20;  // xy = 1, xz = -1.5, yz = 0.5
  EXPECT_TRUE(p.cell.h().isApprox(h, 1e-15)) << p.cell.h();
  EXPECT_TRUE(p.cell.origin().isApprox(Eigen::Vector3d(0, -2, 0), 1e-15)) << p.cell.origin();
  EXPECT_TRUE(p.position[0].isApprox(p.cell.origin() + 0.5 * h.rowwise().sum(), 1e-15));  // fractional coordinates
}

TEST(LammpsDump, ATiltedCellIsWrittenRotatedIntoLammpsFrame) {
  // A cell tilted by a symmetric shear (as shear-stress control leaves it), with motion and
  // stored forces: written, it comes back as the same packing seen from rotated axes.
  Packing p = testing::perturbed_fcc(2, 1e-3, 1e-4, 0.0, 1e-4, 5);
  Eigen::Matrix3d shear = Eigen::Matrix3d::Identity();
  shear(0, 1) = shear(1, 0) = 2e-3;
  shear(1, 2) = shear(2, 1) = -1e-3;
  for (auto& x : p.position) x = shear * x;
  p.cell = Cell(shear * p.cell.h(), p.cell.origin());
  p.velocity[3] = Eigen::Vector3d(1e-3, -2e-3, 3e-3);
  p.angular_velocity[5] = Eigen::Vector3d(0.5, 0.1, -0.2);
  const std::string path = testing::scratch_path("tilted-written.dump");
  write_lammps_dump(path, p);
  const Packing q = read_lammps_dump(path);
  const Eigen::Matrix3d& h = q.cell.h();
  EXPECT_EQ(h(1, 0), 0.0);
  EXPECT_EQ(h(2, 0), 0.0);
  EXPECT_EQ(h(2, 1), 0.0);
  // The same lattice (its metric h^T h) and the same distances, speeds and spins.
  EXPECT_TRUE((h.transpose() * h).isApprox(p.cell.h().transpose() * p.cell.h(), 1e-14));
  ASSERT_EQ(q.n_grains(), p.n_grains());
  for (std::size_t k = 1; k < p.n_grains(); ++k) {
    const double before = p.cell.min_image(p.position[k] - p.position[0]).norm();
    const double after = q.cell.min_image(q.position[k] - q.position[0]).norm();
    EXPECT_NEAR(after / before, 1.0, 1e-13) << k;
  }
  EXPECT_NEAR(q.velocity[3].norm(), p.velocity[3].norm(), 1e-18);
  EXPECT_NEAR(q.angular_velocity[5].norm(), p.angular_velocity[5].norm(), 1e-15);
  // The rotation is that of h's QR decomposition: R = Q^T h, as written.
  const Eigen::Matrix3d q_rotation = lammps_frame_rotation(p.cell);
  EXPECT_TRUE((q_rotation.transpose() * q_rotation).isIdentity(1e-15));
  EXPECT_NEAR(q_rotation.determinant(), 1.0, 1e-15);
  EXPECT_TRUE((q_rotation.transpose() * p.velocity[3]).isApprox(q.velocity[3], 1e-14));
  // And a cell already in that frame is written as it is, bit for bit.
  write_lammps_dump(path, q);
  const Packing again = read_lammps_dump(path);
  EXPECT_EQ(again.cell.h(), q.cell.h());
  EXPECT_EQ(again.position[7], q.position[7]);
}

TEST(LammpsDump, PicksFramesLastByDefault) {
  const std::string path = text_file("frames.dump", frame(0, "id x y z radius", "1 1 1 1 1\n2 4 1 1 1\n") +
                                                       frame(50, "id x y z radius", "1 2 1 1 1\n2 5 1 1 1\n") +
                                                       frame(90, "id x y z radius", "1 3 1 1 1\n2 6 1 1 1\n"));
  EXPECT_DOUBLE_EQ(read_lammps_dump(path).position[0][0], 3.0);
  EXPECT_DOUBLE_EQ(read_lammps_dump(path, 0).position[0][0], 1.0);
  EXPECT_DOUBLE_EQ(read_lammps_dump(path, 1).position[0][0], 2.0);
  EXPECT_DOUBLE_EQ(read_lammps_dump(path, -3).position[0][0], 1.0);
  expect_input_error([&] { read_lammps_dump(path, 3); }, {"frame 3", "3 frame(s)"});
  ReadOptions options;
  options.frame = 1;
  EXPECT_EQ(read_packing(path, options).format, PackingFormat::lammps_dump);
}

TEST(LammpsDump, RoundTripsThroughTheWriter) {
  Packing p = testing::simple_cubic(3, 2e-3, 1e-3);
  p.velocity[4] = Eigen::Vector3d(1e-3, -2e-3, 3e-3);
  p.angular_velocity[5] = Eigen::Vector3d(0.5, 0.25, -1.0);
  const std::string path = testing::scratch_path("roundtrip.dump");
  write_lammps_dump(path, p, 1234);
  const Packing back = read_packing(path).packing;
  ASSERT_EQ(back.n_grains(), p.n_grains());
  for (std::size_t k = 0; k < p.n_grains(); ++k) {
    EXPECT_EQ(back.position[k], p.position[k]);
    EXPECT_EQ(back.diameter[k], p.diameter[k]);
    EXPECT_EQ(back.velocity[k], p.velocity[k]);
    EXPECT_EQ(back.angular_velocity[k], p.angular_velocity[k]);
  }
}

TEST(LammpsDump, BadInputNamesFileLineAndField) {
  const std::string atoms = "1 1 1 1 1\n2 4 1 1 1\n";
  expect_input_error([] { read_lammps_dump(text_file("none.dump", "hello\n")); }, {"none.dump", "ITEM: TIMESTEP"});
  expect_input_error([&] { read_lammps_dump(text_file("trunc.dump", frame(0, "id x y z radius", "1 1 1 1 1\n"))); },
                     {"trunc.dump:9", "expected 2 atom lines, found 1", "truncated"});
  expect_input_error([&] { read_lammps_dump(text_file("trunc2.dump", "ITEM: TIMESTEP\n0\nITEM: NUMBER OF ATOMS\n")); },
                     {"trunc2.dump", "truncated"});
  expect_input_error([&] { read_lammps_dump(text_file("extra.dump", frame(0, "id x y z radius", atoms + "3 5 1 1 1\n"))); },
                     {"extra.dump:12", "more atom lines"});
  expect_input_error([&] { read_lammps_dump(text_file("noid.dump", frame(0, "x y z radius", "1 1 1 1\n2 2 2 1\n"))); },
                     {"noid.dump:9: ATOMS", "missing column 'id'"});
  expect_input_error([&] { read_lammps_dump(text_file("noz.dump", frame(0, "id x y radius", "1 1 1 1\n2 2 2 1\n"))); },
                     {"missing column 'z'"});
  expect_input_error([&] { read_lammps_dump(text_file("norad.dump", frame(0, "id x y z", "1 1 1 1\n2 2 2 1\n"))); },
                     {"missing column 'radius'"});
  expect_input_error([&] { read_lammps_dump(text_file("short.dump", frame(0, "id x y z radius", "1 1 1 1 1\n2 4 1 1\n"))); },
                     {"short.dump:11", "expected 5 columns, found 4"});
  expect_input_error([&] { read_lammps_dump(text_file("nan.dump", frame(0, "id x y z radius", "1 1 nan 1 1\n2 4 1 1 1\n"))); },
                     {"nan.dump:10: y", "not finite"});
  expect_input_error([&] { read_lammps_dump(text_file("rad.dump", frame(0, "id x y z radius", "1 1 1 1 -1\n2 4 1 1 1\n"))); },
                     {"rad.dump:10: radius", "positive"});
  expect_input_error([&] { read_packing(text_file("dupid.dump", frame(0, "id x y z radius", "1 1 1 1 1\n1 4 1 1 1\n"))); },
                     {"dupid.dump:11: id", "duplicate id 1 (first on line 10)"});
  expect_input_error(
      [&] { read_lammps_dump(text_file("wall.dump", frame(0, "id x y z radius", atoms, 2, "ITEM: BOX BOUNDS pp pp fm\n0 10\n0 10\n0 10\n"))); },
      {"wall.dump:5: BOX BOUNDS", "'fm'", "not periodic"});
  expect_input_error(
      [&] { read_lammps_dump(text_file("tri.dump", frame(0, "id x y z radius", atoms, 2, "ITEM: BOX BOUNDS xy xz yz pp pp pp\n0 10 0.5\n0 10 x\n0 10 0\n"))); },
      {"tri.dump:7: xz"});
  expect_input_error(
      [&] { read_lammps_dump(text_file("box.dump", frame(0, "id x y z radius", atoms, 2, "ITEM: BOX BOUNDS pp pp pp\n0 10\n5 1\n0 10\n"))); },
      {"box.dump:7", "yhi must exceed ylo"});
  expect_input_error([&] { read_lammps_dump(text_file("count.dump", frame(0, "id x y z radius", atoms, 0))); },
                     {"count.dump:4: NUMBER OF ATOMS", "positive"});
}

TEST(FormatDetection, FromContent) {
  EXPECT_EQ(detect_format(text_file("a.dump", frame(0, "id x y z radius", "1 1 1 1 1\n2 4 1 1 1\n"))), PackingFormat::lammps_dump);
  EXPECT_EQ(detect_format(text_file("a.txt", "1 1 1\n1 0 0 0 1\n")), PackingFormat::plain_text);
  expect_input_error([] { detect_format(text_file("zero.bin", "")); }, {"zero.bin", "empty file"});
  EXPECT_EQ(parse_format_name("lammps"), PackingFormat::lammps_dump);
  expect_input_error([] { parse_format_name("xyz"); }, {"packing format", "xyz"});
}

TEST(FormatDetection, ForcedFormatOverridesContent) {
  ReadOptions options;
  options.format = PackingFormat::lammps_dump;
  expect_input_error([&] { read_packing(text_file("forced.txt", "5 5 5\n1 1 1 1 1\n"), options); }, {"ITEM: TIMESTEP"});
}

}  // namespace
}  // namespace granet
