// What the multigrid path tells MueLu about K~ (solvers/src/structural_reduction.hpp,
// rigid_body_modes.hpp), checked on a stored frictional packing with rattlers and
// two-coordinated grains (tests/regression/packings/dlo_100_frictional.h5), on 1 and 2 ranks:
//  - the directions the structural reduction removes are zero modes of K~, and it removes
//    exactly those: K~' has as many zero eigenvalues fewer as it removed directions;
//  - each near-null vector, restricted to a floating cluster of grains, is a rigid motion of
//    it: K~' z_C vanishes on every grain of C whose contacts stay inside C (to round-off for
//    translations, to the overlaps' term for rotations, G's lever arms being the radii), and
//    not at C's border, where the rest of the network holds the cluster;
//  - the translations are zero modes of K~' away from the grounded grain;
//  - the block scaling (block_scaling.hpp) gives K~'' = D^T K~' D unit diagonal blocks and the
//    same system: D^T K~' D y = K~'' y, and its vector maps are each other's inverses; blocks
//    with a zero mode (K~ before the reduction) fall back to their diagonal, consistently.
#include <gtest/gtest.h>

#include <Teuchos_CommHelpers.hpp>
#include <Teuchos_DefaultMpiComm.hpp>
#include <Tpetra_Core.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <limits>
#include <set>

#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/network/elastic_system.hpp"
#include "block_scaling.hpp"
#include "rigid_body_modes.hpp"
#include "structural_reduction.hpp"
#include "tpetra_dense.hpp"

namespace granet::solvers::detail {
namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

struct System {
  Packing packing;
  network::ContactNetwork network;
  network::ElasticSystem elastic;
  std::size_t rattlers = 0;
};

System system_of(Packing packing) {
  System out;
  out.packing = std::move(packing);
  out.network = network::build_contact_network(out.packing);
  out.elastic = network::assemble_elastic_system(Tpetra::getDefaultComm(), out.packing, out.network, {});
  out.rattlers = out.packing.n_grains() - out.elastic.dofs.n_nodes();
  return out;
}

Packing stored_cell() {
  return read_granet_hdf5_state(std::string(GRANET_REGRESSION_DIR) + "/packings/dlo_100_frictional.h5").packing;
}

/// Made by each test (Tpetra objects must go before Kokkos is finalized: no static ones).
System stored_frictional() { return system_of(stored_cell()); }

long n_dofs(const System& s) { return static_cast<long>(s.elastic.dofs.n_dofs()); }

/// The backbone neighbours of each node.
std::vector<std::set<std::size_t>> neighbours(const System& s) {
  std::vector<std::set<std::size_t>> out(s.elastic.dofs.n_nodes());
  for (std::size_t b : s.network.backbone) {
    const auto& c = s.network.contacts[b];
    const long long i = s.elastic.dofs.node_of_grain[c.i], j = s.elastic.dofs.node_of_grain[c.j];
    out[static_cast<std::size_t>(i)].insert(static_cast<std::size_t>(j));
    out[static_cast<std::size_t>(j)].insert(static_cast<std::size_t>(i));
  }
  return out;
}

/// The rank owning each node, on every rank.
std::vector<int> owners(const System& s) {
  const auto map = s.elastic.map;
  tpetra::MultiVector rank(map, 1);
  rank.putScalar(static_cast<double>(map->getComm()->getRank()));
  const MatrixXd all = testing::to_dense(rank, n_dofs(s));
  std::vector<int> out(s.elastic.dofs.n_nodes());
  for (std::size_t n = 0; n < out.size(); ++n) out[n] = static_cast<int>(all(static_cast<long>(6 * n), 0));
  return out;
}

/// sum_j |A_ij| |x_j| for the 6 rows of `node`: the size of the terms whose sum is row i of A x,
/// against which round-off is measured.
double row_scale(const MatrixXd& a, const VectorXd& x, std::size_t node) {
  return (a.middleRows(static_cast<long>(6 * node), 6).cwiseAbs() * x.cwiseAbs()).maxCoeff();
}

TEST(MultigridModes, TheStoredPackingHasRattlersAndTwoCoordinatedGrains) {
  const System s = stored_frictional();
  EXPECT_GT(s.rattlers, 0u);
  EXPECT_GT(s.elastic.n_two_coordinated, 0u);
  EXPECT_GT(s.packing.material.friction, 0.0);
}

TEST(MultigridModes, TheRemovedDirectionsAreExactlyTheStructuralZeroModes) {
  const System s = stored_frictional();
  const StructuralReduction reduction(s.packing, s.network, s.elastic);
  // One spin per two-coordinated grain at least (more if some grain has other local modes).
  EXPECT_GE(reduction.removed_modes(), s.elastic.n_two_coordinated);
  // Each removed direction Q e_c, as a vector on K~'s map: K~ Q e_c = 0 to round-off.
  const auto n_removed = static_cast<std::size_t>(reduction.removed_modes());
  tpetra::MultiVector directions(s.elastic.map, n_removed);
  {
    auto view = directions.getLocalViewHost(Tpetra::Access::OverwriteAll);
    const network::NodeRange owned = s.elastic.layout.owned_nodes();
    std::size_t column = 0;
    for (std::size_t node = 0; node < s.elastic.dofs.n_nodes(); ++node)
      for (int c = 0; c < 6; ++c) {
        if (!reduction.is_removed(node, c)) continue;
        if (owned.contains(node)) view(6 * (node - owned.begin) + c, column) = 1.0;
        ++column;
      }
    ASSERT_EQ(column, n_removed);
  }
  reduction.from_reduced(directions);
  const MatrixXd k = testing::to_dense(*s.elastic.k_tilde, n_dofs(s), n_dofs(s));
  const MatrixXd v = testing::to_dense(directions, n_dofs(s));
  const MatrixXd kv = k * v;
  for (long j = 0; j < v.cols(); ++j) {
    EXPECT_NEAR(v.col(j).norm(), 1.0, 1e-12);  // Q is orthogonal
    EXPECT_LT(kv.col(j).cwiseAbs().maxCoeff(), 1e-12 * k.cwiseAbs().maxCoeff()) << "removed direction " << j;
  }
  // The reduced K~' has exactly n_removed zero eigenvalues fewer than K~. In the scaled
  // unknowns (u, R theta), where K~'s entries share their size, the zero modes are 1e-13 of the
  // largest eigenvalue or less and the rest above 1e-8.
  const auto reduced = reduction.reduce(*s.elastic.k_tilde);
  const MatrixXd kr = testing::to_dense(*reduced, n_dofs(s), n_dofs(s));
  VectorXd scale = VectorXd::Ones(n_dofs(s));
  for (std::size_t node = 0; node < s.elastic.dofs.n_nodes(); ++node)
    for (int c = 3; c < 6; ++c)
      scale(static_cast<long>(6 * node + c)) = 0.5 * s.packing.diameter[s.elastic.dofs.grain_of_node[node]];
  const auto zeros = [&](const MatrixXd& a) {
    const MatrixXd scaled = scale.asDiagonal() * a * scale.asDiagonal();
    const VectorXd lambda = Eigen::SelfAdjointEigenSolver<MatrixXd>(0.5 * (scaled + scaled.transpose())).eigenvalues();
    const double top = lambda.cwiseAbs().maxCoeff();
    long below = 0;
    for (long i = 0; i < lambda.size(); ++i) {
      EXPECT_TRUE(std::abs(lambda(i)) < 1e-13 * top || lambda(i) > 1e-8 * top) << "eigenvalue " << lambda(i) / top;
      below += std::abs(lambda(i)) < 1e-13 * top;
    }
    return below;
  };
  EXPECT_EQ(zeros(k) - zeros(kr), static_cast<long>(n_removed));
}

/// |A|: A with every entry replaced by its absolute value (same graph, same maps).
Teuchos::RCP<tpetra::CrsMatrix> absolute(const tpetra::CrsMatrix& a) {
  auto out = Teuchos::rcp(new tpetra::CrsMatrix(a.getCrsGraph()));
  for (std::size_t r = 0; r < a.getNodeNumRows(); ++r) {
    tpetra::CrsMatrix::local_inds_host_view_type indices;
    tpetra::CrsMatrix::values_host_view_type values;
    a.getLocalRowView(static_cast<int>(r), indices, values);
    std::vector<int> columns(indices.extent(0));
    std::vector<double> magnitudes(indices.extent(0));
    for (std::size_t k = 0; k < columns.size(); ++k) columns[k] = indices(k), magnitudes[k] = std::abs(values(k));
    out->replaceLocalValues(static_cast<int>(r), Teuchos::ArrayView<const int>(columns),
                            Teuchos::ArrayView<const double>(magnitudes));
  }
  out->fillComplete(a.getDomainMap(), a.getRangeMap());
  return out;
}

TEST(MultigridModes, NearNullVectorsAreRigidOnFloatingClusters) {
  // The stored cell repeated 3 x 3 x 3 (2565 backbone grains): large enough for each rank's
  // cluster to have an inside away from where the rotations' coordinates are cut.
  const System s = system_of(replicate(stored_cell(), {3, 3, 3}));
  const StructuralReduction reduction(s.packing, s.network, s.elastic);
  const auto reduced = reduction.reduce(*s.elastic.k_tilde);
  RigidBodyModes modes = rigid_body_modes(s.packing, s.elastic);
  reduction.to_reduced(*modes.null_space);
  const MatrixXd xyz = testing::to_dense(*modes.coordinates, static_cast<long>(s.elastic.dofs.n_nodes()));
  const std::vector<std::set<std::size_t>> near = neighbours(s);
  const std::vector<int> owner = owners(s);
  const std::size_t n_nodes = s.elastic.dofs.n_nodes();
  const int n_ranks = s.elastic.map->getComm()->getSize();
  const std::size_t grounded = s.elastic.dofs.grounded_node;
  // One floating cluster per rank: the grains of that rank (whose vectors share one centre)
  // more than a diameter away from where its rotations' coordinates are cut, i.e. from the
  // ends of the range they span in each direction (a rotation field is not periodic: granet
  // cuts it half a cell from each rank's centre). Its inside: the grains whose contacts all stay
  // in it (the grounded grain and its neighbours excepted: its translations are fixed). Each
  // rank's rotations have their own centre, which is all MueLu needs: its aggregates do not
  // cross ranks.
  const double margin = *std::max_element(s.packing.diameter.begin(), s.packing.diameter.end());
  std::vector<bool> in_cluster(n_nodes, false), inside(n_nodes, false);
  std::size_t n_inside = 0;
  for (int rank = 0; rank < n_ranks; ++rank) {
    Eigen::Vector3d low = Eigen::Vector3d::Constant(1e300), high = -low;
    for (std::size_t n = 0; n < n_nodes; ++n)
      if (owner[n] == rank) low = low.cwiseMin(xyz.row(static_cast<long>(n)).transpose()), high = high.cwiseMax(xyz.row(static_cast<long>(n)).transpose());
    for (std::size_t n = 0; n < n_nodes; ++n) {
      const Eigen::Vector3d x = xyz.row(static_cast<long>(n)).transpose();
      if (owner[n] == rank)
        in_cluster[n] = (x - low).minCoeff() > margin && (high - x).minCoeff() > margin;
    }
  }
  for (std::size_t n = 0; n < n_nodes; ++n) {
    inside[n] = in_cluster[n] && n != grounded && !near[grounded].count(n) &&
                std::all_of(near[n].begin(), near[n].end(), [&](std::size_t m) { return in_cluster[m] && owner[m] == owner[n]; });
    n_inside += inside[n];
  }
  // The near-null vectors restricted to the clusters, K~' applied, and the size of the terms
  // of each row (|K~'| |z_C|) for round-off.
  tpetra::MultiVector restricted(*modes.null_space, Teuchos::Copy);
  {
    auto view = restricted.getLocalViewHost(Tpetra::Access::ReadWrite);
    const network::NodeRange owned = s.elastic.layout.owned_nodes();
    for (std::size_t n = owned.begin; n < owned.end; ++n)
      if (!in_cluster[n])
        for (std::size_t c = 0; c < 6; ++c)
          for (std::size_t k = 0; k < 6; ++k) view(6 * (n - owned.begin) + c, k) = 0.0;
  }
  tpetra::MultiVector force(s.elastic.map, 6), terms(s.elastic.map, 6), magnitude(s.elastic.map, 6);
  reduced->apply(restricted, force);
  magnitude.abs(restricted);
  absolute(*reduced)->apply(magnitude, terms);
  const MatrixXd f = testing::to_dense(force, n_dofs(s));
  const MatrixXd t = testing::to_dense(terms, n_dofs(s));
  // A rotation is rigid up to the overlaps: the lever arms of G are the radii (seed eq. A6),
  // so the contact point seen from the two grains differs by h n, and a rigid rotation moves
  // the grains at a contact by at most h relative to each other. The force on a grain is then
  // at most the sum over its contacts of max(K_N, K_T) h, each lever arm being below 1 m.
  std::vector<double> overlap_force(n_nodes, 0.0);
  const auto stiffness = network::backbone_stiffnesses(s.packing, s.network, {});
  for (std::size_t b = 0; b < s.network.backbone.size(); ++b) {
    const network::Contact& c = s.network.contacts[s.network.backbone[b]];
    const double term = std::max(stiffness[b].normal, stiffness[b].tangential) * c.overlap;
    overlap_force[static_cast<std::size_t>(s.elastic.dofs.node_of_grain[c.i])] += term;
    overlap_force[static_cast<std::size_t>(s.elastic.dofs.node_of_grain[c.j])] += term;
  }
  for (int column = 0; column < 6; ++column) {
    double border = 0.0;  // the largest relative force on a grain of a cluster's border
    for (std::size_t n = 0; n < n_nodes; ++n) {
      if (!in_cluster[n]) continue;
      const double size = t.block(static_cast<long>(6 * n), column, 6, 1).maxCoeff();
      const double value = f.block(static_cast<long>(6 * n), column, 6, 1).cwiseAbs().maxCoeff();
      // Translations are exact; rotations are allowed the overlaps' force, which is itself
      // small against the terms of the row (else the check would say little).
      const double allowed = 1e-12 * size + (column < 3 ? 0.0 : overlap_force[n]);
      if (inside[n]) {
        EXPECT_LE(value, allowed) << "vector " << column << ", node " << n << " inside its cluster";
        EXPECT_LT(allowed, 1e-3 * size) << "vector " << column << ", node " << n;
      } else if (!near[n].empty() && n != grounded) {
        border = std::max(border, value / size);
      }
    }
    // Held at its border: the clusters' motion strains the contacts to the rest.
    EXPECT_GT(border, 1e-2) << "vector " << column;
  }
  EXPECT_GE(n_inside, 30u) << n_inside << " of " << n_nodes << " grains inside the clusters";
}

TEST(MultigridModes, TranslationsAreZeroModesAwayFromTheGroundedGrain) {
  const System s = stored_frictional();
  const StructuralReduction reduction(s.packing, s.network, s.elastic);
  const auto reduced = reduction.reduce(*s.elastic.k_tilde);
  RigidBodyModes modes = rigid_body_modes(s.packing, s.elastic);
  reduction.to_reduced(*modes.null_space);
  const MatrixXd k = testing::to_dense(*reduced, n_dofs(s), n_dofs(s));
  const MatrixXd z = testing::to_dense(*modes.null_space, n_dofs(s));
  const std::size_t grounded = s.elastic.dofs.grounded_node;
  const std::set<std::size_t> held = neighbours(s)[grounded];
  for (int column = 0; column < 3; ++column) {
    const VectorXd y = k * z.col(column);
    for (std::size_t n = 0; n < s.elastic.dofs.n_nodes(); ++n) {
      if (n == grounded || held.count(n)) continue;
      EXPECT_LE(y.segment(static_cast<long>(6 * n), 6).cwiseAbs().maxCoeff(), 1e-12 * row_scale(k, z.col(column), n))
          << "translation " << column << ", node " << n;
    }
  }
}

/// D and D^-1 = L^T of a scaling, as dense matrices, from its vector maps applied to e_k.
std::pair<MatrixXd, MatrixXd> dense_scaling(const System& s, const BlockScaling& scaling) {
  tpetra::MultiVector unit(s.elastic.map, static_cast<std::size_t>(n_dofs(s)));
  unit.putScalar(0.0);
  {
    auto view = unit.getLocalViewHost(Tpetra::Access::ReadWrite);
    const auto first = 6 * s.elastic.layout.owned_nodes().begin;
    for (std::size_t r = 0; r < view.extent(0); ++r) view(r, first + r) = 1.0;
  }
  tpetra::MultiVector inverse_unit(unit, Teuchos::Copy);
  scaling.from_scaled(unit);
  scaling.to_scaled_solution(inverse_unit);
  return {testing::to_dense(unit, n_dofs(s)), testing::to_dense(inverse_unit, n_dofs(s))};
}

/// The scaled matrix is the same system as `original`: for y of every size,
/// D^T (K (D y)) = K'' y, and D^-1 (D y) = y, entry by entry to their round-off. Two evaluations
/// of one product differ by the rounding of each (Higham, Accuracy and Stability, ch. 3 and 8):
/// the sums of the products, within c eps |D|^T |K| |D| |y|, and the scaled matrix's explicit D
/// against the vector maps' triangular solves with L^T, within c eps |D|^T |L| |L^T| |D| |y|;
/// c = 64 covers the longest sums (6 (1 + z) terms a row, z below 10). D is large where a
/// grain's block is nearly singular and the sums cancel, so the bound is entry by entry, not
/// against the size of K''.
void expect_same_system(const System& s, const tpetra::CrsMatrix& original, const BlockScaling& scaling,
                        const tpetra::CrsMatrix& scaled) {
  const MatrixXd k = testing::to_dense(original, n_dofs(s), n_dofs(s));
  const MatrixXd ks = testing::to_dense(scaled, n_dofs(s), n_dofs(s));
  const auto [d, l_transpose] = dense_scaling(s, scaling);
  const double c = 64.0 * std::numeric_limits<double>::epsilon();
  const MatrixXd bound =
      c * (d.cwiseAbs().transpose() * (k.cwiseAbs() + l_transpose.cwiseAbs().transpose() * l_transpose.cwiseAbs()) * d.cwiseAbs());
  tpetra::MultiVector y(s.elastic.map, 3);
  y.randomize();
  tpetra::MultiVector x(y, Teuchos::Copy), force(s.elastic.map, 3);
  scaling.from_scaled(x);          // x = D y
  original.apply(x, force);        // K x
  scaling.to_scaled_rhs(force);    // D^T K x
  const MatrixXd yd = testing::to_dense(y, n_dofs(s));
  const MatrixXd difference = testing::to_dense(force, n_dofs(s)) - ks * yd;
  const MatrixXd allowed = bound * yd.cwiseAbs();
  for (long j = 0; j < 3; ++j)
    for (long r = 0; r < n_dofs(s); ++r) EXPECT_LE(std::abs(difference(r, j)), allowed(r, j)) << "column " << j << ", row " << r;
  scaling.to_scaled_solution(x);  // D^-1 D y = L^T (L^-T y)
  const MatrixXd back = testing::to_dense(x, n_dofs(s)) - yd;
  const MatrixXd back_allowed = c * l_transpose.cwiseAbs() * d.cwiseAbs() * yd.cwiseAbs();
  for (long j = 0; j < 3; ++j)
    for (long r = 0; r < n_dofs(s); ++r) EXPECT_LE(std::abs(back(r, j)), back_allowed(r, j)) << "column " << j << ", row " << r;
}

TEST(MultigridModes, BlockScalingGivesUnitDiagonalBlocksAndTheSameSystem) {
  const System s = stored_frictional();
  const StructuralReduction reduction(s.packing, s.network, s.elastic);
  const auto reduced = reduction.reduce(*s.elastic.k_tilde);
  auto scaled = Teuchos::rcp(new tpetra::CrsMatrix(*reduced, Teuchos::Copy));
  const BlockScaling scaling(*scaled);
  EXPECT_EQ(scaling.indefinite_blocks(), 0u) << "the reduction leaves every diagonal block positive definite";
  scaling.scale(*scaled);
  const MatrixXd ks = testing::to_dense(*scaled, n_dofs(s), n_dofs(s));
  const MatrixXd kr = testing::to_dense(*reduced, n_dofs(s), n_dofs(s));
  // Unit diagonal blocks and symmetric, to the round-off of a Cholesky factor: eps times the
  // condition number of the grain's block once equilibrated (van der Sluis: the factor does not
  // see a diagonal scaling), here up to about 1e6 for grains held by a few nearly aligned
  // contacts.
  const double eps = std::numeric_limits<double>::epsilon();
  const auto n_nodes = static_cast<long>(s.elastic.dofs.n_nodes());
  std::vector<double> tolerance(static_cast<std::size_t>(n_nodes));
  for (long n = 0; n < n_nodes; ++n) {
    const MatrixXd block = kr.block(6 * n, 6 * n, 6, 6);
    const VectorXd equilibrate = block.diagonal().cwiseSqrt().cwiseInverse();
    const VectorXd lambda = Eigen::SelfAdjointEigenSolver<MatrixXd>(equilibrate.asDiagonal() * block * equilibrate.asDiagonal()).eigenvalues();
    tolerance[static_cast<std::size_t>(n)] = 64.0 * eps * lambda.maxCoeff() / lambda.minCoeff();
    EXPECT_LE((ks.block(6 * n, 6 * n, 6, 6) - MatrixXd::Identity(6, 6)).cwiseAbs().maxCoeff(), tolerance[static_cast<std::size_t>(n)])
        << "node " << n;
  }
  for (long i = 0; i < n_nodes; ++i)
    for (long j = 0; j < n_nodes; ++j) {
      const MatrixXd b_ij = ks.block(6 * i, 6 * j, 6, 6), b_ji = ks.block(6 * j, 6 * i, 6, 6);
      const double size = std::max(1.0, b_ij.cwiseAbs().maxCoeff());
      ASSERT_LE((b_ij - b_ji.transpose()).cwiseAbs().maxCoeff(),
                (tolerance[static_cast<std::size_t>(i)] + tolerance[static_cast<std::size_t>(j)]) * size)
          << "blocks " << i << ", " << j;
    }
  EXPECT_LT(*std::max_element(tolerance.begin(), tolerance.end()), 1e-6) << "the check is not empty";
  expect_same_system(s, *reduced, scaling, *scaled);
}

TEST(MultigridModes, BlocksWithAZeroModeAreScaledByTheirDiagonalAndStayConsistent) {
  // K~ itself, before the structural reduction: every two-coordinated grain's block is singular
  // (its spin about the chord), so it gets the diagonal fallback.
  const System s = stored_frictional();
  auto scaled = Teuchos::rcp(new tpetra::CrsMatrix(*s.elastic.k_tilde, Teuchos::Copy));
  const BlockScaling scaling(*scaled);
  long long mine = static_cast<long long>(scaling.indefinite_blocks()), all = 0;
  Teuchos::reduceAll<int, long long>(*s.elastic.map->getComm(), Teuchos::REDUCE_SUM, mine, Teuchos::outArg(all));
  EXPECT_GE(all, static_cast<long long>(s.elastic.n_two_coordinated));
  scaling.scale(*scaled);
  expect_same_system(s, *s.elastic.k_tilde, scaling, *scaled);
}

}  // namespace
}  // namespace granet::solvers::detail
