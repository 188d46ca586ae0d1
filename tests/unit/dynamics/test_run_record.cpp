// Every field of every persisted struct round-trips through a PackingState and through an HDF5
// file, and a state lacking a required attribute is refused with its name. The test walks the
// same tables as the writer and the reader (run_record.hpp): a field added to a struct must be
// added to its table to compile, and is then covered here.
#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <utility>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/dynamics/run_record.hpp"
#include "lattice_factory.hpp"

namespace granet::dynamics {
namespace {

template <class Tuple>
struct AsTypes;
template <class... Structs>
struct AsTypes<std::tuple<Structs...>> {
  using type = ::testing::Types<Structs...>;
};

/// Gives every stored field a value different from its default and, for numbers, from every
/// other field's value (so that two attributes swapped between writer and reader would show):
/// `next` counts up across fields and components. Flags and controls are flipped.
class Perturb {
public:
  template <class Struct>
  void record(Struct& value) {
    for_each_field<Struct>([&](const auto& row) {
      if (row.presence != Presence::not_stored) field(value.*row.member);
    });
  }

private:
  double distinct() { return 1000.0 + 0.25 * next_++; }
  void field(double& v) { v = distinct(); }
  void field(bool& v) { v = !v; }
  void field(Control& v) { v = v == Control::stress ? Control::strain_rate : Control::stress; }
  void field(Eigen::Vector3d& v) {
    for (int a = 0; a < 3; ++a) field(v[a]);
  }
  void field(Eigen::Matrix3d& v) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) field(v(a, b));
  }
  void field(std::array<Control, 3>& v) {
    for (Control& c : v) field(c);
  }
  void field(EquilibriumCriteria& v) { record(v); }
  template <class Integer>
  void field(Integer& v) {
    v = static_cast<Integer>(distinct() * 4.0);  // an integer, distinct like the others
  }
  int next_ = 0;
};

/// Field by field, through the table: `read` equals `written` where stored, and keeps
/// `start` where not stored (and, if `optional_absent`, where optional).
template <class Struct>
void expect_same(const Struct& written, const Struct& read, const Struct& start, const std::string& context,
                 bool optional_absent = false) {
  for_each_field<Struct>([&](const auto& row) {
    const auto member = row.member;
    using Field = std::decay_t<decltype(written.*member)>;
    if constexpr (std::is_same_v<Field, EquilibriumCriteria>) {
      expect_same(written.*member, read.*member, start.*member, context, optional_absent);
    } else {
      const bool kept = row.presence == Presence::not_stored || (optional_absent && row.presence == Presence::optional);
      const Field& expected = kept ? start.*member : written.*member;
      EXPECT_TRUE(read.*member == expected) << context << ": " << row.name;
      if (row.presence != Presence::not_stored) {
        EXPECT_FALSE(written.*member == start.*member) << row.name << " was not perturbed";
      }
    }
  });
}

template <class Struct>
class RunRecord : public ::testing::Test {
protected:
  /// A state (a small valid packing, so that it can be written to a file) holding `value`.
  static PackingState holding(const Struct& value) {
    PackingState s;
    s.packing = testing::perturbed_fcc(1, 1e-3, 1e-3, 0.0, 0.0, 1);
    write_record(value, s);
    return s;
  }
  static Struct perturbed() {
    Struct value{};
    Perturb perturb;
    perturb.record(value);
    return value;
  }
};

TYPED_TEST_SUITE(RunRecord, typename AsTypes<PersistedRecords>::type);

TYPED_TEST(RunRecord, EveryFieldRoundTripsThroughAStateAndAFile) {
  using Struct = TypeParam;
  const Struct start{};
  const Struct written = this->perturbed();
  const PackingState state = this->holding(written);
  expect_same(written, read_record<Struct>(state, "state", start), start, "state");

  const std::string path = testing::scratch_path("run-record.h5");
  write_granet_hdf5(path, std::vector<PackingState>{state});
  expect_same(written, read_record<Struct>(read_granet_hdf5_state(path, 0), path, start), start, "file");
}

TYPED_TEST(RunRecord, AStateLackingARequiredFieldIsRefusedWithItsName) {
  using Struct = TypeParam;
  const PackingState state = this->holding(this->perturbed());
  const std::vector<std::string> required = record_attributes<Struct>(Presence::required);
  ASSERT_FALSE(required.empty());
  for (const std::string& name : required) {
    PackingState lacking = state;
    ASSERT_EQ(lacking.run_numbers.erase(name), 1u) << name << " was not written";
    try {
      read_record<Struct>(lacking, "some.h5");
      ADD_FAILURE() << "read without " << name;
    } catch (const InputError& e) {
      EXPECT_EQ(std::string(e.what()), "some.h5: run/" + name + ": missing");
    }
  }
}

TYPED_TEST(RunRecord, AnAbsentOptionalFieldKeepsTheStartingValue) {
  using Struct = TypeParam;
  const Struct written = this->perturbed();
  PackingState state = this->holding(written);
  const std::vector<std::string> optional = record_attributes<Struct>(Presence::optional);
  for (const std::string& name : optional) ASSERT_EQ(state.run_numbers.erase(name), 1u) << name;
  const Struct start{};
  expect_same(written, read_record<Struct>(state, "old.h5", start), start, "old file", /*optional_absent=*/true);
}

TEST(RunRecordValues, AFileWrittenBeforeARenameReadsUnderTheFormerName) {
  PackingState s;
  EngineParameters p;
  p.local_damping = 0.3;
  write_record(p, s);
  ASSERT_EQ(s.run_numbers.erase("local_damping"), 1u);
  s.run_numbers["global_damping"] = 0.3;
  EXPECT_EQ(read_record<EngineParameters>(s, "old.h5").local_damping, 0.3);
  s.run_numbers["local_damping"] = 0.2;  // both: the current name wins
  EXPECT_EQ(read_record<EngineParameters>(s, "old.h5").local_damping, 0.2);
}

TEST(RunRecordValues, AFlagOrACountThatIsNotOneIsRefused) {
  PackingState s;
  write_record(EquilibriumReport{}, s);
  s.run_numbers["equilibrium_force_met"] = 0.5;
  EXPECT_THROW(read_record<EquilibriumReport>(s, "f.h5"), InputError);
  write_record(EngineRunScalars{}, s);
  s.run_numbers["neighbour_rebuilds"] = 2.5;
  EXPECT_THROW(read_record<EngineRunScalars>(s, "f.h5"), InputError);
  s.run_numbers["neighbour_rebuilds"] = -1.0;
  EXPECT_THROW(read_record<EngineRunScalars>(s, "f.h5"), InputError);
}

}  // namespace
}  // namespace granet::dynamics
