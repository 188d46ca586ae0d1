// compute_modes(): the dense reference or Anasazi, then the zero modes apart, every mode's
// residual, participation and rotational share.
#include "granet/solvers/vibration_modes.hpp"

#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Import.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <Eigen/SVD>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>

#include "eigen_internals.hpp"
#include "granet/core/error.hpp"

namespace granet::solvers {
namespace {

using MV = tpetra::MultiVector;
using GO = tpetra::GlobalOrdinal;

/// Partial sums of one mode over a block of whole grains: |y|^2, sum_g a_g^2, rotational |y|^2.
struct ModeSums {
  double norm2 = 0.0, grain_sq = 0.0, rotational = 0.0;
};

ModeSums mode_sums(const double* y, std::size_t rows, int per_grain) {
  ModeSums s;
  for (std::size_t first = 0; first + per_grain <= rows; first += per_grain) {
    double a = 0.0;
    for (int k = 0; k < per_grain; ++k) {
      const double v2 = y[first + k] * y[first + k];
      a += v2;
      if (k >= 3) s.rotational += v2;
    }
    s.norm2 += a;
    s.grain_sq += a * a;
  }
  return s;
}

void finish_mode(Mode& mode, const ModeSums& s, std::size_t n_grains) {
  mode.participation = s.grain_sq > 0.0 ? s.norm2 * s.norm2 / (static_cast<double>(n_grains) * s.grain_sq) : 0.0;
  mode.rotational_share = s.norm2 > 0.0 ? s.rotational / s.norm2 : 0.0;
  mode.angular_frequency = std::sqrt(std::max(0.0, mode.eigenvalue));
}

/// The structural kernel as orthonormal columns: translations, then local modes. Row `r` of
/// the block [first_row, first_row + rows) goes to out(r - first_row, column).
template <class Set>
void fill_structural(const network::VibrationSystem& system, const network::StructuralKernel& kernel, long long first_row,
                     long long rows, Set&& set) {
  const int per_grain = system.dofs_per_grain();
  const long long first_node = first_row / per_grain, end_node = (first_row + rows) / per_grain;
  for (long long node = first_node; node < end_node; ++node) {
    const Eigen::MatrixXd& t = kernel.translation_blocks[static_cast<std::size_t>(node)];
    for (int k = 0; k < per_grain; ++k)
      for (Eigen::Index c = 0; c < t.cols(); ++c) set(node * per_grain + k - first_row, c, t(k, c));
  }
  long long column = static_cast<long long>(kernel.translations);
  for (const network::LocalKernel& local : kernel.local) {
    const long long node = static_cast<long long>(local.node);
    if (node >= first_node && node < end_node)
      for (Eigen::Index c = 0; c < local.basis.cols(); ++c)
        for (int k = 0; k < per_grain; ++k) set(node * per_grain + k - first_row, column + c, local.basis(k, c));
    column += local.basis.cols();
  }
}

}  // namespace

namespace detail {
Projection structural_projection(const network::VibrationSystem& system, const network::StructuralKernel& kernel) {
  const auto projector = std::make_shared<network::StructuralProjector>(kernel);
  const std::size_t first_node = system.layout.owned_nodes().begin, end_node = system.layout.owned_nodes().end;
  return [projector, first_node, end_node](MV& v) {
    const std::size_t columns = v.getNumVectors(), t = projector->translations();
    std::vector<double> dots(t * columns, 0.0), total(t * columns, 0.0);
    auto view = v.getLocalViewHost(Tpetra::Access::ReadWrite);
    const std::size_t stride = view.extent(1) > 1 ? view.stride(1) : view.extent(0);
    for (std::size_t j = 0; j < columns; ++j) {
      double* column = view.data() + j * stride;
      projector->remove_local_modes(first_node, end_node, column);
      projector->translation_dots(first_node, end_node, column, dots.data() + j * t);
    }
    if (t > 0)
      Teuchos::reduceAll<int, double>(*v.getMap()->getComm(), Teuchos::REDUCE_SUM, static_cast<int>(t * columns), dots.data(),
                                      total.data());
    for (std::size_t j = 0; j < columns; ++j) projector->remove_translations(first_node, end_node, total.data() + j * t, view.data() + j * stride);
  };
}
}  // namespace detail

namespace {

/// Columns of a distributed MultiVector, gathered onto rank 0 (empty elsewhere).
Eigen::MatrixXd gather_columns(const MV& v, const std::vector<int>& columns) {
  const auto comm = v.getMap()->getComm();
  const auto n = static_cast<long long>(v.getMap()->getGlobalNumElements());
  const auto root_map = Teuchos::rcp(new tpetra::Map(n, comm->getRank() == 0 ? n : 0, GO(0), comm));
  Tpetra::Import<> importer(v.getMap(), root_map);
  MV root(root_map, v.getNumVectors());
  root.doImport(v, importer, Tpetra::INSERT);
  Eigen::MatrixXd out;
  if (comm->getRank() != 0) return out;
  out.resize(n, static_cast<Eigen::Index>(columns.size()));
  auto view = root.getLocalViewHost(Tpetra::Access::ReadOnly);
  for (std::size_t j = 0; j < columns.size(); ++j)
    for (long long r = 0; r < n; ++r) out(r, static_cast<Eigen::Index>(j)) = view(r, columns[j]);
  return out;
}

void broadcast_matrix(const tpetra::Comm& comm, Eigen::MatrixXd& m) {
  long long shape[2] = {m.rows(), m.cols()};
  Teuchos::broadcast(comm, 0, 2, shape);
  if (comm.getRank() != 0) m.resize(shape[0], shape[1]);
  if (shape[0] * shape[1] > 0) Teuchos::broadcast(comm, 0, static_cast<int>(shape[0] * shape[1]), m.data());
}

void broadcast_modes(const tpetra::Comm& comm, std::vector<Mode>& modes) {
  int count = static_cast<int>(modes.size());
  Teuchos::broadcast(comm, 0, &count);
  std::vector<double> packed(5 * static_cast<std::size_t>(count));
  if (comm.getRank() == 0)
    for (int k = 0; k < count; ++k) {
      const Mode& m = modes[k];
      const double fields[5] = {m.eigenvalue, m.angular_frequency, m.participation, m.rotational_share, m.residual};
      std::copy(fields, fields + 5, packed.begin() + 5 * k);
    }
  if (count > 0) Teuchos::broadcast(comm, 0, 5 * count, packed.data());
  modes.resize(count);
  for (int k = 0; k < count; ++k) modes[k] = {packed[5 * k], packed[5 * k + 1], packed[5 * k + 2], packed[5 * k + 3], packed[5 * k + 4]};
}

/// Displacements v = S^-1 y, normalised to v^T M v = 1 (mass-weighted: |y| = 1) or |v| = 1.
Eigen::MatrixXd displacements(const network::VibrationSystem& system, Eigen::MatrixXd y) {
  for (Eigen::Index r = 0; r < y.rows(); ++r) y.row(r) /= system.scale[static_cast<std::size_t>(r)];
  for (Eigen::Index c = 0; c < y.cols(); ++c) {
    double norm2 = 0.0;
    for (Eigen::Index r = 0; r < y.rows(); ++r) {
      const double s = system.options.mass_weighted ? system.scale[static_cast<std::size_t>(r)] : 1.0;
      norm2 += s * s * y(r, c) * y(r, c);
    }
    if (norm2 > 0.0) y.col(c) /= std::sqrt(norm2);
  }
  return y;
}

bool in_window(const ModesOptions& options, double angular_frequency) {
  return !options.window || (angular_frequency >= options.window->first && angular_frequency <= options.window->second);
}

void dense_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, const ModesOptions& options,
                 ModeSpectrum& out) {
  const auto comm = system.map->getComm();
  const detail::DenseEigen dense = detail::dense_eigen(*system.matrix);
  out.spectrum.assign(dense.values.data(), dense.values.data() + dense.values.size());
  out.solves = 1;
  const double zero = options.zero_threshold * system.norm_bound;
  long long counts[1] = {0};
  if (comm->getRank() == 0) {
    const Eigen::Index n = dense.values.size();
    const Eigen::MatrixXd residual = dense.matrix * dense.vectors - dense.vectors * dense.values.asDiagonal();
    std::vector<int> zero_columns, kept;
    for (Eigen::Index k = 0; k < n; ++k) {
      const double lambda = dense.values[k];
      const double r = residual.col(k).norm() / system.norm_bound;
      out.max_residual = std::max(out.max_residual, r);
      if (lambda <= zero) {
        zero_columns.push_back(static_cast<int>(k));
        continue;
      }
      Mode mode;
      mode.eigenvalue = lambda;
      mode.residual = r;
      finish_mode(mode, mode_sums(dense.vectors.col(k).data(), static_cast<std::size_t>(n), system.dofs_per_grain()),
                  system.n_grains);
      if (!in_window(options, mode.angular_frequency)) continue;
      out.modes.push_back(mode);
      kept.push_back(static_cast<int>(k));
    }
    counts[0] = static_cast<long long>(zero_columns.size());
    // Mechanisms: the part of the numerical kernel outside the structural one.
    Eigen::MatrixXd z(n, static_cast<Eigen::Index>(zero_columns.size()));
    for (std::size_t j = 0; j < zero_columns.size(); ++j) z.col(static_cast<Eigen::Index>(j)) = dense.vectors.col(zero_columns[j]);
    if (kernel.in_matrix() > 0 && z.cols() > 0) {
      Eigen::MatrixXd q = Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(kernel.in_matrix()));
      fill_structural(system, kernel, 0, n, [&](long long r, long long c, double v) { q(r, c) = v; });
      z -= q * (q.transpose() * z);
    }
    if (z.cols() > 0) {
      Eigen::JacobiSVD<Eigen::MatrixXd> svd(z, Eigen::ComputeThinU);
      Eigen::Index m = 0;
      while (m < svd.singularValues().size() && svd.singularValues()[m] > 0.5) ++m;
      out.mechanisms = svd.matrixU().leftCols(m);
    }
    if (options.keep_vectors) {
      Eigen::MatrixXd y(n, static_cast<Eigen::Index>(kept.size()));
      for (std::size_t j = 0; j < kept.size(); ++j) y.col(static_cast<Eigen::Index>(j)) = dense.vectors.col(kept[j]);
      out.vectors = displacements(system, y);
    }
  }
  Teuchos::broadcast(*comm, 0, 1, counts);
  Teuchos::broadcast(*comm, 0, &out.max_residual);
  out.numerical_zero_modes = static_cast<std::size_t>(counts[0]);
  out.kernel_complete = true;
  broadcast_modes(*comm, out.modes);
  broadcast_matrix(*comm, out.mechanisms);
}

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

/// Anasazi on the shifted inverse. When a run falls short (too few non-zero modes, or a window
/// not yet covered), the next run looks for the rest only: every pair found so far joins the
/// structural kernel as an auxiliary vector, so no work is repeated.
void anasazi_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, EigenMethod method,
                   const ModesOptions& options, ModeSpectrum& out) {
  const auto comm = system.map->getComm();
  const double zero = options.zero_threshold * system.norm_bound;
  const std::size_t n = system.n_unknowns();
  std::size_t room = n - std::min(n, kernel.in_matrix());
  GRANET_REQUIRE(room > 3, "modes: no room for an iterative eigensolver (" + std::to_string(room) +
                               " unknowns outside the structural kernel); use --method dense");
  detail::ShiftInvertRequest request;
  request.method = method;
  request.tolerance = options.tolerance;
  request.max_restarts = options.max_restarts;
  double reach = 0.0;  // window: every eigenvalue within this distance of the shift is wanted
  int wanted = options.nev + 5;
  if (options.window) {
    const double low = options.window->first * options.window->first, high = options.window->second * options.window->second;
    request.shift = 0.5 * (low + high);
    request.definite = false;
    reach = 0.5 * (high - low);
    wanted = 20;
  } else {
    request.shift = -1e-8 * system.norm_bound;
  }
  detail::OperatorStatistics statistics;
  const auto shift_invert =
      detail::make_shift_invert(system.matrix, request.shift, request.definite, detail::structural_projection(system, kernel),
                                static_cast<long long>(kernel.in_matrix()), statistics);
  std::vector<Teuchos::RCP<const MV>> batches;
  std::vector<FoundPair> found;
  for (int attempt = 0;; ++attempt) {
    // Leave the Krylov basis room beyond the wanted vectors (a third of the space at most).
    request.nev = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(wanted), std::max<std::size_t>(1, room / 3)));
    // Default blocks: 1 for Krylov-Schur (the cheapest here, bench/run_modes_bench.sh; copies of
    // a degenerate eigenvalue still come out, as rounding seeds them and later runs look for the
    // rest), 4 for Block Davidson, 10 for LOBPCG (which needs a block to converge well).
    const int default_block = method == EigenMethod::lobpcg ? 10 : method == EigenMethod::block_davidson ? 4 : 1;
    request.block_size = options.block_size > 0 ? options.block_size : std::min(request.nev, default_block);
    // The structural kernel is projected out by the operator; what earlier runs found is
    // handed to Anasazi as auxiliary vectors.
    std::vector<Teuchos::RCP<const MV>> aux_parts(batches.begin(), batches.end());
    const Teuchos::RCP<const MV> vectors =
        detail::shift_invert_vectors(shift_invert, side_by_side(system.map, aux_parts), request);
    ++out.solves;
    batches.push_back(vectors);
    const auto pairs = evaluate(system, *vectors, batches.size() - 1);
    found.insert(found.end(), pairs.begin(), pairs.end());
    room -= std::min(room, pairs.size());

    std::size_t wanted_found = 0;
    double farthest = 0.0, last_farthest = 0.0;
    for (const FoundPair& p : found) {
      farthest = std::max(farthest, std::abs(p.lambda - request.shift));
      wanted_found += p.lambda > zero && in_window(options, std::sqrt(std::max(0.0, p.lambda)));
    }
    for (const FoundPair& p : pairs) last_farthest = std::max(last_farthest, std::abs(p.lambda - request.shift));
    const bool last = attempt >= 10 || room <= 3;
    bool done;
    if (options.window) {
      done = last_farthest > reach || last;
      // A window from 0 searched past its edge holds every zero mode.
      out.kernel_complete = farthest > reach && options.window->first == 0.0;
      wanted = 2 * request.nev;
    } else {
      done = static_cast<int>(wanted_found) >= options.nev || last;
      out.kernel_complete = wanted_found > 0;
      // Mechanisms took places: look for the rest, and for twice as many while they keep coming.
      const bool only_zeros = std::all_of(pairs.begin(), pairs.end(), [&](const FoundPair& p) { return p.lambda <= zero; });
      wanted = std::max(options.nev - static_cast<int>(wanted_found) + 5, only_zeros ? 2 * request.nev : 0);
    }
    if (done) break;
  }
  out.operator_applications = statistics.applications;
  out.refinement_steps = statistics.refinement_steps;
  out.factorization_seconds = statistics.factorization_seconds;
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
    if (!zero_columns[b].empty()) zero_parts.push_back(gather_columns(*batches[b], zero_columns[b]));
  if (comm->getRank() == 0 && n_zero > 0) {
    Eigen::MatrixXd z(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n_zero));
    Eigen::Index at = 0;
    for (const auto& part : zero_parts) {
      z.middleCols(at, part.cols()) = part;
      at += part.cols();
    }
    // Orthonormal columns (Anasazi's are, to its tolerance; make it exact).
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(z);
    out.mechanisms = qr.householderQ() * Eigen::MatrixXd::Identity(z.rows(), z.cols());
  }
  broadcast_matrix(*comm, out.mechanisms);
  if (options.keep_vectors) {
    std::vector<Eigen::MatrixXd> columns;
    for (const auto& [batch, column] : mode_order) columns.push_back(gather_columns(*batches[batch], {column}));
    if (comm->getRank() == 0) {
      Eigen::MatrixXd y(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(columns.size()));
      for (std::size_t k = 0; k < columns.size(); ++k) y.col(static_cast<Eigen::Index>(k)) = columns[k].col(0);
      out.vectors = displacements(system, y);
    }
  }
}

}  // namespace

EigenMethod parse_eigen_method(const std::string& name) {
  if (name == "auto") return EigenMethod::automatic;
  if (name == "dense") return EigenMethod::dense;
  if (name == "lobpcg") return EigenMethod::lobpcg;
  if (name == "block-davidson") return EigenMethod::block_davidson;
  if (name == "krylov-schur") return EigenMethod::krylov_schur;
  throw InputError("--method: unknown eigensolver '" + name + "' (expected auto, dense, lobpcg, block-davidson or krylov-schur)");
}

std::string eigen_method_name(EigenMethod method) {
  switch (method) {
    case EigenMethod::automatic: return "auto";
    case EigenMethod::dense: return "dense";
    case EigenMethod::lobpcg: return "lobpcg";
    case EigenMethod::block_davidson: return "block-davidson";
    case EigenMethod::krylov_schur: return "krylov-schur";
  }
  return "?";
}

ModeSpectrum compute_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel,
                           const ModesOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  GRANET_REQUIRE(options.nev > 0, "--nev: must be positive");
  if (options.window)
    GRANET_REQUIRE(options.window->first >= 0.0 && options.window->second > options.window->first,
                   "--window: needs 0 <= wmin < wmax");
  ModeSpectrum out;
  out.structural_zero_modes = kernel.in_matrix();
  out.springless_zero_modes = kernel.springless_modes();
  out.norm_bound = system.norm_bound;
  out.problem = system.options.mass_weighted ? "mass" : "stiffness";
  EigenMethod method = options.method;
  if (method == EigenMethod::automatic)
    method = system.n_unknowns() <= options.dense_limit ? EigenMethod::dense : EigenMethod::krylov_schur;
  if (options.window && method != EigenMethod::dense) method = EigenMethod::krylov_schur;
  out.method = eigen_method_name(method);
  if (system.n_unknowns() == 0) {
    out.kernel_complete = true;
  } else if (method == EigenMethod::dense) {
    dense_modes(system, kernel, options, out);
  } else {
    anasazi_modes(system, kernel, method, options, out);
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

std::vector<double> frequency_histogram(const std::vector<Mode>& modes, const std::vector<double>& edges) {
  std::vector<double> counts(edges.size() > 1 ? edges.size() - 1 : 0, 0.0);
  for (const Mode& m : modes) {
    const auto it = std::upper_bound(edges.begin(), edges.end(), m.angular_frequency);
    if (it == edges.begin() || it == edges.end()) continue;
    counts[static_cast<std::size_t>(it - edges.begin() - 1)] += 1.0;
  }
  return counts;
}

}  // namespace granet::solvers
