#include <gtest/gtest.h>

#include "granet/core/packing_io.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::expect_input_error;
using testing::text_file;

TEST(PlainText, ReadsCellGrainsAndComments) {
  const std::string path = text_file("good.txt",
                                     "# a comment\n"
                                     "4 5 6\n"
                                     "\n"
                                     "7 1 1 1 1.0\n"
                                     "  # indented comment\n"
                                     "9 3 4 5 0.5\n");
  const Packing p = read_plain_text(path);
  ASSERT_EQ(p.n_grains(), 2u);
  EXPECT_EQ(p.id[1], 9);
  EXPECT_TRUE(p.cell.h().diagonal().isApprox(Eigen::Vector3d(4, 5, 6)));
  EXPECT_TRUE(p.position[1].isApprox(Eigen::Vector3d(3, 4, 5)));
  EXPECT_DOUBLE_EQ(p.diameter[1], 0.5);
  EXPECT_FALSE(p.has_contacts);
}

TEST(PlainText, RoundTripsExactly) {
  Packing p = testing::face_centred_cubic(2, 1e-3, 1e-4);
  p.position[3] += Eigen::Vector3d(1.234567890123e-7, 0, 0);
  const std::string path = testing::scratch_path("roundtrip.txt");
  write_plain_text(path, p);
  const ReadResult back = read_packing(path);
  EXPECT_EQ(back.format, PackingFormat::plain_text);
  ASSERT_EQ(back.packing.n_grains(), p.n_grains());
  for (std::size_t k = 0; k < p.n_grains(); ++k) {
    EXPECT_EQ(back.packing.position[k], p.position[k]);  // 17 digits: bitwise
    EXPECT_EQ(back.packing.diameter[k], p.diameter[k]);
    EXPECT_EQ(back.packing.id[k], p.id[k]);
  }
}

TEST(PlainText, ATiltedCellRoundTripsInLammpsFrame) {
  // An upper-triangular (LAMMPS-frame) tilted cell is written as L1 L2 L3 xy xz yz, bit for bit.
  Packing p = testing::face_centred_cubic(2, 1e-3, 1e-4);
  Eigen::Matrix3d h = p.cell.h();
  h(0, 1) = 3e-6;
  h(0, 2) = -2e-6;
  h(1, 2) = 1e-6;
  p.cell = Cell(h);
  const std::string path = testing::scratch_path("tilted.txt");
  write_plain_text(path, p);
  const Packing back = read_plain_text(path);
  EXPECT_EQ(back.cell.h(), h);
  for (std::size_t k = 0; k < p.n_grains(); ++k) EXPECT_EQ(back.position[k], p.position[k]);
  // A general tilt is rotated into that frame first (docs/formats.md): the same lattice.
  Eigen::Matrix3d general = h;
  general(1, 0) = 3e-6;
  p.cell = Cell(general);
  write_plain_text(path, p);
  const Eigen::Matrix3d r = read_plain_text(path).cell.h();
  EXPECT_EQ(r(1, 0), 0.0);
  EXPECT_TRUE((r.transpose() * r).isApprox(general.transpose() * general, 1e-14));
}

TEST(PlainText, WrapsGrainsOutsideTheCellWithANote) {
  const std::string path = text_file("outside.txt", "4 4 4\n1 -1 1 1 1\n2 2 2 9 1\n");
  const ReadResult r = read_packing(path);
  EXPECT_TRUE(r.packing.position[0].isApprox(Eigen::Vector3d(3, 1, 1)));
  EXPECT_TRUE(r.packing.position[1].isApprox(Eigen::Vector3d(2, 2, 1)));
  ASSERT_EQ(r.notes.size(), 1u);
  EXPECT_NE(r.notes[0].find("2 grain(s)"), std::string::npos);
}

// Found while fuzzing (inputs crafted for the fuzz target, fuzz/corpus/plain_text/far_outside_*):
// the wrap counted the cells in an int, which overflowed; such a grain is a unit or cell
// mistake, reported as one.
TEST(PlainText, AGrainMillionsOfCellsAwayIsAnInputError) {
  expect_input_error([] { read_packing(text_file("far.txt", "1 1 1\n7 3e9 0 0 0.1\n")); },
                     {"far.txt", "grain 7", "cell lengths from the cell"});
  expect_input_error([] { read_packing(text_file("tiny.txt", "1e-300 1 1\n7 1e300 0 0 1\n")); },
                     {"tiny.txt", "grain 7", "cell lengths from the cell"});
  // Far, but within reach: wrapped as usual.
  const ReadResult r = read_packing(text_file("near.txt", "1 1 1\n7 1000.5 0 0 0.1\n"));
  EXPECT_NEAR(r.packing.position[0][0], 0.5, 1e-9);
}

TEST(PlainText, BadInputNamesFileLineAndField) {
  expect_input_error([] { read_plain_text(text_file("empty.txt", "")); }, {"empty.txt", "empty file"});
  expect_input_error([] { read_plain_text(text_file("comments.txt", "# only\n\n")); }, {"empty file"});
  expect_input_error([] { read_plain_text(text_file("nogrs.txt", "1 1 1\n")); }, {"no grains"});
  expect_input_error([] { read_plain_text(text_file("cell2.txt", "1 1\n")); }, {"cell2.txt:1", "3 cell lengths"});
  expect_input_error([] { read_plain_text(text_file("cell5.txt", "1 1 1 0 0\n")); }, {"cell5.txt:1", "'L1 L2 L3 xy xz yz'"});
  expect_input_error([] { read_plain_text(text_file("cellneg.txt", "1 -1 1\n")); }, {":1: L2", "positive"});
  expect_input_error([] { read_plain_text(text_file("fields.txt", "5 5 5\n1 1 1 1 1\n2 1 1 1\n")); },
                     {"fields.txt:3", "expected 5 fields"});
  expect_input_error([] { read_plain_text(text_file("nan.txt", "5 5 5\n1 nan 1 1 1\n")); }, {"nan.txt:2: x", "not finite"});
  expect_input_error([] { read_plain_text(text_file("inf.txt", "5 5 5\n1 1 1 inf 1\n")); }, {":2: z", "not finite"});
  expect_input_error([] { read_plain_text(text_file("word.txt", "5 5 5\n1 1 abc 1 1\n")); }, {":2: y", "not a number"});
  expect_input_error([] { read_plain_text(text_file("diam.txt", "5 5 5\n1 1 1 1 0\n")); }, {":2: diameter", "positive"});
  expect_input_error([] { read_plain_text(text_file("id.txt", "5 5 5\n1.5 1 1 1 1\n")); }, {":2: id", "not an integer"});
  expect_input_error([] { read_packing(text_file("dup.txt", "5 5 5\n1 1 1 1 1\n1 3 3 3 1\n")); }, {"dup.txt:3: id", "duplicate id 1 (first on line 2)"});
  expect_input_error([] { read_packing(testing::scratch_path("does-not-exist.txt")); }, {"does-not-exist.txt", "no such file"});
}

}  // namespace
}  // namespace granet
