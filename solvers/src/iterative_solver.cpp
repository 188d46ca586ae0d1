// Iterative solution of K~ X = B with Belos (CG by default: K~ is symmetric positive
// semi-definite and the right-hand sides lie in its range, so CG converges on the consistent
// singular system), preconditioned by Ifpack2 or MueLu.
#include <BelosLinearProblem.hpp>
#include <BelosSolverFactory.hpp>
#include <BelosTpetraAdapter.hpp>
#include <Ifpack2_Factory.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <chrono>

#include "granet/core/error.hpp"
#include "solver_internals.hpp"

namespace granet::solvers {

namespace {

using granet::tpetra::CrsMatrix;
using granet::tpetra::MultiVector;
using Operator = Tpetra::Operator<double>;
using Clock = std::chrono::steady_clock;

class IterativeSolver final : public LinearSolver {
public:
  IterativeSolver(const Teuchos::RCP<const CrsMatrix>& matrix, const Teuchos::ParameterList& parameters)
      : matrix_(matrix), parameters_(parameters) {
    const auto start = Clock::now();
    const std::string preconditioner = parameters_.get<std::string>("Preconditioner");
    name_ = "iterative:" + parameters_.get<std::string>("Belos Solver");
    if (preconditioner == "ifpack2") {
      const std::string type = parameters_.get<std::string>("Ifpack2 Type");
      auto ifpack = Ifpack2::Factory::create<Tpetra::RowMatrix<double>>(type, matrix);
      ifpack->setParameters(parameters_.sublist("Ifpack2"));
      ifpack->initialize();
      ifpack->compute();
      preconditioner_ = ifpack;
      name_ += "+ifpack2:" + type;
    } else if (preconditioner == "muelu") {
      preconditioner_ = make_muelu_preconditioner(matrix, parameters_.sublist("MueLu"));
      name_ += "+muelu";
    } else {
      GRANET_REQUIRE(preconditioner == "none", "solver parameters: unknown Preconditioner '" + preconditioner +
                                                   "' (expected ifpack2, muelu or none)");
    }
    setup_seconds_ = std::chrono::duration<double>(Clock::now() - start).count();
  }

  SolveReport solve(const MultiVector& b, MultiVector& x) override {
    const auto start = Clock::now();
    x.putScalar(0.0);
    auto problem = Teuchos::rcp(new Belos::LinearProblem<double, MultiVector, Operator>(
        matrix_, Teuchos::rcpFromRef(x), Teuchos::rcpFromRef(b)));
    if (preconditioner_) problem->setRightPrec(preconditioner_);
    GRANET_ASSERT(problem->setProblem(), "Belos: the linear problem could not be set up");
    Belos::SolverFactory<double, MultiVector, Operator> factory;
    auto belos = Teuchos::rcp(new Teuchos::ParameterList(parameters_.sublist("Belos")));
    auto solver = factory.create(parameters_.get<std::string>("Belos Solver"), belos);
    solver->setProblem(problem);
    solver->solve();
    SolveReport report;
    report.name = name_;
    report.iterations = solver->getNumIters();
    report.setup_seconds = setup_seconds_;
    report.residual = relative_residual(*matrix_, x, b);
    report.solve_seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return report;
  }

private:
  Teuchos::RCP<const CrsMatrix> matrix_;
  Teuchos::ParameterList parameters_;
  Teuchos::RCP<Operator> preconditioner_;
  std::string name_;
  double setup_seconds_ = 0.0;
};

}  // namespace

std::unique_ptr<LinearSolver> make_iterative_solver(const Teuchos::RCP<const CrsMatrix>& matrix,
                                                    const Teuchos::ParameterList& parameters) {
  return std::make_unique<IterativeSolver>(matrix, parameters);
}

}  // namespace granet::solvers
