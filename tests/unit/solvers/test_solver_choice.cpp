// `--solver auto` (solvers/solver_choice.hpp): CHOLMOD for small networks that fit, multigrid
// from 20 000 backbone grains on or where the direct solve's modelled memory exceeds half of
// what is available; the reason says which.
#include <gtest/gtest.h>

#include <cmath>

#include "granet/solvers/solver_choice.hpp"

namespace granet::solvers {
namespace {

constexpr double kPlenty = 20e9;  // bytes: this machine's MemAvailable, about

TEST(SolverChoice, SmallNetworksThatFitAreSolvedByCholmod) {
  const SolverChoice c = choose_solver(4000, kPlenty);
  EXPECT_EQ(c.solver, "direct");
  EXPECT_NE(c.reason.find("CHOLMOD"), std::string::npos) << c.reason;
  EXPECT_DOUBLE_EQ(c.estimated_direct_bytes, 216e6);  // the measured peak the model starts from
  EXPECT_EQ(choose_solver(19999, kPlenty).solver, "direct");
}

TEST(SolverChoice, FromTwentyThousandGrainsMultigridIsTheQuicker) {
  const SolverChoice c = choose_solver(20000, kPlenty);
  EXPECT_EQ(c.solver, "multigrid");
  EXPECT_NE(c.reason.find("quicker"), std::string::npos) << c.reason;
}

TEST(SolverChoice, ANetworkWhoseFactorDoesNotFitIsSolvedByMultigrid) {
  // 216 MB x (8000 / 4000)^1.4 = 570 MB, more than half of 1 GB.
  const SolverChoice c = choose_solver(8000, 1e9);
  EXPECT_NEAR(c.estimated_direct_bytes, 216e6 * std::pow(2.0, 1.4), 1.0);
  EXPECT_EQ(c.solver, "multigrid");
  EXPECT_NE(c.reason.find("more than half"), std::string::npos) << c.reason;
}

}  // namespace
}  // namespace granet::solvers
