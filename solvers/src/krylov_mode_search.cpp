// The iterative path of compute_modes(): Anasazi runs on the shifted inverse (or preconditioned
// LOBPCG on A) as the restart policy asks, then the pairs sorted into modes and mechanisms.
#include "krylov_mode_search.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_ParameterList.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/QR>
#include <algorithm>
#include <cmath>

#include "eigen_internals.hpp"
#include "granet/core/error.hpp"
#include "mode_metrics.hpp"
#include "root_gather.hpp"

namespace granet::solvers::detail {

RestartPolicy::RestartPolicy(const ModesOptions& options, double norm_bound, std::size_t room)
    : options_(options), zero_(options.zero_threshold * norm_bound), room_(room), wanted_(options.nev + 5) {
  if (options.window) {
    const double low = options.window->first * options.window->first, high = options.window->second * options.window->second;
    shift_ = 0.5 * (low + high);
    reach_ = 0.5 * (high - low);  // every eigenvalue within this distance of the shift is wanted
    wanted_ = 20;
  } else {
    shift_ = -1e-8 * norm_bound;
  }
}

int RestartPolicy::next_nev() const {
  // Leave the Krylov basis room beyond the wanted vectors (a third of the space at most).
  return static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(wanted_), std::max<std::size_t>(1, room_ / 3)));
}

bool RestartPolicy::record(const std::vector<double>& eigenvalues) {
  const int asked = next_nev();
  room_ -= std::min(room_, eigenvalues.size());
  double last_farthest = 0.0;
  bool only_zeros = true;
  for (const double lambda : eigenvalues) {
    farthest_ = std::max(farthest_, std::abs(lambda - shift_));
    last_farthest = std::max(last_farthest, std::abs(lambda - shift_));
    wanted_found_ += lambda > zero_ && in_window(options_, std::sqrt(std::max(0.0, lambda)));
    only_zeros = only_zeros && lambda <= zero_;
  }
  const bool last = runs_ >= 10 || room_ <= 3;
  ++runs_;
  if (options_.window) {
    // A window from 0 searched past its edge holds every zero mode.
    kernel_complete_ = farthest_ > reach_ && options_.window->first == 0.0;
    wanted_ = 2 * asked;
    return last_farthest > reach_ || last;
  }
  kernel_complete_ = wanted_found_ > 0;
  // Mechanisms took places: look for the rest, and for twice as many while they keep coming.
  wanted_ = std::max(options_.nev - static_cast<int>(wanted_found_) + 5, only_zeros ? 2 * asked : 0);
  return static_cast<int>(wanted_found_) >= options_.nev || last;
}

namespace {

using MV = tpetra::MultiVector;

/// One eigenpair found by Anasazi: where it is, and what it is on A.
struct FoundPair {
  std::size_t batch = 0;
  int column = 0;
  double lambda = 0.0, residual = 0.0;
  ModeSums sums;
};

/// Rayleigh quotients, residuals on A and per-mode sums of the columns of `vectors`.
std::vector<FoundPair> evaluate(const network::VibrationSystem& system, const MV& vectors, std::size_t batch) {
  const auto comm = system.map->getComm();
  const int m = static_cast<int>(vectors.getNumVectors());
  MV product(system.map, m);
  system.matrix->apply(vectors, product);
  std::vector<double> yay(m), yy(m), residual_norm(m);
  product.dot(vectors, Teuchos::ArrayView<double>(yay));
  vectors.dot(vectors, Teuchos::ArrayView<double>(yy));
  std::vector<FoundPair> pairs(m);
  for (int j = 0; j < m; ++j) pairs[j] = {batch, j, yay[j] / yy[j], 0.0, {}};
  {
    auto r = product.getLocalViewHost(Tpetra::Access::ReadWrite);
    auto y = vectors.getLocalViewHost(Tpetra::Access::ReadOnly);
    for (std::size_t i = 0; i < r.extent(0); ++i)
      for (int j = 0; j < m; ++j) r(i, j) -= pairs[j].lambda * y(i, j);
  }
  product.norm2(Teuchos::ArrayView<double>(residual_norm));
  std::vector<double> sums(3 * m, 0.0), total(3 * m, 0.0);
  {
    auto y = vectors.getLocalViewHost(Tpetra::Access::ReadOnly);
    std::vector<double> column(y.extent(0));
    for (int j = 0; j < m; ++j) {
      for (std::size_t i = 0; i < y.extent(0); ++i) column[i] = y(i, j);
      const ModeSums s = mode_sums(column.data(), column.size(), system.dofs_per_grain());
      sums[3 * j] = s.norm2;
      sums[3 * j + 1] = s.grain_sq;
      sums[3 * j + 2] = s.rotational;
    }
  }
  Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, 3 * m, sums.data(), total.data());
  for (int j = 0; j < m; ++j) {
    pairs[j].residual = residual_norm[j] / (system.norm_bound * std::sqrt(yy[j]));
    pairs[j].sums = {total[3 * j], total[3 * j + 1], total[3 * j + 2]};
  }
  return pairs;
}

/// The columns of several MultiVectors side by side (null entries skipped).
Teuchos::RCP<MV> side_by_side(const Teuchos::RCP<const tpetra::Map>& map, const std::vector<Teuchos::RCP<const MV>>& parts) {
  std::size_t columns = 0;
  for (const auto& p : parts)
    if (p != Teuchos::null) columns += p->getNumVectors();
  if (columns == 0) return Teuchos::null;
  auto out = Teuchos::rcp(new MV(map, columns));
  std::size_t at = 0;
  for (const auto& p : parts) {
    if (p == Teuchos::null) continue;
    const std::size_t n = p->getNumVectors();
    out->subViewNonConst(Teuchos::Range1D(at, at + n - 1))->assign(*p);
    at += n;
  }
  return out;
}

}  // namespace

void krylov_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, EigenMethod method,
                  const ModesOptions& options, const Teuchos::ParameterList& multigrid, ModeSpectrum& out) {
  const auto comm = system.map->getComm();
  const double zero = options.zero_threshold * system.norm_bound;
  const std::size_t n = system.n_unknowns();
  const std::size_t room = n - std::min(n, kernel.in_matrix());
  GRANET_REQUIRE(room > 3, "modes: no room for an iterative eigensolver (" + std::to_string(room) +
                               " unknowns outside the structural kernel); use --method dense");
  RestartPolicy policy(options, system.norm_bound, room);
  EigenRequest request;
  request.method = method;
  request.tolerance = options.tolerance;
  request.max_restarts = options.max_restarts;
  request.shift = policy.shift();
  request.definite = policy.definite();
  request.max_iterations = 50 * options.max_restarts;
  OperatorStatistics statistics;
  const bool preconditioned = method == EigenMethod::lobpcg_multigrid;
  // Preconditioned LOBPCG works on A itself: its tolerance is the residual on A, relative to ||A||,
  // at most a tenth of the zero threshold, so that no Rayleigh quotient is put on the wrong side
  // of it (a mode near a mechanism, in a loose network, is ~1e-9 ||A||).
  if (preconditioned) request.tolerance = std::min(options.tolerance, 0.1 * options.zero_threshold) * system.norm_bound;
  const Projection projection = structural_projection(system, kernel);
  const auto deflated = static_cast<long long>(kernel.in_matrix());
  std::shared_ptr<ShiftInvert> shift_invert;
  std::shared_ptr<PreconditionedProblem> preconditioned_problem;
  if (preconditioned)
    preconditioned_problem = make_preconditioned_problem(system, request.shift, multigrid, projection, deflated, statistics);
  else
    shift_invert = make_shift_invert(system.matrix, request.shift, request.definite, options.factorization, projection,
                                     deflated, statistics);
  std::vector<Teuchos::RCP<const MV>> batches;
  std::vector<FoundPair> found;
  for (bool done = false; !done;) {
    request.nev = policy.next_nev();
    // Default blocks: 1 for Krylov-Schur (the cheapest here, bench/run_modes_bench.sh; copies of
    // a degenerate eigenvalue still come out, as rounding seeds them and later runs look for the
    // rest), 4 for Block Davidson, 10 for LOBPCG (which needs a block to converge well).
    // The preconditioner's hierarchy works on blocks of its first width (a narrower block is
    // padded to it): lobpcg-multigrid keeps the block of every run, even when a run asks for
    // fewer pairs.
    const int default_block = method == EigenMethod::lobpcg || preconditioned ? 10 : method == EigenMethod::block_davidson ? 4 : 1;
    const int block = preconditioned ? default_block : std::min(request.nev, default_block);
    request.block_size = options.block_size > 0 ? options.block_size : block;
    // The structural kernel is projected out by the operator; what earlier runs found is
    // handed to Anasazi as auxiliary vectors.
    const Teuchos::RCP<const MV> aux = side_by_side(system.map, batches);
    const Teuchos::RCP<const MV> vectors = preconditioned ? preconditioned_vectors(preconditioned_problem, aux, request)
                                                          : shift_invert_vectors(shift_invert, aux, request);
    ++out.solves;
    batches.push_back(vectors);
    const auto pairs = evaluate(system, *vectors, batches.size() - 1);
    found.insert(found.end(), pairs.begin(), pairs.end());
    std::vector<double> eigenvalues;
    for (const FoundPair& p : pairs) eigenvalues.push_back(p.lambda);
    done = policy.record(eigenvalues);
  }
  out.kernel_complete = policy.kernel_complete();
  const RootGather gather(system.map);
  (preconditioned ? out.preconditioner : out.shift_invert_solver) = statistics.solver;
  out.operator_applications = statistics.applications;
  out.refinement_steps = statistics.refinement_steps;
  out.operator_setup_seconds = statistics.setup_seconds;
  out.operator_seconds = statistics.apply_seconds;
  std::sort(found.begin(), found.end(), [](const FoundPair& a, const FoundPair& b) { return a.lambda < b.lambda; });
  std::vector<std::vector<int>> zero_columns(batches.size()), mode_columns(batches.size());
  std::vector<std::pair<std::size_t, int>> mode_order;
  for (const FoundPair& p : found) {
    out.max_residual = std::max(out.max_residual, p.residual);
    if (p.lambda <= zero) {
      zero_columns[p.batch].push_back(p.column);
      continue;
    }
    Mode mode;
    mode.eigenvalue = p.lambda;
    mode.residual = p.residual;
    finish_mode(mode, p.sums, system.n_grains);
    if (!in_window(options, mode.angular_frequency)) continue;
    if (!options.window && static_cast<int>(out.modes.size()) >= options.nev) continue;
    out.modes.push_back(mode);
    mode_order.emplace_back(p.batch, p.column);
  }
  std::size_t n_zero = 0;
  for (const auto& z : zero_columns) n_zero += z.size();
  out.numerical_zero_modes = kernel.in_matrix() + n_zero;
  // Mechanisms: the zero pairs (orthogonal to the structural kernel by construction).
  std::vector<Eigen::MatrixXd> zero_parts;
  for (std::size_t b = 0; b < batches.size(); ++b)
    if (!zero_columns[b].empty()) zero_parts.push_back(gather.columns(*batches[b], zero_columns[b]));
  // Rank 0's dense work is an agreed step (docs/errors.md): an allocation that fails there
  // reaches every rank instead of leaving them in the broadcast.
  on_root(*comm, [&] {
    if (n_zero == 0) return;
    Eigen::MatrixXd z(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n_zero));
    Eigen::Index at = 0;
    for (const auto& part : zero_parts) {
      z.middleCols(at, part.cols()) = part;
      at += part.cols();
    }
    // Orthonormal columns (Anasazi's are, to its tolerance; make it exact).
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(z);
    out.mechanisms = qr.householderQ() * Eigen::MatrixXd::Identity(z.rows(), z.cols());
  });
  broadcast_from_root(*comm, out.mechanisms);
  if (options.keep_vectors) {
    std::vector<Eigen::MatrixXd> columns;
    for (const auto& [batch, column] : mode_order) columns.push_back(gather.columns(*batches[batch], {column}));
    on_root(*comm, [&] {
      Eigen::MatrixXd y(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(columns.size()));
      for (std::size_t k = 0; k < columns.size(); ++k) y.col(static_cast<Eigen::Index>(k)) = columns[k].col(0);
      out.vectors = displacements(system, y);
    });
  }
}

}  // namespace granet::solvers::detail
