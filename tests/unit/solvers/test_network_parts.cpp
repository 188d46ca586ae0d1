// The moduli from each rank's part of the network (network_part.hpp) against those from the
// whole network, on a stored frictional packing with rattlers and two-coordinated grains
// replicated, on 1 and 2 ranks: the same K~, L^T and k (their layouts differ, the
// matrices not), the same structural reduction (the neighbour grains' bases imported), the
// same C and the same estimates.
#include <gtest/gtest.h>

#include <Tpetra_Core.hpp>

#include <Eigen/Core>
#include <algorithm>
#include <array>
#include <string>

#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/grain_part.hpp"
#include "granet/network/network_part.hpp"
#include "granet/network/state_summary.hpp"
#include "granet/solvers/direct_estimates.hpp"
#include "granet/solvers/estimates.hpp"
#include "granet/solvers/moduli.hpp"
#include "structural_reduction.hpp"
#include "lattice_factory.hpp"
#include "tpetra_dense.hpp"

namespace granet::solvers::detail {
namespace {

using testing::to_dense;

/// The stored cell replicated `times`: the slabs of two ranks are then each several grains thick.
Packing stored_replica(const std::array<int, 3>& times) {
  const Packing cell =
      read_granet_hdf5_state(std::string(GRANET_REGRESSION_DIR) + "/packings/dlo_100_frictional.h5").packing;
  return replicate(cell, times);
}

double relative_difference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / b.cwiseAbs().maxCoeff();
}

TEST(NetworkParts, AssembleTheWholeNetworksSystemAndReduction) {
  const Packing p = stored_replica({2, 1, 1});  // dense matrices of 1200 rows
  const network::ContactNetwork whole = network::build_contact_network(p);
  const network::ContactNetwork part = network::build_network_part(MPI_COMM_WORLD, p);
  const auto comm = Tpetra::getDefaultComm();
  const network::ElasticSystem a = network::assemble_elastic_system(comm, p, part, {});
  const network::ElasticSystem b = network::assemble_elastic_system(comm, p, whole, {});
  // The same numbering: every grain's node, and each rank's own nodes' grains.
  ASSERT_EQ(a.dofs.node_of_grain, b.dofs.node_of_grain);
  ASSERT_EQ(a.dofs.n_nodes(), b.dofs.n_nodes());
  EXPECT_EQ(a.n_contacts, b.n_contacts);
  EXPECT_EQ(a.n_two_coordinated, b.n_two_coordinated);
  EXPECT_GT(b.n_two_coordinated, 0u);
  // Each rank owns the nodes of its home grains, and knows the grains of those only.
  EXPECT_EQ(a.dofs.grain_of_node.size(), a.layout.owned_nodes().size());
  for (std::size_t node = a.layout.owned_nodes().begin; node < a.layout.owned_nodes().end; ++node) {
    EXPECT_EQ(a.dofs.grain_of(node), b.dofs.grain_of_node[node]);
    EXPECT_TRUE(part.is_home(a.dofs.grain_of(node)));
  }
  const long n = static_cast<long>(b.dofs.n_dofs());
  const Eigen::MatrixXd ka = to_dense(*a.k_tilde, n, n), kb = to_dense(*b.k_tilde, n, n);
  EXPECT_LT(relative_difference(ka, kb), 1e-14);
  EXPECT_LT(relative_difference(to_dense(*a.l_transpose, n), to_dense(*b.l_transpose, n)), 1e-14);
  EXPECT_LT(relative_difference(a.k_strain, b.k_strain), 1e-14);

  const StructuralReduction ra(p, part, a), rb(p, whole, b);
  EXPECT_EQ(ra.removed_modes(), rb.removed_modes());
  EXPECT_GE(rb.removed_modes(), b.n_two_coordinated);
  EXPECT_LT(relative_difference(to_dense(*ra.reduce(*a.k_tilde), n, n), to_dense(*rb.reduce(*b.k_tilde), n, n)), 1e-14);
}

TEST(NetworkParts, GiveTheWholeNetworksModuliByEverySolverAndLaw) {
  const Packing p = stored_replica({2, 2, 2});
  const network::ContactNetwork whole = network::build_contact_network(p);
  const network::ContactNetwork part = network::build_network_part(MPI_COMM_WORLD, p);
  for (const char* method : {"direct", "multigrid", "iterative", "linear law"}) {
    ModuliOptions options;
    options.method = method;
    // The linear law's K_N, the mean Hertz K_N, is the whole network's on every rank.
    if (std::string(method) == "linear law") {
      options.method = "multigrid";
      options.contact_law.law = network::ContactLaw::linear;
    }
    const ModuliReport a = compute_moduli(MPI_COMM_WORLD, p, part, options);
    const ModuliReport b = compute_moduli(MPI_COMM_WORLD, p, whole, options);
    EXPECT_EQ(a.solver_choice, options.method);
    EXPECT_LT(relative_difference(a.moduli, b.moduli), std::string(method) == "iterative" ? 1e-8 : 1e-10) << method;
    EXPECT_EQ(a.n_contacts, b.n_contacts) << method;
    EXPECT_EQ(a.n_nodes, b.n_nodes) << method;
    EXPECT_NEAR(a.mean_normal_stiffness, b.mean_normal_stiffness, 1e-12 * b.mean_normal_stiffness) << method;
    EXPECT_NEAR(a.mean_contact_diameter, b.mean_contact_diameter, 1e-12 * b.mean_contact_diameter) << method;
  }
}

TEST(NetworkParts, ARankWithoutLocalModesJoinsTheReduction) {
  // One two-coordinated grain (index 36, in the crystal's second layer along x) and its two
  // neighbours, all on rank 0 of two: rank 1 has no local mode near it, yet the reduction's
  // collectives are every rank's.
  const Packing p = testing::simple_cubic_with_two_coordinated_grain(6, 1e-3, 2e-3, 36);
  const network::ContactNetwork whole = network::build_contact_network(p);
  const network::ContactNetwork part = network::build_network_part(MPI_COMM_WORLD, p);
  ModuliOptions options;
  options.method = "multigrid";
  const ModuliReport a = compute_moduli(MPI_COMM_WORLD, p, part, options);
  const ModuliReport b = compute_moduli(MPI_COMM_WORLD, p, whole, options);
  EXPECT_EQ(b.n_two_coordinated, 1u);
  EXPECT_EQ(a.n_two_coordinated, 1u);
  EXPECT_LT(relative_difference(a.moduli, b.moduli), 1e-10);
}

TEST(NetworkParts, GiveTheWholeNetworksEstimates) {
  const Packing p = stored_replica({2, 2, 2});
  const network::ContactNetwork whole = network::build_contact_network(p);
  const network::ContactNetwork part = network::build_network_part(MPI_COMM_WORLD, p);
  const network::StateSummary sa = network::summarize(p, part), sb = network::summarize(p, whole);
  const ClosedFormEstimates a = closed_form_estimates(p, part, sa), b = closed_form_estimates(p, whole, sb);
  EXPECT_GT(b.c0, 0.0);
  EXPECT_NEAR(a.c0, b.c0, 1e-12 * b.c0);
  EXPECT_NEAR(a.z13, b.z13, 1e-12);
  EXPECT_NEAR(a.z53_tilde, b.z53_tilde, 1e-12);
  EXPECT_NEAR(a.d_tilde, b.d_tilde, 1e-12 * b.d_tilde);
  EXPECT_LT(relative_difference(a.voigt, b.voigt), 1e-12);
  EXPECT_LT(relative_difference(a.voigt_common_spin, b.voigt_common_spin), 1e-12);
  EXPECT_NEAR(a.proportional_compliance, b.proportional_compliance, 1e-12 * b.proportional_compliance);
  const DirectEstimates da = direct_estimates(p, part, {}, sa.stress), db = direct_estimates(p, whole, {}, sb.stress);
  EXPECT_LT(relative_difference(da.voigt, db.voigt), 1e-12);
  EXPECT_LT(relative_difference(da.voigt_common_spin, db.voigt_common_spin), 1e-12);
  EXPECT_GT(db.reuss_compliance, 0.0);
  EXPECT_NEAR(da.reuss_compliance, db.reuss_compliance, 1e-12 * db.reuss_compliance);
}

TEST(NetworkParts, OfTheGrainsEachRankHoldsGiveTheWholeNetworksSummaryEstimatesAndModuli) {
  // Read in parts: each rank holds its slab of grains and a halo (three quarters of them on two
  // ranks), numbers them its own way, and the results are the whole read's.
  const std::string path = testing::scratch_path("held_grains.h5");
  write_granet_hdf5(path, stored_replica({6, 2, 2}));
  const Packing p = read_packing(path).packing;
  const network::ContactNetwork whole = network::build_contact_network(p);
  network::GrainPart grains = network::read_grain_part(MPI_COMM_WORLD, path, -1, {});
  network::read_stored_contacts_of_part(MPI_COMM_WORLD, path, -1, grains);
  const network::ContactNetwork part = network::build_network_part(MPI_COMM_WORLD, grains);
  const Packing& held = grains.packing;
  int n_ranks = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n_ranks);
  if (n_ranks > 1) {
    EXPECT_LT(held.n_grains(), p.n_grains());
  }

  const network::StateSummary sa = network::summarize(held, part), sb = network::summarize(p, whole);
  EXPECT_EQ(sa.n_grains, sb.n_grains);
  EXPECT_EQ(sa.n_rattlers, sb.n_rattlers);
  EXPECT_EQ(sa.n_geometric_contacts, sb.n_geometric_contacts);
  EXPECT_EQ(sa.n_backbone_contacts, sb.n_backbone_contacts);
  EXPECT_EQ(sa.n_stale_stored_contacts, sb.n_stale_stored_contacts);
  EXPECT_NEAR(sa.solid_fraction, sb.solid_fraction, 1e-12 * sb.solid_fraction);
  EXPECT_NEAR(sa.mean_diameter, sb.mean_diameter, 1e-12 * sb.mean_diameter);
  EXPECT_NEAR(sa.coordination, sb.coordination, 1e-12 * sb.coordination);
  EXPECT_LT(relative_difference(sa.stress, sb.stress), 1e-12);
  EXPECT_LT(relative_difference(sa.fabric, sb.fabric), 1e-12);
  EXPECT_NEAR(sa.f2, sb.f2, 1e-12);
  EXPECT_NEAR(sa.force_imbalance, sb.force_imbalance, 1e-12 * std::max(1.0, sb.force_imbalance));
  EXPECT_GT(sb.torque_imbalance, 0.0);
  EXPECT_NEAR(sa.torque_imbalance, sb.torque_imbalance, 1e-12 * sb.torque_imbalance);
  EXPECT_GT(sb.kinetic_ratio, 0.0);
  EXPECT_NEAR(sa.kinetic_ratio, sb.kinetic_ratio, 1e-10 * sb.kinetic_ratio);
  EXPECT_NEAR(sa.kinetic_energy_per_grain, sb.kinetic_energy_per_grain, 1e-12 * sb.kinetic_energy_per_grain);

  const ClosedFormEstimates ea = closed_form_estimates(held, part, sa), eb = closed_form_estimates(p, whole, sb);
  EXPECT_GT(eb.c0, 0.0);
  EXPECT_NEAR(ea.c0, eb.c0, 1e-12 * eb.c0);
  EXPECT_NEAR(ea.proportional_compliance, eb.proportional_compliance, 1e-12 * eb.proportional_compliance);
  const DirectEstimates da = direct_estimates(held, part, {}, sa.stress), db = direct_estimates(p, whole, {}, sb.stress);
  EXPECT_LT(relative_difference(da.voigt, db.voigt), 1e-12);
  EXPECT_NEAR(da.reuss_compliance, db.reuss_compliance, 1e-12 * db.reuss_compliance);

  for (const char* method : {"direct", "multigrid"}) {
    ModuliOptions options;
    options.method = method;
    const ModuliReport a = compute_moduli(MPI_COMM_WORLD, held, part, options);
    const ModuliReport b = compute_moduli(MPI_COMM_WORLD, p, whole, options);
    EXPECT_LT(relative_difference(a.moduli, b.moduli), 1e-10) << method;
    EXPECT_EQ(a.n_nodes, b.n_nodes) << method;
    EXPECT_EQ(a.n_contacts, b.n_contacts) << method;
    EXPECT_EQ(a.n_two_coordinated, b.n_two_coordinated) << method;
    EXPECT_GT(a.n_two_coordinated, 0u) << method;
  }
}

}  // namespace
}  // namespace granet::solvers::detail
