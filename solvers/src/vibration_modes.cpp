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
  mode.frequency = std::sqrt(std::max(0.0, mode.eigenvalue));
}

/// The structural kernel as orthonormal columns: translations, then local modes. Row `r` of
/// the block [first_row, first_row + rows) goes to out(r - first_row, column).
template <class Set>
void fill_structural(const network::VibrationSystem& system, const network::StructuralKernel& kernel, long long first_row,
                     long long rows, Set&& set) {
  const int per_grain = system.dofs_per_grain;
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
Teuchos::RCP<MV> structural_vectors(const network::VibrationSystem& system, const network::StructuralKernel& kernel) {
  auto q = Teuchos::rcp(new MV(system.map, std::max<std::size_t>(1, kernel.in_matrix())));
  if (kernel.in_matrix() == 0) return Teuchos::null;
  auto view = q->getLocalViewHost(Tpetra::Access::OverwriteAll);
  Kokkos::deep_copy(view, 0.0);
  fill_structural(system, kernel, system.map->getMinGlobalIndex(), static_cast<long long>(system.map->getNodeNumElements()),
                  [&](long long r, long long c, double v) { view(r, c) = v; });
  return q;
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
      const double fields[5] = {m.eigenvalue, m.frequency, m.participation, m.rotational_share, m.residual};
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

bool in_window(const ModesOptions& options, double frequency) {
  return !options.window || (frequency >= options.window->first && frequency <= options.window->second);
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
      finish_mode(mode, mode_sums(dense.vectors.col(k).data(), static_cast<std::size_t>(n), system.dofs_per_grain),
                  system.n_grains);
      if (!in_window(options, mode.frequency)) continue;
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

void anasazi_modes(const network::VibrationSystem& system, const network::StructuralKernel& kernel, EigenMethod method,
                   const ModesOptions& options, ModeSpectrum& out) {
  const auto comm = system.map->getComm();
  const auto q = detail::structural_vectors(system, kernel);
  const double zero = options.zero_threshold * system.norm_bound;
  const std::size_t n = system.n_unknowns(), room = n - std::min(n, kernel.in_matrix());
  GRANET_REQUIRE(room > 1, "modes: no room for an iterative eigensolver (" + std::to_string(room) +
                               " unknowns outside the structural kernel); use --method dense");
  detail::ShiftInvertRequest request;
  request.method = method;
  request.tolerance = options.tolerance;
  request.max_restarts = options.max_restarts;
  double reach = 0.0;  // window: every eigenvalue within this distance of the shift is wanted
  if (options.window) {
    const double low = options.window->first * options.window->first, high = options.window->second * options.window->second;
    request.shift = 0.5 * (low + high);
    request.definite = false;
    reach = 0.5 * (high - low);
    request.nev = 20;
  } else {
    request.shift = -1e-8 * system.norm_bound;
    request.nev = options.nev + 5;
  }
  for (int attempt = 0;; ++attempt) {
    // Leave the Krylov basis room beyond the wanted vectors (a third of the space at most).
    request.nev = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(request.nev), std::max<std::size_t>(1, room / 3)));
    request.block_size = options.block_size > 0 ? options.block_size : std::min(request.nev, method == EigenMethod::lobpcg ? 10 : 4);
    const auto vectors = detail::shift_invert_vectors(system.matrix, q, request);
    ++out.solves;
    const int m = static_cast<int>(vectors->getNumVectors());
    MV product(system.map, m);
    system.matrix->apply(*vectors, product);
    std::vector<double> yay(m), yy(m);
    product.dot(*vectors, Teuchos::ArrayView<double>(yay));
    vectors->dot(*vectors, Teuchos::ArrayView<double>(yy));
    std::vector<double> lambda(m);
    for (int j = 0; j < m; ++j) lambda[j] = yay[j] / yy[j];
    MV residual(product, Teuchos::Copy);
    {
      auto r = residual.getLocalViewHost(Tpetra::Access::ReadWrite);
      auto y = vectors->getLocalViewHost(Tpetra::Access::ReadOnly);
      for (std::size_t i = 0; i < r.extent(0); ++i)
        for (int j = 0; j < m; ++j) r(i, j) -= lambda[j] * y(i, j);
    }
    std::vector<double> residual_norm(m);
    residual.norm2(Teuchos::ArrayView<double>(residual_norm));
    // Per-mode sums over this rank's grains, then over all ranks.
    std::vector<double> sums(3 * m, 0.0), total(3 * m, 0.0);
    {
      auto y = vectors->getLocalViewHost(Tpetra::Access::ReadOnly);
      std::vector<double> column(y.extent(0));
      for (int j = 0; j < m; ++j) {
        for (std::size_t i = 0; i < y.extent(0); ++i) column[i] = y(i, j);
        const ModeSums s = mode_sums(column.data(), column.size(), system.dofs_per_grain);
        sums[3 * j] = s.norm2;
        sums[3 * j + 1] = s.grain_sq;
        sums[3 * j + 2] = s.rotational;
      }
    }
    Teuchos::reduceAll<int, double>(*comm, Teuchos::REDUCE_SUM, 3 * m, sums.data(), total.data());
    std::vector<int> order(m);
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](int a, int b) { return lambda[a] < lambda[b]; });
    std::vector<Mode> modes;
    std::vector<int> mode_columns, zero_columns;
    double farthest = 0.0, max_residual = 0.0;
    for (int j : order) {
      max_residual = std::max(max_residual, residual_norm[j] / (system.norm_bound * std::sqrt(yy[j])));
      farthest = std::max(farthest, std::abs(lambda[j] - request.shift));
      if (lambda[j] <= zero) {
        zero_columns.push_back(j);
        continue;
      }
      Mode mode;
      mode.eigenvalue = lambda[j];
      mode.residual = residual_norm[j] / (system.norm_bound * std::sqrt(yy[j]));
      finish_mode(mode, {total[3 * j], total[3 * j + 1], total[3 * j + 2]}, system.n_grains);
      if (!in_window(options, mode.frequency)) continue;
      modes.push_back(mode);
      mode_columns.push_back(j);
    }
    const bool last = attempt >= 6 || static_cast<std::size_t>(request.nev) >= std::max<std::size_t>(1, room / 3);
    bool done;
    if (options.window) {
      done = farthest > reach || last;
      // A window from 0 that was searched to its edge holds every zero mode.
      out.kernel_complete = farthest > reach && options.window->first == 0.0;
    } else {
      done = static_cast<int>(modes.size()) >= options.nev || last;
      out.kernel_complete = !modes.empty();
      if (done && static_cast<int>(modes.size()) > options.nev) {
        modes.resize(static_cast<std::size_t>(options.nev));
        mode_columns.resize(static_cast<std::size_t>(options.nev));
      }
    }
    if (!done) {
      request.nev = options.window ? 2 * request.nev
                                   : request.nev + static_cast<int>(zero_columns.size()) + (options.nev - static_cast<int>(modes.size())) + 5;
      continue;
    }
    out.modes = std::move(modes);
    out.max_residual = max_residual;
    out.numerical_zero_modes = kernel.in_matrix() + zero_columns.size();
    out.mechanisms = gather_columns(*vectors, zero_columns);
    if (comm->getRank() == 0 && out.mechanisms.cols() > 0) {
      // Orthonormal columns (Anasazi's are, to its tolerance; make it exact).
      Eigen::HouseholderQR<Eigen::MatrixXd> qr(out.mechanisms);
      out.mechanisms = qr.householderQ() * Eigen::MatrixXd::Identity(out.mechanisms.rows(), out.mechanisms.cols());
    }
    broadcast_matrix(*comm, out.mechanisms);
    if (options.keep_vectors) {
      Eigen::MatrixXd y = gather_columns(*vectors, mode_columns);
      if (comm->getRank() == 0) out.vectors = displacements(system, y);
    }
    return;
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
  out.rattler_zero_modes = kernel.rattler_modes();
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
    const auto it = std::upper_bound(edges.begin(), edges.end(), m.frequency);
    if (it == edges.begin() || it == edges.end()) continue;
    counts[static_cast<std::size_t>(it - edges.begin() - 1)] += 1.0;
  }
  return counts;
}

}  // namespace granet::solvers
