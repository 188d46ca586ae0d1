// Checkpoints of the protocols: a preparation or an oedometric path resumed from a checkpoint
// ends bit for bit where the uninterrupted run ends, whichever stage or level the checkpoint
// fell in (before DL's agitation, whose random draws the checkpoint carries, or after it; in a
// level's approach or its stabilization), and a resume with other options is refused.
#include <gtest/gtest.h>

#include <filesystem>
#include <map>
#include <sstream>
#include <string>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/compression.hpp"
#include "granet/dynamics/preparation.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

void expect_same_state(const PackingState& a, const PackingState& b, const std::string& what) {
  ASSERT_EQ(a.step, b.step) << what;
  EXPECT_EQ(a.time, b.time) << what;
  const Packing &p = a.packing, &q = b.packing;
  ASSERT_EQ(p.n_grains(), q.n_grains()) << what;
  for (std::size_t k = 0; k < p.n_grains(); ++k)
    for (int d = 0; d < 3; ++d) {
      ASSERT_EQ(p.position[k][d], q.position[k][d]) << what << ": grain " << k;
      ASSERT_EQ(p.velocity[k][d], q.velocity[k][d]) << what << ": grain " << k;
      ASSERT_EQ(p.angular_velocity[k][d], q.angular_velocity[k][d]) << what << ": grain " << k;
    }
  EXPECT_EQ(p.cell.h(), q.cell.h()) << what;
  ASSERT_EQ(p.contacts.size(), q.contacts.size()) << what;
  for (std::size_t c = 0; c < p.contacts.size(); ++c) {
    EXPECT_EQ(p.contacts[c].normal_force, q.contacts[c].normal_force) << what;
    EXPECT_EQ(p.contacts[c].tangential_force, q.contacts[c].tangential_force) << what;
  }
  EXPECT_EQ(a.run_numbers, b.run_numbers) << what;
  EXPECT_EQ(a.run_integers, b.run_integers) << what;
  EXPECT_EQ(a.run_texts, b.run_texts) << what;
}

PreparationOptions small_dlo() {
  PreparationOptions o;
  o.state = "DLo";  // frictionless compression, then dilation, agitation and recompression
  o.n = 60;
  o.seed = 3;
  o.inertia = 3e-2;
  o.max_steps_per_stage = 200'000;
  o.parameters.skin_fraction = 0.005;  // frequent rebuilds, so that checkpoints fall in both stages
  o.minimise = false;  // the damped dynamics' phases (the minimised ones: below)
  return o;
}

/// Why a resume from `resume`'s checkpoint with options `o` was refused (InputError's message),
/// or "" if it ran.
std::string refusal(const PreparationOptions& o, const ProtocolCheckpoints& resume) {
  try {
    prepare(o, {}, resume);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ProtocolCheckpoints, PreparationResumedInEitherStageEndsBitwiseAsUninterrupted) {
  const std::string path = testing::scratch_path("prepare.checkpoint.h5");
  std::filesystem::remove(path);
  ProtocolCheckpoints checkpoints;
  checkpoints.schedule = {path, 200, 0.0};
  // Keep a copy of the first checkpoint written in each stage.
  std::map<std::string, std::string> copies;
  const PreparationResult whole = prepare(
      small_dlo(),
      [&](const std::string& stage, const Engine&, const EquilibriumReport&) {
        if (copies.count(stage) || !std::filesystem::exists(path)) return;
        const PackingState cp = read_granet_hdf5_state(path, -1);
        if (cp.run_numbers.at("prepare_cursor_stage") != (stage == "compress" ? 0.0 : 1.0)) return;
        copies[stage] = testing::scratch_path("prepare-" + stage + ".checkpoint.h5");
        std::filesystem::copy_file(path, copies[stage], std::filesystem::copy_options::overwrite_existing);
      },
      checkpoints);
  ASSERT_EQ(copies.size(), 2u) << "a checkpoint in each stage";
  for (const auto& [stage, copy] : copies) {
    ProtocolCheckpoints resume;
    resume.schedule = {copy, 200, 0.0};
    resume.resume = true;
    const PreparationResult resumed = prepare(small_dlo(), {}, resume);
    expect_same_state(whole.state, resumed.state, "resumed in stage " + stage);
    ASSERT_EQ(resumed.stages.size(), whole.stages.size());
    for (std::size_t k = 0; k < whole.stages.size(); ++k) {
      EXPECT_EQ(resumed.stages[k].steps, whole.stages[k].steps) << stage << ", stage " << k;
      EXPECT_EQ(resumed.stages[k].converged, whole.stages[k].converged) << stage << ", stage " << k;
    }
  }
  // Other options than those the checkpoint was written with: refused, naming the option.
  PreparationOptions other = small_dlo();
  other.agitation = 2.0;
  ProtocolCheckpoints resume;
  resume.schedule = {copies.begin()->second, 2000, 0.0};
  resume.resume = true;
  const std::string other_agitation = refusal(other, resume);
  EXPECT_NE(other_agitation.find("run/prepare_agitation"), std::string::npos)
      << (other_agitation.empty() ? "a resume with another agitation was accepted" : other_agitation);
  // A checkpoint of the damped dynamics resumed with today's default route (FIRE): refused,
  // saying which flag resumes it (the default changed on 24 December 2026).
  PreparationOptions by_fire = small_dlo();
  by_fire.minimise = true;
  const std::string other_route = refusal(by_fire, resume);
  EXPECT_NE(other_route.find("resume it with --damped-dynamics"), std::string::npos)
      << (other_route.empty() ? "a damped-dynamics checkpoint was resumed by FIRE" : other_route);
  // Another time step (its default changed on 24 December 2026, 0.1 to 0.2): refused, naming
  // the flag and the checkpoint's value.
  PreparationOptions other_step = small_dlo();
  other_step.parameters.time_step_fraction = 0.5 * small_dlo().parameters.time_step_fraction;
  const std::string other_dt = refusal(other_step, resume);
  std::ostringstream flag;
  flag << "(--dt-fraction " << small_dlo().parameters.time_step_fraction << ")";
  EXPECT_NE(other_dt.find("run/prepare_time_step_fraction"), std::string::npos) << other_dt;
  EXPECT_NE(other_dt.find(flag.str()), std::string::npos) << other_dt;
}

TEST(ProtocolCheckpoints, MinimisedPreparationResumedUnderOrAfterTheOverpressureEndsBitwise) {
  // --minimise: FIRE from the gas, jammed under the overpressure (cursor phase 1, the engine's
  // target raised), then relieved to the target (phase 2). A checkpoint of either phase
  // resumes to the uninterrupted state, FIRE's state and the raised target included.
  PreparationOptions o = small_dlo();
  o.state = "DHi";
  o.minimise = true;
  const std::string path = testing::scratch_path("prepare-minimised.checkpoint.h5");
  std::filesystem::remove(path);
  ProtocolCheckpoints checkpoints;
  checkpoints.schedule = {path, 200, 0.0};
  std::map<int, std::string> copies;  // by cursor phase, the first checkpoint of each
  const PreparationResult whole = prepare(
      o,
      [&](const std::string& stage, const Engine&, const EquilibriumReport&) {
        if (stage != "compress" || !std::filesystem::exists(path)) return;
        const PackingState cp = read_granet_hdf5_state(path, -1);
        const int phase = static_cast<int>(cp.run_numbers.at("prepare_cursor_phase"));
        if (copies.count(phase)) return;
        copies[phase] = testing::scratch_path("prepare-minimised-" + std::to_string(phase) + ".checkpoint.h5");
        std::filesystem::copy_file(path, copies[phase], std::filesystem::copy_options::overwrite_existing);
      },
      checkpoints);
  ASSERT_TRUE(whole.converged);
  ASSERT_TRUE(copies.count(1) && copies.count(2)) << "checkpoints under and after the overpressure";
  EXPECT_GT(read_granet_hdf5_state(copies[1], -1).run_numbers.at("control_stress_1"), 50.0 * o.sigma1)
      << "the checkpoint under the overpressure holds the raised target";
  EXPECT_EQ(read_granet_hdf5_state(copies[2], -1).run_numbers.at("control_stress_1"), o.sigma1)
      << "after the relief, the protocol's target";
  EXPECT_EQ(whole.state.run_numbers.at("control_stress_1"), o.sigma1);
  for (const auto& [phase, copy] : copies) {
    ProtocolCheckpoints resume;
    resume.schedule = {copy, 200, 0.0};
    resume.resume = true;
    const PreparationResult resumed = prepare(o, {}, resume);
    expect_same_state(whole.state, resumed.state, "resumed in phase " + std::to_string(phase));
  }
  // A checkpoint of the former --minimise (FIRE once jammed, prepare_minimise = 1): refused,
  // saying why, rather than resumed on another path or refused as if the options differed.
  PackingState former = read_granet_hdf5_state(copies[1], -1);
  former.run_numbers["prepare_minimise"] = 1.0;
  const std::string former_path = testing::scratch_path("prepare-former-minimise.checkpoint.h5");
  write_granet_hdf5(former_path, {former});
  ProtocolCheckpoints resume;
  resume.schedule = {former_path, 200, 0.0};
  resume.resume = true;
  const std::string former_route = refusal(o, resume);
  EXPECT_NE(former_route.find("former --minimise"), std::string::npos)
      << (former_route.empty() ? "a checkpoint of the former --minimise was resumed" : former_route);
}

TEST(ProtocolCheckpoints, PathResumedInAnyPhaseEndsBitwiseAsUninterrupted) {
  const Packing start = testing::perturbed_fcc(3, 1e-3, 6e-4, 0.003, 2e-4, 11);
  CompressionOptions o;
  o.levels = {1e6, 2e6};
  o.unload = true;
  o.inertia = 3e-2;
  o.stabilization_steps = 3000;
  // Rebuilds (where checkpoints are taken) every few steps even once the crystal is at rest,
  // so that checkpoints fall in every phase, the stabilization included.
  o.parameters.skin_fraction = 1e-9;
  const std::string path = testing::scratch_path("path.checkpoint.h5");
  std::filesystem::remove(path);
  ProtocolCheckpoints checkpoints;
  checkpoints.schedule = {path, 100, 0.0};
  // The first checkpoint of each (level, phase) seen at a progress report, copied.
  std::map<std::pair<int, int>, std::string> copies;
  const std::vector<PathState> whole = oedometric_path(
      start, o,
      [&](double, const Engine&, const EquilibriumReport&) {
        if (!std::filesystem::exists(path)) return;
        const PackingState cp = read_granet_hdf5_state(path, -1);
        const std::pair<int, int> key{static_cast<int>(cp.run_numbers.at("path_cursor_level")),
                                      static_cast<int>(cp.run_numbers.at("path_cursor_phase"))};
        if (copies.count(key)) return;
        copies[key] = testing::scratch_path("path-" + std::to_string(key.first) + "-" + std::to_string(key.second) + ".h5");
        std::filesystem::copy_file(path, copies[key], std::filesystem::copy_options::overwrite_existing);
      },
      {}, checkpoints);
  ASSERT_EQ(whole.size(), 3u);
  bool stabilization_seen = false;
  for (const auto& [key, copy] : copies) stabilization_seen = stabilization_seen || key.second != 0;
  EXPECT_TRUE(stabilization_seen) << "no checkpoint fell after a level's approach";
  ASSERT_GE(copies.size(), 3u);
  for (const auto& [key, copy] : copies) {
    ASSERT_EQ(resumed_path_level(copy), static_cast<std::size_t>(key.first));
    ProtocolCheckpoints resume;
    resume.schedule = {copy, 100, 0.0};
    resume.resume = true;
    const std::vector<PathState> resumed = oedometric_path(start, o, {}, {}, resume);
    ASSERT_EQ(resumed.size(), whole.size() - static_cast<std::size_t>(key.first));
    for (std::size_t k = 0; k < resumed.size(); ++k)
      expect_same_state(whole[k + static_cast<std::size_t>(key.first)].state, resumed[k].state,
                        "resumed at level " + std::to_string(key.first) + ", phase " + std::to_string(key.second));
  }
}

}  // namespace
}  // namespace granet::dynamics
