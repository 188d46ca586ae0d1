// The kernel polynomial method (Weisse et al., Rev. Mod. Phys. 78, 275, 2006): Chebyshev
// moments mu_k = tr T_k(X) of the rescaled X = (2 A / b - 1) / (1 + eps), b >= lambda_max,
// estimated with Rademacher vectors; the Jackson kernel damps the Gibbs oscillations; the count
// in [x_a, x_b] integrates the expansion in closed form.
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_MultiVector.hpp>

#include <cmath>

#include "eigen_internals.hpp"
#include "granet/core/error.hpp"
#include "granet/solvers/vibration_modes.hpp"

namespace granet::solvers {

std::vector<double> kpm_histogram(const network::VibrationSystem& system, const network::StructuralKernel& kernel,
                                  const std::vector<double>& edges, const KpmOptions& options) {
  using MV = tpetra::MultiVector;
  GRANET_REQUIRE(options.moments >= 2 && options.vectors >= 1, "KPM: needs at least 2 moments and 1 vector");
  std::vector<double> counts(edges.size() > 1 ? edges.size() - 1 : 0, 0.0);
  if (system.n_unknowns() == 0 || counts.empty()) return counts;
  const int m = options.moments, r = options.vectors;
  const double b = system.norm_bound, eps = 0.01;

  MV v0(system.map, r), v1(system.map, r), v2(system.map, r), av(system.map, r);
  {
    auto view = v0.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const auto first = system.map->getMinGlobalIndex();
    for (std::size_t i = 0; i < view.extent(0); ++i)
      for (int j = 0; j < r; ++j)
        view(i, j) = detail::hashed_uniform(first + static_cast<long long>(i), j, options.seed) < 0.0 ? -1.0 : 1.0;
  }
  // Off the structural kernel (an invariant subspace of A).
  if (kernel.in_matrix() > 0) detail::structural_projection(system, kernel)(v0);
  // X v = (2/b A v - v) / (1 + eps).
  auto apply_x = [&](const MV& in, MV& out) {
    system.matrix->apply(in, av);
    out.update(2.0 / (b * (1.0 + eps)), av, -1.0 / (1.0 + eps), in, 0.0);
  };
  std::vector<double> mu(m, 0.0), dots(r);
  auto trace = [&](const MV& v) {
    v.dot(v0, Teuchos::ArrayView<double>(dots));
    double s = 0.0;
    for (double d : dots) s += d;
    return s / r;
  };
  mu[0] = trace(v0);
  apply_x(v0, v1);
  mu[1] = trace(v1);
  MV* previous = &v0;
  MV* current = &v1;
  MV* next = &v2;
  MV keep(v0, Teuchos::Copy);  // v0 is overwritten by the recursion; the traces need it
  for (int k = 2; k < m; ++k) {
    apply_x(*current, *next);
    next->update(-1.0, *previous, 2.0);
    std::swap(previous, current);
    std::swap(current, next);
    current->dot(keep, Teuchos::ArrayView<double>(dots));
    double s = 0.0;
    for (double d : dots) s += d;
    mu[k] = s / r;
  }
  // Jackson kernel.
  const double phase = M_PI / (m + 1);
  for (int k = 0; k < m; ++k)
    mu[k] *= ((m - k + 1) * std::cos(phase * k) + std::sin(phase * k) / std::tan(phase)) / (m + 1);
  auto x_of = [&](double frequency) {
    const double x = (2.0 * frequency * frequency / b - 1.0) / (1.0 + eps);
    return std::max(-1.0, std::min(1.0, x));
  };
  for (std::size_t bin = 0; bin < counts.size(); ++bin) {
    const double ta = std::acos(x_of(edges[bin])), tb = std::acos(x_of(edges[bin + 1]));
    double count = mu[0] * (ta - tb) / M_PI;
    for (int k = 1; k < m; ++k) count += 2.0 * mu[k] * (std::sin(k * ta) - std::sin(k * tb)) / (k * M_PI);
    counts[bin] = count;
  }
  return counts;
}

}  // namespace granet::solvers
