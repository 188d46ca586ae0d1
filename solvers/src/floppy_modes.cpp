// The floppy-mode report: structural counts, mechanisms as clusters of the grains they move,
// hyperstaticity. Trilinos-free: it reads the replicated kernel and mechanism vectors.
#include "granet/solvers/floppy_modes.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace granet::solvers {
namespace {

/// Share of the mechanism space a grain must carry to count as moved by it (the trace of the
/// projector onto the space, restricted to the grain's unknowns; the whole trace is its dimension).
constexpr double kMovedShare = 1e-8;

std::size_t find_root(std::vector<std::size_t>& parent, std::size_t k) {
  while (parent[k] != k) k = parent[k] = parent[parent[k]];
  return k;
}

}  // namespace

FloppyReport floppy_report(const Packing& packing, const network::VibrationSystem& system,
                           const network::StructuralKernel& kernel, const ModeSpectrum& spectrum) {
  FloppyReport report;
  const auto& dofs = system.dofs;
  const int per_grain = system.dofs_per_grain();
  report.springs = network::spring_set_name(system.options.springs);
  report.frictionless = system.options.frictionless;
  report.method = spectrum.method;
  report.method_reason = spectrum.method_reason;
  report.kernel_complete = spectrum.kernel_complete;
  report.translations = kernel.translations;
  report.springless = kernel.springless;
  report.springless_modes = kernel.springless_modes();
  report.one_contact = kernel.one_contact;
  report.two_contact = kernel.two_contact;
  for (std::size_t g = 0; g < packing.n_grains(); ++g)
    if (system.springs.is_rattler[g]) report.springless_grains.push_back(g);
  for (const network::LocalKernel& local : kernel.local) {
    const std::size_t grain = dofs.grain_of_node[local.node], modes = static_cast<std::size_t>(local.basis.cols());
    if (local.contacts == 1) {
      report.one_contact_modes += modes;
      report.one_contact_grains.push_back(grain);
    } else if (local.contacts == 2) {
      report.two_contact_modes += modes;
      report.two_contact_grains.push_back(grain);
    } else {
      report.other_local_modes += modes;
      report.other_local_grains.push_back(grain);
    }
  }
  for (auto* list : {&report.one_contact_grains, &report.two_contact_grains, &report.other_local_grains})
    std::sort(list->begin(), list->end());

  report.mechanisms = static_cast<std::size_t>(spectrum.mechanisms.cols());
  report.zero_modes = spectrum.total_zero_modes();
  report.network_grains = dofs.n_nodes();
  report.contacts = system.springs.backbone.size();
  report.constraints = system.n_constraints;
  report.unknowns = system.n_unknowns();
  report.hyperstaticity = static_cast<long long>(report.constraints) - static_cast<long long>(report.unknowns) +
                          static_cast<long long>(spectrum.numerical_zero_modes);
  report.coordination = report.network_grains > 0 ? 2.0 * report.contacts / report.network_grains : 0.0;
  report.isostatic_coordination = system.options.frictionless ? 6.0 : 4.0;

  // Mechanism clusters: grains that carry part of the mechanism space, joined through springs.
  if (report.mechanisms > 0) {
    const std::size_t n_nodes = dofs.n_nodes();
    std::vector<double> share(n_nodes, 0.0);
    for (std::size_t node = 0; node < n_nodes; ++node)
      share[node] = spectrum.mechanisms.middleRows(static_cast<Eigen::Index>(node * per_grain), per_grain).squaredNorm();
    std::vector<std::size_t> parent(n_nodes);
    std::iota(parent.begin(), parent.end(), 0);
    for (std::size_t b : system.springs.backbone) {
      const auto& c = system.springs.contacts[b];
      const auto a = static_cast<std::size_t>(dofs.node_of_grain[c.i]), d = static_cast<std::size_t>(dofs.node_of_grain[c.j]);
      if (share[a] > kMovedShare && share[d] > kMovedShare) parent[find_root(parent, a)] = find_root(parent, d);
    }
    std::vector<long long> cluster_of_root(n_nodes, -1);
    std::vector<double> dimension;
    for (std::size_t node = 0; node < n_nodes; ++node) {
      if (share[node] <= kMovedShare) continue;
      const std::size_t root = find_root(parent, node);
      if (cluster_of_root[root] < 0) {
        cluster_of_root[root] = static_cast<long long>(report.mechanism_clusters.size());
        report.mechanism_clusters.emplace_back();
        dimension.push_back(0.0);
      }
      const auto k = static_cast<std::size_t>(cluster_of_root[root]);
      report.mechanism_clusters[k].grains.push_back(dofs.grain_of_node[node]);
      dimension[k] += share[node];
    }
    for (std::size_t k = 0; k < report.mechanism_clusters.size(); ++k) {
      auto& cluster = report.mechanism_clusters[k];
      std::sort(cluster.grains.begin(), cluster.grains.end());
      cluster.dimension = static_cast<std::size_t>(std::llround(dimension[k]));
    }
    std::sort(report.mechanism_clusters.begin(), report.mechanism_clusters.end(),
              [](const Mechanism& a, const Mechanism& b) { return a.grains < b.grains; });
  }
  return report;
}

}  // namespace granet::solvers
