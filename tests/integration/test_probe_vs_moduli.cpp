// The DEM probe and the stiffness-matrix method measure the same moduli on an equilibrated
// packing: the network's C (seed eq. 10) against the stress increments of +-epsilon strains.
#include <gtest/gtest.h>

#include <mpi.h>

#include "granet/dynamics/probe.hpp"
#include "granet/dynamics/relaxation.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/solvers/moduli.hpp"
#include "lattice_factory.hpp"

namespace granet {
namespace {

/// A small packing (108 grains) relaxed with friction to equilibrium under 100 kPa, where
/// overlaps are about 1.2e-4 D. `spread` and `jitter` (relative to D) set how many contacts are
/// weak: with both well below the overlaps every contact is well defined.
Packing equilibrated_packing(double spread, double jitter, double friction) {
  Packing start = testing::perturbed_fcc(3, 1e-3, 1.5e-4, spread, jitter, 5);
  start.material.friction = friction;
  dynamics::Engine engine(start, dynamics::EngineParameters{}, dynamics::CellControl::isotropic(1e5));
  dynamics::RelaxationOptions options;
  options.criteria.force = 1e-7;
  options.criteria.torque = 1e-7;
  options.max_steps = 2'000'000;
  const auto result = dynamics::relax(engine, options);
  EXPECT_TRUE(result.converged) << "force imbalance " << result.report.force_imbalance;
  return engine.packing();
}

double relative_difference(const Packing& packing, double amplitude) {
  const network::ContactNetwork net = network::build_contact_network(packing);
  const solvers::ModuliReport moduli = solvers::compute_moduli(MPI_COMM_SELF, packing, net, solvers::ModuliOptions{});
  dynamics::ProbeOptions options;
  options.amplitude = amplitude;
  const dynamics::ProbeResult probe = dynamics::probe_moduli(packing, options);
  EXPECT_TRUE(probe.converged);
  EXPECT_EQ(probe.sliding_contacts, 0u);
  const double scale = moduli.moduli.cwiseAbs().maxCoeff();
  return (probe.moduli - moduli.moduli).cwiseAbs().maxCoeff() / scale;
}

TEST(ProbeVersusModuli, AgreeToOnePerMilleOnWellDefinedContacts) {
  const Packing packing = equilibrated_packing(2e-5, 2e-5, 0.3);
  EXPECT_LT(relative_difference(packing, 1e-6), 1e-3);
}

// With polydispersity (+-0.1 %) far larger than the overlaps, many contacts are weak and a 1e-6
// strain opens or closes some of them: a non-linearity of the packing, not an error of either
// method. It fades as the amplitude shrinks (docs/dynamics.md lists the measured values). The
// packing is assembled without friction: stored tangential forces add a first-order difference
// of their own (the unloading rescale acts on one side of each probe only).
TEST(ProbeVersusModuli, AgreeOnWeakContactsOnceTheProbeIsSmallEnough) {
  const Packing packing = equilibrated_packing(1e-3, 5e-5, 0.0);
  const double at_small = relative_difference(packing, 1e-8);
  EXPECT_LT(at_small, 1e-3);
  EXPECT_GT(relative_difference(packing, 1e-6), at_small);
}

}  // namespace
}  // namespace granet
