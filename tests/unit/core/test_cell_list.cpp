#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <tuple>

#include "granet/core/cell_list.hpp"
#include "granet/core/error.hpp"

namespace granet {
namespace {

/// Every pair of a random polydisperse gas within R_i + R_j + margin, by brute force over all
/// pairs and the 27 nearest images.
std::vector<std::tuple<std::size_t, std::size_t, int, int, int>> brute_force(const Cell& cell, const std::vector<Eigen::Vector3d>& x,
                                                                            const std::vector<double>& r, double margin) {
  std::vector<std::tuple<std::size_t, std::size_t, int, int, int>> out;
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      for (int a = -1; a <= 1; ++a)
        for (int b = -1; b <= 1; ++b)
          for (int c = -1; c <= 1; ++c) {
            const Eigen::Vector3d d = x[j] - x[i] + cell.h() * Eigen::Vector3d(a, b, c);
            if (d.norm() < r[i] + r[j] + margin) out.emplace_back(i, j, a, b, c);
          }
  return out;
}

TEST(CellList, FindsExactlyThePairsWithinReachInOrder) {
  const Cell cell = Cell::orthogonal(10.0, 12.0, 9.0, Eigen::Vector3d(-1.0, 0.5, 2.0));
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  for (double margin : {0.0, 0.3}) {
    std::vector<Eigen::Vector3d> x(400);
    std::vector<double> r(400);
    for (std::size_t k = 0; k < x.size(); ++k) {
      // Some grains outside the cell: the search works on the nearest image.
      x[k] = cell.to_cartesian(Eigen::Vector3d(1.4 * u(rng) - 0.2, u(rng), u(rng)));
      r[k] = 0.5 + 0.4 * u(rng);
    }
    const auto expected = brute_force(cell, x, r, margin);
    const auto found = find_near_pairs(cell, x, r, margin, "test");
    ASSERT_EQ(found.size(), expected.size()) << "margin " << margin;
    for (std::size_t p = 0; p < found.size(); ++p) {
      const auto& f = found[p];
      EXPECT_EQ(std::make_tuple(f.i, f.j, f.image[0], f.image[1], f.image[2]), expected[p]);
      EXPECT_LT((f.branch - (x[f.j] - x[f.i] + cell.h() * f.image.cast<double>())).norm(), 1e-12);
    }
  }
}

TEST(CellList, AHomeSetFindsItsPairsOfTheWholeSearchBitForBit) {
  // A rank's part of the search: the pairs with a home grain, as the whole search finds them,
  // for a random home set and for a slab (the pairs across its faces found from either side).
  const Cell cell = Cell::orthogonal(10.0, 12.0, 9.0, Eigen::Vector3d(-1.0, 0.5, 2.0));
  std::mt19937_64 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<Eigen::Vector3d> x(400);
  std::vector<double> r(400);
  for (std::size_t k = 0; k < x.size(); ++k) {
    x[k] = cell.to_cartesian(Eigen::Vector3d(u(rng), u(rng), u(rng)));
    r[k] = 0.5 + 0.4 * u(rng);
  }
  const auto whole = find_near_pairs(cell, x, r, 0.1, "test");
  std::vector<bool> random_set(x.size()), slab(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) {
    random_set[k] = u(rng) < 0.3;
    slab[k] = cell.to_fractional(x[k])[0] < 0.5;
  }
  for (const auto* home : {&random_set, &slab}) {
    std::vector<NearPair> expected;
    for (const NearPair& p : whole)
      if ((*home)[p.i] || (*home)[p.j]) expected.push_back(p);
    const auto found = find_near_pairs(cell, x, r, 0.1, "test", home);
    ASSERT_EQ(found.size(), expected.size());
    ASSERT_GT(found.size(), 100u);
    for (std::size_t p = 0; p < found.size(); ++p) {
      EXPECT_EQ(found[p].i, expected[p].i);
      EXPECT_EQ(found[p].j, expected[p].j);
      EXPECT_EQ(found[p].image, expected[p].image);
      EXPECT_EQ(found[p].branch, expected[p].branch);  // bitwise: computed from i to j either way
    }
  }
  // Home sets that cover the grains between them find every pair, those across a face twice.
  std::vector<bool> other(x.size());
  for (std::size_t k = 0; k < x.size(); ++k) other[k] = !slab[k];
  const std::size_t crossing = static_cast<std::size_t>(std::count_if(
      whole.begin(), whole.end(), [&](const NearPair& p) { return slab[p.i] != slab[p.j]; }));
  EXPECT_GT(crossing, 10u);
  EXPECT_EQ(find_near_pairs(cell, x, r, 0.1, "test", &slab).size() + find_near_pairs(cell, x, r, 0.1, "test", &other).size(),
            whole.size() + crossing);
}

TEST(CellList, RejectsACellNarrowerThanTwiceTheReach) {
  const Cell cell = Cell::orthogonal(10.0, 3.9, 10.0);
  const std::vector<Eigen::Vector3d> x{Eigen::Vector3d(1, 1, 1), Eigen::Vector3d(5, 2, 5)};
  const std::vector<double> r{1.0, 0.9};
  try {
    find_near_pairs(cell, x, r, 0.0, "cell");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("smallest width (3.9"), std::string::npos) << e.what();
  }
  EXPECT_NO_THROW(find_near_pairs(Cell::orthogonal(10.0, 4.1, 10.0), x, r, 0.0, "cell"));
}

}  // namespace
}  // namespace granet
