// The protocols as tables of stages give, for a given state and seed, bit for bit the state the
// former nested conditions on the state's name gave: a fingerprint of every number of the final
// state (grains, cell, contacts, step, time, the run/ record with its texts) against the value
// the code before the stage tables gave for the same options. How the values were obtained:
// this test was run on commit ee205a6 (the last one with the nested conditions) with the
// expected values zeroed, and the printed values copied here; Release build of tools/setup.sh,
// GCC 12, x86-64. Another compiler or flags may round differently: then rerun it on that
// commit. The stage limit of 200 000 steps cuts the longer stages short (60 grains at a fast
// assembly), which still goes through every stage of every protocol.
// DHi's value was updated once, when the equilibrium measures moved to core/ (one definition
// for the DEM and `granet info`): its recorded run/equilibrium_kinetic_ratio changed in the last
// bit (2.0995703805427542e-12 -> ...538e-12: the moment of inertia is now multiplied where its
// inverse was divided). Every position, velocity, force, step and other record is unchanged:
// `h5dump -m %.17g` of `granet prepare --state DHi --n 60 --seed 5 --inertia 3e-2 --max-steps
// 200000` from both commits differ in that one attribute only.
// Since the shear stresses are imposed by default, the fingerprint is of the fixed-shear path
// (PreparationOptions::fixed_shear) with the former cell damping (1; 0.3 since), which must
// still be the former code's bit for bit (h5diff
// of the six states from both codes: every dataset and attribute equal). The records that say
// so are newer than these values and left out of the fingerprint: run/fixed_shear,
// run/control_shear_*, and the shear components that the text run/control now names after
// the three normal ones. Likewise run/threads (the force loop's thread count, newer than these
// values; 1, the serial trajectory: recorded as run, 0 for automatic until 24 December 2026),
// and run/tangential_unloading_rescale (1, the law these values were made with).
// All six values were updated once more when the kinetic measure came to exclude the packing's
// mean velocity (docs/equilibrium.md): h5diff of the six states before and after differ in
// run/equilibrium_kinetic_ratio (and the control text above) only, every step count, position,
// velocity, force and other record being equal (the drift had dominated some of them: DHo's
// ratio went from 1.06e-6 to 1.7e-10).
#include <gtest/gtest.h>

#include <map>

#include <cstdint>
#include <cstring>
#include <string>

#include "granet/dynamics/preparation.hpp"

namespace granet::dynamics {
namespace {

/// FNV-1a over the bytes of every number and text of the state.
class Fingerprint {
public:
  void bytes(const void* data, std::size_t size) {
    const auto* p = static_cast<const unsigned char*>(data);
    for (std::size_t k = 0; k < size; ++k) hash_ = (hash_ ^ p[k]) * 1099511628211ull;
  }
  void number(double x) { bytes(&x, sizeof x); }
  void text(const std::string& s) { bytes(s.data(), s.size()); }
  template <class Vectors>
  void vectors(const Vectors& v) {
    for (const auto& x : v)
      for (int d = 0; d < 3; ++d) number(x[d]);
  }
  std::uint64_t value() const { return hash_; }

private:
  std::uint64_t hash_ = 14695981039346656037ull;
};

std::uint64_t fingerprint(const PackingState& s) {
  Fingerprint f;
  const Packing& p = s.packing;
  f.vectors(p.position);
  f.vectors(p.velocity);
  f.vectors(p.angular_velocity);
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) f.number(p.cell.h()(r, c));
  for (const StoredContact& c : p.contacts) {
    f.number(static_cast<double>(c.i));
    f.number(static_cast<double>(c.j));
    f.number(c.normal_force);
    for (int d = 0; d < 3; ++d) f.number(c.tangential_force[d]);
  }
  f.number(static_cast<double>(s.step));
  f.number(s.time);
  // The integers (the seed) among the numbers, in name order, as when they were stored as
  // doubles: the fingerprints below predate run_integers.
  std::map<std::string, double> numbers = s.run_numbers;
  for (const auto& [name, value] : s.run_integers) numbers[name] = static_cast<double>(value);
  for (const auto& [name, value] : numbers) {
    if (name == "fixed_shear" || name == "threads" || name == "tangential_unloading_rescale" ||
        name == "axial_dilation" || name.rfind("control_shear_", 0) == 0)
      continue;
    f.text(name);
    f.number(value);
  }
  for (const auto& [name, value] : s.run_texts) {
    f.text(name);
    f.text(name == "control" ? value.substr(0, value.find(", strain rate23")) : value);
  }
  return f.value();
}

/// The pinned runs' options: 60 grains, seed 5, a fast assembly, stages cut at 200 000 steps.
PreparationOptions pinned(const char* state) {
  PreparationOptions o;
  o.state = state;
  o.n = 60;
  o.seed = 5;
  o.inertia = 3e-2;
  o.max_steps_per_stage = 200'000;
  return o;
}

TEST(PreparationStages, EveryProtocolGivesTheStateOfTheFormerCodeBitForBit) {
  const std::pair<const char*, std::uint64_t> expected[] = {
      {"DHi", 5541549980346477617ull},  {"DHo", 15803059900387544897ull}, {"DLi", 18393655839966094370ull},
      {"DLo", 13179738780751966853ull}, {"LLi", 580835203900527845ull},    {"LLo", 671319185372065189ull},
  };
  for (const auto& [state, value] : expected) {
    PreparationOptions o = pinned(state);
    o.fixed_shear = true;
    o.parameters.cell_damping = 1.0;  // the default then
    o.axial_dilation = true;          // DLo's dilation then
    o.minimise = false;               // the damped dynamics, the only route then
    o.parameters.time_step_fraction = 0.1;  // the default then
    const PreparationResult r = prepare(o);
    EXPECT_EQ(fingerprint(r.state), value) << state << " (" << r.state.step << " steps)";
  }
}

// DLo as prepared since 24 December 2026 (dilated along every axis, today's defaults but the
// route of its first stage: the damped dynamics, the default until FIRE's), pinned bit for bit
// like the former protocols above: a change of it must be deliberate.
TEST(PreparationStages, TodaysDloIsPinnedBitForBit) {
  PreparationOptions o = pinned("DLo");
  o.minimise = false;
  o.parameters.time_step_fraction = 0.1;  // the default then
  const PreparationResult r = prepare(o);
  EXPECT_EQ(fingerprint(r.state), 17768140614536736110ull) << r.state.step << " steps";
}

// DHi and DLo by today's defaults, their frictionless stage minimised by FIRE, pinned the same
// way (the values this test printed when the dynamics' time step became 0.2 of sqrt(m*/K_N),
// FIRE's own dt_MD staying 0.1 of it; Release build of tools/setup.sh, GCC 12, x86-64), and at
// the former time step of 0.1 the values of 0b2be6c (FIRE's limits), which must not have
// moved: only the default changed.
TEST(PreparationStages, TodaysMinimisedStatesArePinnedBitForBit) {
  struct Pin {
    const char* state;
    double time_step_fraction;
    std::uint64_t value;
  };
  const Pin expected[] = {{"DHi", 0.2, 16807241736507264532ull},
                          {"DLo", 0.2, 12651783525389284675ull},
                          {"DHi", 0.1, 17634714075159019839ull},
                          {"DLo", 0.1, 5863786026737716173ull}};
  for (const Pin& pin : expected) {
    PreparationOptions o = pinned(pin.state);
    o.parameters.time_step_fraction = pin.time_step_fraction;
    const PreparationResult r = prepare(o);
    EXPECT_EQ(fingerprint(r.state), pin.value)
        << pin.state << " at dt " << pin.time_step_fraction << " (" << r.state.step << " steps)";
  }
}

}  // namespace
}  // namespace granet::dynamics
