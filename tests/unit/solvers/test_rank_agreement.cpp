// Errors every rank agrees on (rank_agreement.hpp) and the check of the solver parameters,
// on 1 and 2 ranks: a failure on the last rank alone reaches every rank as the same error.
#include <gtest/gtest.h>
#include <mpi.h>

#include <Teuchos_ParameterList.hpp>

#include <new>

#include "granet/core/error.hpp"
#include "granet/solvers/linear_solver.hpp"
#include "granet/network/rank_agreement.hpp"

namespace granet::solvers {
namespace {

using network::agree_on_failure;
using network::agreed_step;
using network::describe_failure;
using network::FailureKind;
using network::throw_failure;

int rank_of(MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank;
}

int size_of(MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  return size;
}

TEST(RankAgreement, AFailureOnTheLastRankIsThrownOnEveryRank) {
  const int last = size_of(MPI_COMM_WORLD) - 1;
  const std::string expected = (last > 0 ? "rank " + std::to_string(last) + ": " : std::string()) + "cannot read";
  try {
    agreed_step(MPI_COMM_WORLD, [&] {
      if (rank_of(MPI_COMM_WORLD) == last) throw InputError("cannot read");
    });
    ADD_FAILURE() << "expected InputError on every rank";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), expected);
  }
}

TEST(RankAgreement, TheLowestFailingRankSpeaksAndKeepsItsKind) {
  // Every rank fails, each with its own kind: rank 0's (numerical) wins.
  try {
    agreed_step(MPI_COMM_WORLD, [&] {
      if (rank_of(MPI_COMM_WORLD) == 0) throw NumericalError("residual too large");
      throw std::bad_alloc();
    });
    ADD_FAILURE() << "expected NumericalError on every rank";
  } catch (const NumericalError& e) {
    EXPECT_EQ(std::string(e.what()), "residual too large");
  }
}

TEST(RankAgreement, KindsFollowTheExceptionTypes) {
  auto kind = [](auto error) { return describe_failure(std::make_exception_ptr(error), 0).kind; };
  EXPECT_EQ(kind(InputError("x")), FailureKind::input);
  EXPECT_EQ(kind(IoError("x")), FailureKind::io);
  EXPECT_EQ(kind(NumericalError("x")), FailureKind::numerical);
  EXPECT_EQ(kind(InternalError("x")), FailureKind::internal);
  EXPECT_EQ(kind(std::bad_alloc()), FailureKind::internal);
  EXPECT_EQ(describe_failure(std::make_exception_ptr(std::bad_alloc()), 0).message, "out of memory");
  EXPECT_THROW(throw_failure({FailureKind::io, "disk full", 0}), IoError);
}

TEST(RankAgreement, NoFailureThrowsNothing) {
  EXPECT_NO_THROW(agreed_step(MPI_COMM_WORLD, [] {}));
  EXPECT_FALSE(agree_on_failure(MPI_COMM_WORLD, {}));
}

TEST(SolverParameters, AMisspelledKeyIsNamedWithTheValidOnes) {
  Teuchos::ParameterList given;
  given.sublist("Direct").set("Factorisation", std::string("klu2"));
  try {
    merged_solver_parameters(given);
    ADD_FAILURE() << "expected InputError";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown key 'Factorisation' in 'Direct'"), std::string::npos) << message;
    EXPECT_NE(message.find("'Factorization', 'Regularization', 'Refinement Tolerance', 'Maximum Refinement Steps'"),
              std::string::npos)
        << message;
  }
  Teuchos::ParameterList top;
  top.set("Residual Tolerence", 1e-8);
  EXPECT_THROW(merged_solver_parameters(top), InputError);
}

TEST(SolverParameters, AWrongTypeIsAnErrorAndValidKeysMerge) {
  Teuchos::ParameterList wrong;
  wrong.sublist("Direct").set("Maximum Refinement Steps", 3.0);  // an int by default
  EXPECT_THROW(merged_solver_parameters(wrong), InputError);
  Teuchos::ParameterList given;
  given.sublist("Direct").set("Maximum Refinement Steps", 3);
  // The packages' own sublists pass through unchecked (Belos, Ifpack2, MueLu check theirs).
  given.sublist("Iterative").sublist("Belos").set("Verbosity", 0);
  const Teuchos::ParameterList merged = merged_solver_parameters(given);
  EXPECT_EQ(merged.sublist("Direct").get<int>("Maximum Refinement Steps"), 3);
  EXPECT_EQ(merged.sublist("Direct").get<std::string>("Factorization"), "cholmod");
  EXPECT_EQ(merged.sublist("Iterative").sublist("Belos").get<int>("Verbosity"), 0);
}

}  // namespace
}  // namespace granet::solvers
