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

TEST(SolverChoice, ModesAreDenseWhenSmallFactoredWhileTheFactorFitsThenPreconditioned) {
  EXPECT_EQ(choose_modes_method(4000, 700, 4000, kPlenty).solver, "dense");
  const SolverChoice factored = choose_modes_method(96000, 16000, 4000, kPlenty);
  EXPECT_EQ(factored.solver, "krylov-schur");
  EXPECT_NE(factored.reason.find("16000 grains"), std::string::npos) << factored.reason;
  // 10^5 grains: about 19 GB by the model (15 GB measured), more than half of 24 GB.
  const SolverChoice big = choose_modes_method(590000, 100000, 4000, 24e9);
  EXPECT_EQ(big.solver, "lobpcg-multigrid");
  EXPECT_NEAR(big.estimated_direct_bytes, 216e6 * std::pow(25.0, 1.4), 1e6);
  EXPECT_NE(big.reason.find("more than half"), std::string::npos) << big.reason;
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
