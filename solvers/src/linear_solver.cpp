#include "granet/solvers/linear_solver.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Teuchos_XMLParameterListHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "granet/core/error.hpp"
#include "multigrid_solver.hpp"
#include "root_gather.hpp"
#include "solver_internals.hpp"

namespace granet::solvers {

Teuchos::ParameterList default_solver_parameters() {
  Teuchos::ParameterList p("granet solver");
  p.set("Solver", "direct", "direct or iterative; granet moduli also takes multigrid and auto (its default)");
  p.set("Residual Tolerance", 1e-9, "a solve whose relative residual exceeds this is an error");
  Teuchos::ParameterList& direct = p.sublist("Direct");
  direct.set("Factorization", "cholmod",
             "cholmod (SuiteSparse), klu2 or tacho (Amesos2) on rank 0, or mumps distributed over the ranks");
  direct.set("Regularization", 1e-12, "alpha in K~ + alpha diag(K~), factored; refinement removes it");
  direct.set("Refinement Tolerance", 1e-12, "refine until the relative residual is below this");
  direct.set("Maximum Refinement Steps", 50);
  Teuchos::ParameterList& mumps = direct.sublist("MUMPS");
  mumps.set("Ordering", "auto", "auto, amd, amf, pord or qamd (ICNTL(7))");
  mumps.set("Workspace Increase", 30, "percent over MUMPS's estimate (ICNTL(14)), doubled if short");
  mumps.set("Low Rank Tolerance", 0.0, "> 0: block low-rank factorization to this tolerance (ICNTL(35), CNTL(7))");
  mumps.set("Positive Definite", true, "false: SYM = 2, LDL^T with pivoting, for an indefinite matrix");
  Teuchos::ParameterList& iterative = p.sublist("Iterative");
  iterative.set("Belos Solver", "Pseudo Block CG", "any Belos::SolverFactory name: Block CG, MINRES, ...");
  iterative.set("Preconditioner", "ifpack2", "ifpack2, muelu or none");
  iterative.set("Ifpack2 Type", "RELAXATION");
  iterative.sublist("Ifpack2").set("relaxation: type", "Symmetric Gauss-Seidel");
  iterative.sublist("MueLu").set("number of equations", 6);
  iterative.sublist("MueLu").set("verbosity", "none");
  Teuchos::ParameterList& belos = iterative.sublist("Belos");
  belos.set("Convergence Tolerance", 1e-12);
  belos.set("Maximum Iterations", 20000);
  p.sublist("Multigrid") = default_multigrid_parameters();
  return p;
}

namespace {

/// Sublists handed to a Trilinos package as they are: their keys are the package's to check.
bool package_sublist(const std::string& path) {
  return path == "Iterative/Ifpack2" || path == "Iterative/MueLu" || path == "Iterative/Belos" ||
         path == "Multigrid/MueLu" || path == "Multigrid/Belos";
}

std::string key_names(const Teuchos::ParameterList& list) {
  std::string names;
  for (auto it = list.begin(); it != list.end(); ++it) names += (names.empty() ? "'" : ", '") + list.name(it) + "'";
  return names;
}

/// Every key of `given` must be a key of `defaults` at the same place, of the same type.
void check_keys(const Teuchos::ParameterList& given, const Teuchos::ParameterList& defaults, const std::string& path) {
  const std::string where = path.empty() ? "the top level" : "'" + path + "'";
  for (auto it = given.begin(); it != given.end(); ++it) {
    const std::string& name = given.name(it);
    const Teuchos::ParameterEntry& entry = given.entry(it);
    const Teuchos::ParameterEntry* expected = defaults.getEntryPtr(name);
    GRANET_REQUIRE(expected, "solver parameters: unknown key '" + name + "' in " + where + " (valid keys: " +
                                 key_names(defaults) + ")");
    GRANET_REQUIRE(entry.isList() == expected->isList() && entry.getAny(false).type() == expected->getAny(false).type(),
                   "solver parameters: '" + name + "' in " + where + " must be of type " +
                       expected->getAny(false).typeName() + ", like its default");
    const std::string inner = path.empty() ? name : path + "/" + name;
    if (entry.isList() && !package_sublist(inner))
      check_keys(Teuchos::getValue<Teuchos::ParameterList>(entry), Teuchos::getValue<Teuchos::ParameterList>(*expected),
                 inner);
  }
}

}  // namespace

Teuchos::ParameterList merged_solver_parameters(const Teuchos::ParameterList& given) {
  Teuchos::ParameterList p = default_solver_parameters();
  check_keys(given, p, "");
  p.setParameters(given);
  return p;
}

Teuchos::ParameterList read_solver_parameter_file(const std::string& path, const tpetra::Comm& comm) {
  Teuchos::ParameterList given;
  if (path.empty()) return given;
  // Rank 0 reads the file (it may exist on its node only), every rank parses the same text: a
  // missing file is every rank's error, and a malformed one fails alike everywhere instead of
  // on rank 0 alone while the others wait in a broadcast.
  std::string text;
  detail::on_root(comm, [&] {
    GRANET_REQUIRE(std::filesystem::exists(path), path + ": no such file");
    std::ifstream in(path);
    std::ostringstream contents;
    contents << in.rdbuf();
    GRANET_REQUIRE(in.good() || in.eof(), path + ": cannot be read");
    text = contents.str();
  });
  int size = static_cast<int>(text.size());
  Teuchos::broadcast<int, int>(comm, 0, 1, &size);
  text.resize(static_cast<std::size_t>(size));
  if (size > 0) Teuchos::broadcast<int, char>(comm, 0, size, text.data());
  try {
    Teuchos::updateParametersFromXmlString(text, Teuchos::ptrFromRef(given));
  } catch (const std::exception& e) {
    throw InputError(path + ": not a valid Teuchos XML parameter list: " + e.what());
  }
  return given;
}

Teuchos::ParameterList merged_solver_parameters(const Teuchos::ParameterList& given, const std::string& source) {
  try {
    return merged_solver_parameters(given);
  } catch (const InputError& e) {
    throw InputError(source + ": " + e.what());
  }
}

std::unique_ptr<LinearSolver> make_linear_solver(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                 const Teuchos::ParameterList& parameters) {
  const Teuchos::ParameterList p = merged_solver_parameters(parameters);
  const std::string kind = p.get<std::string>("Solver");
  if (kind == "direct") return make_direct_solver(matrix, p.sublist("Direct"));
  if (kind == "iterative") return make_iterative_solver(matrix, p.sublist("Iterative"));
  throw InputError("solver parameters: \"Solver\" must be direct or iterative, got '" + kind + "'");
}

namespace detail {
double residual_ratio(const tpetra::MultiVector& r, const tpetra::MultiVector& b) {
  // Relative to the largest right-hand side: the six columns of the moduli problem share their
  // units, and a column that vanishes by symmetry (its b is round-off) must not make the ratio
  // of two round-off numbers look like a failed solve.
  const std::size_t n = b.getNumVectors();
  std::vector<double> r_norm(n), b_norm(n);
  r.norm2(Teuchos::ArrayView<double>(r_norm));
  b.norm2(Teuchos::ArrayView<double>(b_norm));
  const double scale = *std::max_element(b_norm.begin(), b_norm.end());
  const double worst = *std::max_element(r_norm.begin(), r_norm.end());
  return scale > 0.0 ? worst / scale : worst;
}
}  // namespace detail

double relative_residual(const tpetra::CrsMatrix& matrix, const tpetra::MultiVector& x, const tpetra::MultiVector& b) {
  tpetra::MultiVector r(b.getMap(), b.getNumVectors());
  matrix.apply(x, r);
  r.update(1.0, b, -1.0);
  return detail::residual_ratio(r, b);
}

}  // namespace granet::solvers
