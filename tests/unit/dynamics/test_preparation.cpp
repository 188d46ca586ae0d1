// The preparation protocols on small samples: each lands in the seed's qualitative class, and
// the oedometric path keeps its lateral strains exactly zero with every state in equilibrium.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <map>
#include <tuple>

#include "granet/core/grain_inertia.hpp"
#include "granet/core/hertz_mindlin.hpp"
#include "granet/dynamics/compression.hpp"
#include "granet/dynamics/preparation.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/state_summary.hpp"

namespace granet::dynamics {
namespace {

struct Made {
  PreparationResult result;
  network::StateSummary summary;
};

/// A small, fast assembly.
PreparationOptions small(const std::string& state, std::size_t n, std::uint64_t seed, double inertia) {
  PreparationOptions o;
  o.state = state;
  o.n = n;
  o.seed = seed;
  o.inertia = inertia;
  return o;
}

Made prepare_and_summarise(const PreparationOptions& o) {
  Made m;
  m.result = prepare(o);
  const network::ContactNetwork net = network::build_contact_network(m.result.state.packing);
  m.summary = network::summarize(m.result.state.packing, net);
  return m;
}

/// 150 grains at a fast assembly (inertia number 1e-2): seconds per protocol.
const Made& made(const std::string& state) {
  static std::map<std::string, Made> cache;
  auto found = cache.find(state);
  if (found != cache.end()) return found->second;
  return cache.emplace(state, prepare_and_summarise(small(state, 150, 3, 1e-2))).first->second;
}

/// The checks of one family (isotropic "i" or oedometric "o"); ctest runs the two families in
/// parallel processes.
void check_family(const std::string& s) {
  for (const char* base : {"DH", "DL", "LL"}) {
    const std::string name = base + s;
    const Made& m = made(name);
    EXPECT_TRUE(m.result.converged) << name;
    EXPECT_EQ(m.result.state.run_texts.at("equilibrium"), "met") << name;
    EXPECT_NEAR(m.summary.stress(0, 0) / 1e4, 1.0, 1e-3) << name;
    EXPECT_LT(m.summary.force_imbalance, 1e-4) << name;
    EXPECT_EQ(m.result.state.packing.material.friction, 0.3) << name << ": friction restored";
  }
  const auto& dh = made("DH" + s).summary;
  const auto& dl = made("DL" + s).summary;
  const auto& ll = made("LL" + s).summary;
  // Dense above loose.
  EXPECT_GT(dh.solid_fraction, ll.solid_fraction + 0.02) << s;
  EXPECT_GT(dl.solid_fraction, ll.solid_fraction + 0.02) << s;
  EXPECT_GT(dh.solid_fraction, 0.62) << s;
  // High coordination above low: z* near 6 for DH, well below for DL and LL.
  EXPECT_GT(dh.backbone_coordination, 5.8) << s;
  EXPECT_LT(dl.backbone_coordination, dh.backbone_coordination - 0.5) << s;
  EXPECT_LT(ll.backbone_coordination, dh.backbone_coordination - 0.5) << s;
}

TEST(PreparationIsotropic, EquilibriumUnderTenKilopascalsInTheSeedsClasses) {
  check_family("i");
  // Isotropic assemblies are isotropic in stress.
  for (const char* name : {"DHi", "DLi", "LLi"}) EXPECT_NEAR(made(name).summary.k0, 1.0, 1e-3) << name;
}

TEST(PreparationOedometric, EquilibriumUnderTenKilopascalsInTheSeedsClasses) {
  check_family("o");
  // Oedometric assemblies with friction carry less lateral stress, and have more contacts
  // along the compression axis.
  EXPECT_LT(made("DLo").summary.k0, 0.95);
  EXPECT_LT(made("LLo").summary.k0, 0.95);
  EXPECT_GT(made("LLo").summary.c2, 0.0);
}

TEST(PreparationOedometric, DloIsStronglyAnisotropicAsTheSeeds) {
  // The seed's DLo: K0 = 0.51, c2 ~ 0.08 (issue 16). Dilated along every axis and recompressed
  // oedometrically, 150 grains at I = 1e-2 gave K0 0.49-0.54 and c2 0.096-0.116 over seeds 1-4
  // with the first stage minimised (the default; 0.66-0.82 and 0.008-0.051 with the former axial
  // dilation), Phi 0.624-0.634 and z* 4.44-4.65; with the damped dynamics' first stage K0
  // 0.44-0.58, c2 0.080-0.114 (0.79-0.88, 0.016-0.030 axial), Phi 0.627-0.633, z* 4.55-4.60:
  // bounds with room for either spread.
  const network::StateSummary& dlo = made("DLo").summary;
  EXPECT_LT(dlo.k0, 0.7);
  EXPECT_GT(dlo.c2, 0.03);
  EXPECT_GT(dlo.solid_fraction, 0.62);
  EXPECT_LT(dlo.backbone_coordination, 5.0);
  PreparationOptions axial = small("DLo", 150, 3, 1e-2);
  axial.axial_dilation = true;
  const network::StateSummary former = prepare_and_summarise(axial).summary;
  EXPECT_GT(former.k0, dlo.k0 + 0.15) << "the axial dilation's DLo is nearly isotropic in stress";
  EXPECT_LT(former.c2, dlo.c2);
}

TEST(PreparationIsotropic, MinimisedDhMeetsTheCriteriaAtTheDensityOfTheDynamicsOne) {
  // DHi with its frictionless stage minimised by FIRE from the gas on (jammed under the
  // overpressure, then relieved; the default), against the same gas compressed and settled by
  // the damped dynamics (--damped-dynamics): equilibrium met, as dense (at 150 grains samples
  // differ by ~0.01; measured 0.6330 against 0.6352), and in fewer steps.
  const Made& m = made("DHi");
  PreparationOptions o = small("DHi", 150, 3, 1e-2);  // made("DHi")'s options
  o.minimise = false;
  const Made by_dynamics = prepare_and_summarise(o);
  EXPECT_TRUE(m.result.converged);
  EXPECT_EQ(m.result.state.run_texts.at("equilibrium"), "met");
  EXPECT_GT(m.result.state.run_numbers.at("minimisation_steps"), 0.0);
  const network::StateSummary& minimised = m.summary;
  const network::StateSummary& dynamic = by_dynamics.summary;
  EXPECT_NEAR(minimised.stress(0, 0) / 1e4, 1.0, 1e-3);
  EXPECT_LT(minimised.force_imbalance, 1e-4);
  EXPECT_NEAR(minimised.solid_fraction, dynamic.solid_fraction, 0.005);
  EXPECT_GT(minimised.backbone_coordination, 5.8);
  EXPECT_LT(m.result.stages.front().steps, by_dynamics.result.stages.front().steps)
      << "the frictionless stage: minimised " << m.result.stages.front().steps << " steps, dynamics "
      << by_dynamics.result.stages.front().steps;
  std::printf("DHi 150 grains: minimised phi %.4f z* %.3f, dynamics phi %.4f z* %.3f\n", minimised.solid_fraction,
              minimised.backbone_coordination, dynamic.solid_fraction, dynamic.backbone_coordination);
}

TEST(PreparationIsotropic, MinimisedDlRecompressesWithFrictionAtTheTargetWithoutFire) {
  // DL's first stage minimised (FIRE under the overpressure, then sigma1), then dilated,
  // agitated and recompressed with friction by the dynamics: the second stage runs at the
  // protocol's target with FIRE off, and lands in DL's class (z* well below DH's 6).
  const Made& m = made("DLi");  // minimised: the default
  EXPECT_TRUE(m.result.converged);
  EXPECT_EQ(m.result.state.run_texts.at("equilibrium"), "met");
  EXPECT_EQ(m.result.state.run_numbers.at("control_stress_1"), 1e4);
  EXPECT_EQ(m.result.state.run_numbers.count("fire_active"), 0u) << "FIRE was left on";
  EXPECT_GT(m.result.state.run_numbers.at("minimisation_steps"), 0.0);
  EXPECT_EQ(m.result.state.packing.material.friction, 0.3);
  EXPECT_NEAR(m.summary.stress(0, 0) / 1e4, 1.0, 1e-3);
  EXPECT_LT(m.summary.backbone_coordination, made("DHi").summary.backbone_coordination - 0.5);
  std::printf("DLi 150 grains, minimised first stage: phi %.4f z* %.3f\n", m.summary.solid_fraction,
              m.summary.backbone_coordination);
}

TEST(PreparationIsotropic, TinyGasesMinimiseWithoutBlowingUp) {
  // FIRE blew up on these gases ("a grain moved more than its radius in one step"): the first
  // under the overpressure, the cell's share of the power hiding the grains' uphill steps; the
  // second as well, its cell moving at the fast assembly's rate cap. Each step now moves no grain
  // by more than a tenth of the smallest radius, and the cell at FIRE's own step.
  for (const auto& [n, seed, inertia] : {std::tuple<std::size_t, std::uint64_t, double>{30, 2, 1e-3}, {20, 4, 3e-2}}) {
    const PreparationResult r = prepare(small("DHi", n, seed, inertia));
    EXPECT_TRUE(r.converged) << n << " grains, seed " << seed;
  }
}

TEST(Preparation, SameSeedSameState) {
  const PreparationOptions o = small("LLi", 100, 9, 3e-2);
  const Packing a = prepare(o).state.packing, b = prepare(o).state.packing;
  ASSERT_EQ(a.n_grains(), b.n_grains());
  for (std::size_t k = 0; k < a.n_grains(); ++k)
    for (int d = 0; d < 3; ++d) ASSERT_EQ(a.position[k][d], b.position[k][d]);
}

TEST(OedometricPath, LateralStrainsStayZeroAndEveryStateIsInEquilibrium) {
  const Packing start = made("DHi").result.state.packing;
  CompressionOptions o;
  o.levels = {1e4, 3e4, 1e5};
  o.unload = true;
  const std::vector<PathState> path = oedometric_path(start, o);
  ASSERT_EQ(path.size(), 5u);
  for (const PathState& s : path) {
    EXPECT_TRUE(s.converged) << s.state.label;
    EXPECT_EQ(s.state.strain(1, 1), 0.0) << s.state.label;
    EXPECT_EQ(s.state.strain(2, 2), 0.0) << s.state.label;
    const network::ContactNetwork net = network::build_contact_network(s.state.packing);
    const network::StateSummary summary = network::summarize(s.state.packing, net);
    // The shear stresses are relaxed too (docs/dynamics.md): the cell tilts, which changes its
    // lateral lengths at second order in the tilt only.
    const Eigen::Matrix3d& h = s.state.packing.cell.h();
    const double tilt = (h - Eigen::Matrix3d(h.diagonal().asDiagonal())).cwiseAbs().maxCoeff() / h(1, 1);
    EXPECT_LE(std::abs(h(1, 1) / start.cell.h()(1, 1) - 1.0), 2.0 * tilt * tilt) << s.state.label;
    EXPECT_LE(std::abs(h(2, 2) / start.cell.h()(2, 2) - 1.0), 2.0 * tilt * tilt) << s.state.label;
    EXPECT_LT(std::abs(summary.stress(0, 1)) + std::abs(summary.stress(1, 2)) + std::abs(summary.stress(0, 2)),
              3e-4 * s.sigma1)
        << s.state.label;
    EXPECT_NEAR(summary.stress(0, 0) / s.sigma1, 1.0, 1e-3) << s.state.label;
  }
  EXPECT_GT(path[2].state.strain(0, 0), path[1].state.strain(0, 0)) << "loading compresses";
  // K0 at the top of this decade of loading (0.518 measured from the minimised DHi at the time
  // step of 0.2, 0.517 at 0.1, 0.473 from the damped dynamics' of before 24 December 2026): the bounds the K0 study supports
  // (docs/preparation.md, issue 16). Every DEM setting gave 0.47-0.51 at 0.1 MPa on a 1000-grain
  // DHi; the lateral stress is held by friction near the active limit (1 - sin phi)/(1 + sin phi)
  // ~ 0.41 (0.40-0.42 for every state at 31.2 MPa), and no setting reached the seed's 0.6
  // (its range at 31.2 MPa), so the seed's bound K0 > 0.55 is not granet's.
  const network::ContactNetwork top = network::build_contact_network(path[2].state.packing);
  const double k0_top = network::summarize(path[2].state.packing, top).k0;
  std::printf("oedometric path of the 150-grain DHi: K0 %.3f at the top\n", k0_top);
  EXPECT_GT(k0_top, 0.40);
  EXPECT_LT(k0_top, 0.60);
  // The seed's DHi trend: lateral stress locked in after unloading, K0 > 1.
  const network::ContactNetwork last = network::build_contact_network(path.back().state.packing);
  EXPECT_GT(network::summarize(path.back().state.packing, last).k0, 1.1);
}

TEST(OedometricPath, EveryLevelRefreshesTheTimeStep) {
  // The step follows the stiffest contact at rebuilds, and a path's levels stiffen the contacts
  // without one (K_N ~ h^(1/2)): a step left from a lower level ran a 1000-grain DHi unstable
  // at 1.25 MPa (docs/dynamics.md, "Integration"). Each level starts with a fresh step and
  // the relaxation refreshes it at every check, so at each level's end the step is the
  // fraction of the stiffest contact's sqrt(m*/K_N) (measured: 1.0000 of it at the six levels
  // ends). Refreshed at the levels' starts only, the step exceeded it by each level's own
  // stiffening, 1.06, 1.12, 1.13, 1.13, 1.12 at the five above 10 kPa; not refreshed, the step
  // of 10 kPa stayed and was 1.06, 1.19, 1.34, 1.52, 1.70 times too long (at 0.2: 0.34 of
  // sqrt(m*/K_N), about the estimated stability limit of docs/dynamics.md).
  const Packing& dhi = made("DHi").result.state.packing;
  CompressionOptions o;
  o.levels = {1e4, 2e4, 4e4, 8e4, 1.6e5, 3.2e5};
  const std::vector<PathState> path = oedometric_path(dhi, o);
  ASSERT_EQ(path.size(), o.levels.size());
  const HertzMindlinLaw law(dhi.material);
  for (const PathState& s : path) {
    const Packing& p = s.state.packing;
    const network::ContactNetwork net = network::build_contact_network(p);
    double smallest = std::numeric_limits<double>::infinity();
    for (const network::Contact& c : net.contacts) {
      const double mi = grain_mass(p.diameter[c.i], p.material.density), mj = grain_mass(p.diameter[c.j], p.material.density);
      smallest = std::min(smallest, std::sqrt(mi * mj / (mi + mj) / law.normal_stiffness(c.contact_diameter, c.overlap)));
    }
    const double step = s.state.run_numbers.at("time_step");
    const double fraction = o.parameters.time_step_fraction;
    EXPECT_GT(step, 0.99 * fraction * smallest) << s.state.label << ": shorter than the fraction asks";
    EXPECT_LT(step, 1.03 * fraction * smallest) << s.state.label << ": the step is " << step / smallest
                                                << " of the stiffest contact's sqrt(m*/K_N)";
  }
}

TEST(OedometricPath, TheFrictionSetsTheK0ItFallsTo) {
  // docs/preparation.md, "The friction coefficient, N, and the normal forces' share": on a
  // 1000-grain DHi, K0 at 31.2 MPa is 0.60, 0.42, 0.34 for mu = 0.1, 0.3, 0.5 of the path, while
  // every other DEM setting moved it by 0.02 at most: the lateral stress is held at a
  // frictional limit. The same decade of loading as above, from the same 150-grain DHi, at the
  // seed's mu and at a third of it.
  const Packing& dhi = made("DHi").result.state.packing;
  CompressionOptions o;
  o.levels = {1e4, 3e4, 1e5};
  const auto k0_at_top = [&](double friction) {
    Packing start = dhi;
    start.material.friction = friction;
    const std::vector<PathState> path = oedometric_path(start, o);
    EXPECT_TRUE(path.back().converged) << "mu " << friction;
    const Packing& top = path.back().state.packing;
    const network::StateSummary s = network::summarize(top, network::build_contact_network(top));
    std::printf("mu %.1f: K0 %.3f, of the normal forces %.3f at the top\n", friction, s.k0, s.k0_normal_forces);
    return s;
  };
  const network::StateSummary seed = k0_at_top(0.3), low = k0_at_top(0.1);
  // Measured: 0.704 against 0.518 (the normal forces' 0.719 and 0.590).
  EXPECT_GT(low.k0, seed.k0 + 0.1);
  // Friction carries part of the deviator: the whole stress is more anisotropic than its normal
  // forces' share.
  EXPECT_LT(seed.k0, seed.k0_normal_forces);
}

}  // namespace
}  // namespace granet::dynamics
