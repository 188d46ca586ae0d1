#include "granet/solvers/schur_complement.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <cstdio>

#include "granet/core/error.hpp"

namespace granet::solvers {
namespace {

using granet::tpetra::CrsMatrix;
using granet::tpetra::Map;
using granet::tpetra::MultiVector;
using GO = granet::tpetra::GlobalOrdinal;

/// A^T B for two 6-column MultiVectors on the same map, reduced over all ranks.
Matrix6 transpose_product(const MultiVector& a, const MultiVector& b) {
  Matrix6 local = Matrix6::Zero(), global;
  const auto av = a.getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto bv = b.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t i = 0; i < av.extent(0); ++i)
    for (int p = 0; p < 6; ++p)
      for (int q = 0; q < 6; ++q) local(p, q) += av(i, p) * bv(i, q);
  Teuchos::reduceAll<int, double>(*a.getMap()->getComm(), Teuchos::REDUCE_SUM, 36, local.data(), global.data());
  return global;
}

void require_residual(const SolveReport& report, double tolerance, const std::string& what) {
  if (!(report.residual <= tolerance)) {
    char numbers[96];
    std::snprintf(numbers, sizeof numbers, "%.3g > %.3g", report.residual, tolerance);
    const std::string after = report.iterations > 0 ? " after " + std::to_string(report.iterations) + " iterations" : "";
    throw NumericalError(what + ": solver " + report.name + " returned relative residual " + numbers + after +
                         "; the result is not trusted");
  }
}

}  // namespace

SchurComplement schur_complement(const network::ElasticSystem& system, LinearSolver& solver,
                                 double residual_tolerance) {
  SchurComplement out;
  MultiVector x(system.map, 6);
  out.report = solver.solve(*system.l_transpose, x);
  require_residual(out.report, residual_tolerance, "moduli (K~ X = L^T)");
  out.voigt = system.k_strain / system.volume;
  out.moduli = (system.k_strain - transpose_product(*system.l_transpose, x)) / system.volume;
  const double scale = out.moduli.norm();
  out.symmetry_error = scale > 0.0 ? (out.moduli - out.moduli.transpose()).norm() / scale : 0.0;
  return out;
}

SchurComplement schur_complement(const network::ElasticSystem& system, const Teuchos::ParameterList& parameters) {
  const Teuchos::ParameterList p = merged_solver_parameters(parameters);
  auto solver = make_linear_solver(system.k_tilde, p);
  return schur_complement(system, *solver, p.get<double>("Residual Tolerance"));
}

Matrix6 compliance_by_stress_route(const network::ElasticSystem& system,
                                            const Teuchos::ParameterList& parameters) {
  GRANET_ASSERT(system.grounded, "stress route: the system must be grounded");
  const Teuchos::ParameterList p = merged_solver_parameters(parameters);
  const auto comm = system.map->getComm();
  const int rank = comm->getRank();
  const GO strain0 = static_cast<GO>(system.dofs.n_dofs());
  // The full map: each rank's grain DOFs, and the six strains on rank 0.
  std::vector<GO> ids(system.map->getNodeElementList().begin(), system.map->getNodeElementList().end());
  if (rank == 0)
    for (int k = 0; k < 6; ++k) ids.push_back(strain0 + k);
  const auto map = Teuchos::rcp(new Map(Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid(),
                                        Teuchos::ArrayView<const GO>(ids), GO(0), comm));
  const auto& kt = *system.k_tilde;
  Teuchos::Array<std::size_t> counts(ids.size());
  for (std::size_t r = 0; r < ids.size(); ++r)
    counts[r] = ids[r] < strain0 ? kt.getNumEntriesInLocalRow(static_cast<int>(r)) + 6
                                 : system.dofs.n_dofs() + 6;  // one entry per column
  auto full = Teuchos::rcp(new CrsMatrix(map, counts()));
  const auto lt = system.l_transpose->getLocalViewHost(Tpetra::Access::ReadOnly);
  const auto col_map = kt.getColMap();
  std::vector<GO> columns;
  std::vector<double> values;
  for (std::size_t r = 0; r < system.map->getNodeNumElements(); ++r) {
    const GO row = system.map->getGlobalElement(static_cast<int>(r));
    CrsMatrix::local_inds_host_view_type indices;
    CrsMatrix::values_host_view_type entries;
    kt.getLocalRowView(static_cast<int>(r), indices, entries);
    columns.clear();
    values.clear();
    for (std::size_t k = 0; k < indices.extent(0); ++k) {
      columns.push_back(col_map->getGlobalElement(indices(k)));
      values.push_back(entries(k));
    }
    for (int s = 0; s < 6; ++s) {
      columns.push_back(strain0 + s);
      values.push_back(lt(r, s));
      // Row s of L gets L^T(row, s): inserted into rank 0's strain rows (Tpetra sends them).
      full->insertGlobalValues(strain0 + s, Teuchos::tuple<GO>(row), Teuchos::tuple<double>(lt(r, s)));
    }
    full->insertGlobalValues(row, Teuchos::ArrayView<const GO>(columns), Teuchos::ArrayView<const double>(values));
  }
  if (rank == 0) {
    for (int s = 0; s < 6; ++s) {
      std::vector<GO> strain_columns;
      std::vector<double> k_row;
      for (int t = 0; t < 6; ++t) {
        strain_columns.push_back(strain0 + t);
        k_row.push_back(system.k_strain(s, t));
      }
      full->insertGlobalValues(strain0 + s, Teuchos::ArrayView<const GO>(strain_columns),
                               Teuchos::ArrayView<const double>(k_row));
    }
  }
  full->fillComplete();
  // Loads: unit stress increments, conjugate load Omega * e_a on the strain unknowns.
  MultiVector load(map, 6), response(map, 6);
  if (rank == 0)
    for (int s = 0; s < 6; ++s) load.replaceGlobalValue(strain0 + s, s, system.volume);
  auto solver = make_linear_solver(full, p);
  const SolveReport report = solver->solve(load, response);
  require_residual(report, p.get<double>("Residual Tolerance"), "stress route (K U = F)");
  Matrix6 local = Matrix6::Zero(), compliance;
  if (rank == 0) {
    const auto view = response.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (int s = 0; s < 6; ++s)
      for (int t = 0; t < 6; ++t) local(s, t) = view(map->getLocalElement(strain0 + s), t);
  }
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, 36, local.data(), compliance.data());
  return compliance;
}

}  // namespace granet::solvers
