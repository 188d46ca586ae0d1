// One variant of the eigenmode benchmark per process (so that peak memory is the variant's
// own): the lowest non-zero modes of A = M^-1/2 K~ M^-1/2 of a packing, printed as one JSON line
// with the time, peak memory and the eigenvalues found.
//   modes_bench VARIANT FILE NEV [BLOCK_SIZE]   (block size of the granet variants; default granet's)
// Variants: granet-krylov-schur, granet-block-davidson, granet-lobpcg (granet's compute_modes:
// Anasazi on (A + s I)^-1, CHOLMOD, the structural kernel as auxiliary vectors), granet-dense
// (granet's dense path: LAPACK dsyevd with vectors), dense-values (LAPACK dsyevd, eigenvalues
// only: the cheapest dense reference), arpack-shift-invert (ARPACK dsaupd mode 3 on the same
// shift, factored by CHOLMOD, the same kernel projected out of its operator by the same projector).
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Core.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <suitesparse/cholmod.h>
#include <sys/resource.h>

#include <Eigen/Core>
#include <chrono>
#include <iostream>
#include <nlohmann/json.hpp>

#ifdef GRANET_HAVE_ARPACK
#include <arpack/arpack.h>
#endif

#include "granet/core/packing_io.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/structural_kernel.hpp"
#include "granet/network/vibration_system.hpp"
#include "granet/solvers/vibration_modes.hpp"

extern "C" void dsyevd_(const char* jobz, const char* uplo, const int* n, double* a, const int* lda, double* w,
                        double* work, const int* lwork, int* iwork, const int* liwork, int* info);

namespace {

using namespace granet;
using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

/// Deterministic starting values in [-0.5, 0.5) (splitmix64 of the row), for ARPACK.
double starting_value(long long row) {
  unsigned long long z = static_cast<unsigned long long>(row) * 0x9E3779B97F4A7C15ull + 7 * 0x94D049BB133111EBull;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53 - 0.5;
}

double peak_memory_mb() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_maxrss / 1024.0;
}

/// The rows of A on this (single) rank as a dense matrix or as CHOLMOD's upper triangle.
Eigen::MatrixXd dense_matrix(const network::VibrationSystem& system) {
  const long long n = static_cast<long long>(system.n_unknowns());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  const auto local = system.matrix->getLocalMatrixHost();
  const auto columns = system.matrix->getColMap();
  for (long long r = 0; r < n; ++r)
    for (auto k = local.graph.row_map(r); k < local.graph.row_map(r + 1); ++k)
      a(r, columns->getGlobalElement(local.graph.entries(k))) += local.values(k);
  return a;
}

std::vector<double> lowest_nonzero(const std::vector<double>& values, double zero, int nev, std::size_t& zeros) {
  std::vector<double> out;
  zeros = 0;
  for (double v : values) {
    if (v <= zero) {
      ++zeros;
      continue;
    }
    if (static_cast<int>(out.size()) < nev) out.push_back(v);
  }
  return out;
}

#ifdef GRANET_HAVE_ARPACK
/// ARPACK in shift-and-invert mode on (A + s I), s = 1e-8 ||A|| (granet's shift), with the
/// structural kernel Q projected out of the operator: OP = P (A + s I)^-1 P, P = I - Q Q^T.
std::vector<double> arpack_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, int nev,
                                 double tolerance, int& iterations) {
  const long long n = static_cast<long long>(system.n_unknowns());
  const double shift = -1e-8 * system.norm_bound;
  cholmod_common common{};
  cholmod_l_start(&common);
  common.supernodal = CHOLMOD_SUPERNODAL;
  const auto local = system.matrix->getLocalMatrixHost();
  const auto columns = system.matrix->getColMap();
  std::vector<std::vector<std::pair<long long, double>>> upper(n);
  for (long long r = 0; r < n; ++r)
    for (auto k = local.graph.row_map(r); k < local.graph.row_map(r + 1); ++k) {
      const long long c = columns->getGlobalElement(local.graph.entries(k));
      if (c <= r) upper[r].emplace_back(c, local.values(k) - (c == r ? shift : 0.0));
    }
  std::size_t nnz = 0;
  for (auto& row : upper) {
    std::sort(row.begin(), row.end());
    nnz += row.size();
  }
  cholmod_sparse* a = cholmod_l_allocate_sparse(n, n, nnz, 1, 1, 1, CHOLMOD_REAL, &common);
  auto* p = static_cast<SuiteSparse_long*>(a->p);
  auto* i = static_cast<SuiteSparse_long*>(a->i);
  auto* x = static_cast<double*>(a->x);
  std::size_t at = 0;
  for (long long r = 0; r < n; ++r) {
    p[r] = static_cast<SuiteSparse_long>(at);
    for (const auto& [c, v] : upper[r]) {
      i[at] = c;
      x[at++] = v;
    }
  }
  p[n] = static_cast<SuiteSparse_long>(at);
  cholmod_factor* factor = cholmod_l_analyze(a, &common);
  cholmod_l_factorize(a, factor, &common);
  // The same projector granet's operator uses (its structure: local modes grain by grain).
  const network::StructuralProjector projector(kernel);
  const std::size_t nodes = system.dofs.n_nodes();
  auto project = [&](double* v) {
    std::vector<double> dots(kernel.translations);
    projector.remove_local_modes(0, nodes, v);
    projector.translation_dots(0, nodes, v, dots.data());
    projector.remove_translations(0, nodes, dots.data(), v);
  };
  cholmod_dense* rhs = cholmod_l_allocate_dense(n, 1, n, CHOLMOD_REAL, &common);
  const a_int ncv = std::min<a_int>(static_cast<a_int>(n), 2 * nev + 20), lworkl = ncv * (ncv + 8);
  std::vector<double> resid(n), v(static_cast<std::size_t>(n) * ncv), workd(3 * n), workl(lworkl);
  for (long long r = 0; r < n; ++r) resid[r] = starting_value(r);
  project(resid.data());
  a_int iparam[11] = {}, ipntr[14] = {};
  iparam[0] = 1;       // exact shifts
  iparam[2] = 100000;  // maximum restarts
  iparam[6] = 3;       // shift-and-invert
  a_int ido = 0, info = 1;  // info = 1: resid holds the starting vector
  iterations = 0;
  while (true) {
    dsaupd_c(&ido, "I", static_cast<a_int>(n), "LM", nev, tolerance, resid.data(), ncv, v.data(), static_cast<a_int>(n), iparam,
             ipntr, workd.data(), workl.data(), lworkl, &info);
    if (ido != -1 && ido != 1) break;
    ++iterations;
    double* in = &workd[ipntr[0] - 1];
    double* out = &workd[ipntr[1] - 1];
    std::copy(in, in + n, static_cast<double*>(rhs->x));
    project(static_cast<double*>(rhs->x));
    cholmod_dense* solution = cholmod_l_solve(CHOLMOD_A, factor, rhs, &common);
    std::copy(static_cast<double*>(solution->x), static_cast<double*>(solution->x) + n, out);
    cholmod_l_free_dense(&solution, &common);
    project(out);
  }
  if (info < 0) throw std::runtime_error("ARPACK dsaupd: info " + std::to_string(info));
  std::vector<a_int> select(ncv);
  std::vector<double> d(nev), z(static_cast<std::size_t>(n) * nev);
  a_int einfo = 0;
  dseupd_c(1, "A", select.data(), d.data(), z.data(), static_cast<a_int>(n), shift, "I", static_cast<a_int>(n), "LM", nev, tolerance,
           resid.data(), ncv, v.data(), static_cast<a_int>(n), iparam, ipntr, workd.data(), workl.data(), lworkl, &einfo);
  if (einfo != 0) throw std::runtime_error("ARPACK dseupd: info " + std::to_string(einfo));
  cholmod_l_free_dense(&rhs, &common);
  cholmod_l_free_factor(&factor, &common);
  cholmod_l_free_sparse(&a, &common);
  cholmod_l_finish(&common);
  std::vector<double> values(d.begin(), d.begin() + iparam[4]);
  std::sort(values.begin(), values.end());
  return values;
}
#endif

}  // namespace


int main(int argc, char** argv) {
  Tpetra::ScopeGuard scope(&argc, &argv);
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.size() != 3 && args.size() != 4) {
    std::cerr << "usage: modes_bench VARIANT FILE NEV [BLOCK_SIZE]\n";
    return 2;
  }
  const std::string variant = args[0];
  const int nev = std::stoi(args[2]);
  const auto comm = Tpetra::getDefaultComm();
  const Packing packing = read_packing(args[1]).packing;
  const auto start = Clock::now();
  const network::ContactNetwork net = network::build_contact_network(packing);
  const network::VibrationOptions vibration;
  const network::VibrationSystem system = network::assemble_vibration_system(comm, packing, net, vibration);
  const network::StructuralKernel kernel = network::structural_kernel(packing, system.springs, system.dofs, vibration, system.scale);
  const double assembly = since(start);
  const double memory_before = peak_memory_mb();
  const double zero = 1e-10 * system.norm_bound;
  nlohmann::json out = {{"variant", variant},          {"ranks", comm->getSize()},
                        {"unknowns", system.n_unknowns()}, {"assembly_seconds", assembly},
                        {"nev", nev},                  {"structural_zero_modes", kernel.in_matrix()}};
  const auto solve_start = Clock::now();
  std::vector<double> values;
  std::size_t zeros = 0;
  try {
    if (variant.rfind("granet-", 0) == 0) {
      solvers::ModesOptions options;
      options.method = solvers::parse_eigen_method(variant.substr(7));
      options.nev = nev;
      if (args.size() == 4) options.block_size = std::stoi(args[3]);
      const solvers::ModeSpectrum s = solvers::compute_modes(system, kernel, options);
      for (const auto& m : s.modes)
        if (static_cast<int>(values.size()) < nev) values.push_back(m.eigenvalue);
      zeros = s.numerical_zero_modes;
      out["max_residual"] = s.max_residual;
      out["eigensolver_runs"] = s.solves;
      out["operator_applications"] = s.operator_applications;
      out["refinement_steps"] = s.refinement_steps;
      out["factorization_seconds"] = s.operator_setup_seconds;
      out["operator_seconds"] = s.operator_seconds;
    } else if (variant == "dense-values") {
      Eigen::MatrixXd a = dense_matrix(system);
      const int n = static_cast<int>(a.rows());
      std::vector<double> w(n);
      int info = 0, lwork = -1, liwork = -1, iwork_query = 0;
      double work_query = 0;
      dsyevd_("N", "L", &n, a.data(), &n, w.data(), &work_query, &lwork, &iwork_query, &liwork, &info);
      lwork = static_cast<int>(work_query);
      liwork = iwork_query;
      std::vector<double> work(lwork);
      std::vector<int> iwork(liwork);
      dsyevd_("N", "L", &n, a.data(), &n, w.data(), work.data(), &lwork, iwork.data(), &liwork, &info);
      values = lowest_nonzero(w, zero, nev, zeros);
#ifdef GRANET_HAVE_ARPACK
    } else if (variant == "arpack-shift-invert") {
      // As granet does: ask for nev + 5; if mechanisms took places, ask again for more (ARPACK
      // cannot keep what it found, so the second run starts afresh).
      int iterations = 0, runs = 0, total_iterations = 0;
      for (int request = nev + 5;; ++runs) {
        const std::vector<double> found = arpack_modes(system, kernel, request, 1e-9, iterations);
        total_iterations += iterations;
        values = lowest_nonzero(found, zero, nev, zeros);
        if (static_cast<int>(values.size()) >= nev || runs >= 5) break;
        request += nev - static_cast<int>(values.size()) + 5;
      }
      zeros += kernel.in_matrix();
      out["operator_applications"] = total_iterations;
      out["eigensolver_runs"] = runs + 1;
#endif
    } else {
      std::cerr << "modes_bench: unknown variant " << variant << '\n';
      return 2;
    }
  } catch (const std::exception& e) {
    // A method that gives up is a result of the benchmark: say how and when.
    out["error"] = e.what();
  }
  out["seconds"] = since(solve_start);
  out["peak_mb"] = peak_memory_mb();
  out["peak_mb_before_solve"] = memory_before;
  if (!out.contains("error")) {
    out["zero_modes"] = zeros;
    out["eigenvalues"] = values;
  }
  if (comm->getRank() == 0) std::cout << out.dump() << std::endl;
  return out.contains("error") ? 1 : 0;
}
