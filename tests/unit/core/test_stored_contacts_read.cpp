// Reading a granet HDF5 state's stored contacts in blocks, whole or only those of some grains
// (ReadOptions::keep_contacts_of, for an MPI rank's part of a large network).
#include <gtest/gtest.h>
#include <hdf5.h>

#include <random>
#include <string>

#include "granet/core/packing_io.hpp"
#include "granet/core/replicate.hpp"
#include "io_helpers.hpp"

namespace granet {
namespace {

using testing::expect_input_error;

/// 400 grains, some outside the cell (the reader wraps them and must move their contacts'
/// images), and more stored contacts than one block of the reader (2^16 rows): random pairs,
/// each with its own state. Stored contacts are rows the reader checks, not geometry.
Packing many_stored_contacts() {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Packing p;
  p.cell = Cell::orthogonal(10, 11, 12);
  for (int k = 0; k < 400; ++k) {
    Eigen::Vector3d x(10 * u(rng), 11 * u(rng), 12 * u(rng));
    if (k % 7 == 0) x[k % 3] += (k % 2 ? 1.0 : -2.0) * p.cell.widths()[k % 3];
    p.add_grain(k, x, 0.5 + 0.1 * u(rng));
  }
  p.has_contacts = true;
  std::uniform_int_distribution<std::size_t> grain(0, 399);
  std::uniform_int_distribution<int> shift(-1, 1);
  for (int c = 0; c < 70000; ++c) {
    StoredContact s;
    s.i = grain(rng);
    do s.j = grain(rng); while (s.j == s.i);
    s.image = Eigen::Vector3i(shift(rng), shift(rng), shift(rng));
    s.tangential_displacement = Eigen::Vector3d(u(rng), u(rng), u(rng)) * 1e-9;
    s.normal_force = u(rng);
    s.tangential_force = Eigen::Vector3d(u(rng), -u(rng), u(rng)) * 0.1;
    s.tangential_stiffness = 1e5 * u(rng);
    p.contacts.push_back(s);
  }
  return p;
}

/// Every grain whose index is a multiple of `m`.
std::vector<bool> multiples_of(std::size_t n, std::size_t m) {
  std::vector<bool> flags(n);
  for (std::size_t k = 0; k < n; k += m) flags[k] = true;
  return flags;
}

void expect_same(const StoredContact& a, const StoredContact& b) {
  EXPECT_EQ(a.i, b.i);
  EXPECT_EQ(a.j, b.j);
  EXPECT_EQ(a.image, b.image);
  EXPECT_EQ(a.tangential_displacement, b.tangential_displacement);
  EXPECT_EQ(a.normal_force, b.normal_force);
  EXPECT_EQ(a.tangential_force, b.tangential_force);
  EXPECT_EQ(a.tangential_stiffness, b.tangential_stiffness);
}

TEST(StoredContactsRead, ManyBlocksReadWholeAreTheContactsWritten) {
  const Packing p = many_stored_contacts();
  const std::string path = testing::scratch_path("many_contacts.h5");
  write_granet_hdf5(path, p);
  const PackingState read = read_granet_hdf5_state(path);
  ASSERT_TRUE(read.packing.has_contacts);
  ASSERT_EQ(read.packing.contacts.size(), p.contacts.size());
  EXPECT_TRUE(read.packing.holds_every_stored_contact());
  for (std::size_t c = 0; c < p.contacts.size(); c += 997) expect_same(read.packing.contacts[c], p.contacts[c]);
  expect_same(read.packing.contacts.back(), p.contacts.back());
}

TEST(StoredContactsRead, KeptContactsAreTheWholeReadsThatTouchTheFlaggedGrains) {
  const std::string path = testing::scratch_path("kept_contacts.h5");
  write_granet_hdf5(path, many_stored_contacts());
  const ReadResult whole = read_packing(path);
  ASSERT_FALSE(whole.notes.empty());  // grains were wrapped: kept contacts' images must follow
  ReadOptions options;
  Eigen::Vector3d seen_first = Eigen::Vector3d::Constant(-1);
  options.keep_contacts_of = [&](const Packing& grains) {
    // Given the grains as the network sees them: wrapped into the cell.
    seen_first = grains.position[0];
    return multiples_of(grains.n_grains(), 5);
  };
  const ReadResult part = read_packing(path, options);
  EXPECT_EQ(seen_first, whole.packing.position[0]);
  EXPECT_EQ(part.packing.position, whole.packing.position);
  EXPECT_TRUE(part.packing.has_contacts);
  EXPECT_FALSE(part.packing.holds_every_stored_contact());
  EXPECT_EQ(part.packing.contacts_kept_for, multiples_of(400, 5));
  std::size_t kept = 0;
  for (const StoredContact& s : whole.packing.contacts) {
    if (s.i % 5 != 0 && s.j % 5 != 0) continue;
    ASSERT_LT(kept, part.packing.contacts.size());
    expect_same(part.packing.contacts[kept++], s);
  }
  EXPECT_EQ(kept, part.packing.contacts.size());
  // About 1 - (4/5)^2 of them, far from all.
  EXPECT_NEAR(static_cast<double>(kept) / whole.packing.contacts.size(), 0.36, 0.02);
}

TEST(StoredContactsRead, APackingReadInPartIsNeitherWrittenNorReplicated) {
  const std::string path = testing::scratch_path("part_contacts.h5");
  write_granet_hdf5(path, many_stored_contacts());
  ReadOptions options;
  options.keep_contacts_of = [](const Packing& grains) { return multiples_of(grains.n_grains(), 2); };
  const Packing part = read_packing(path, options).packing;
  expect_input_error([&] { write_granet_hdf5(testing::scratch_path("part_out.h5"), part); },
                     {"part_out.h5", "only part of its stored contacts"});
  expect_input_error([&] { replicate(part, {2, 1, 1}); }, {"replicate", "only part of its stored contacts"});
}

TEST(StoredContactsRead, ABadRowIsAnErrorNamingItEvenWhenNotKept) {
  const std::string path = testing::scratch_path("bad_row.h5");
  Packing p = many_stored_contacts();
  // Row 68000 (the second block) joins a grain to itself; row 69000 names no grain. Neither is
  // kept by a reader of grain 0's contacts only, and both must fail it as they fail the whole read.
  const std::size_t self = 68000, outside = 69000;
  p.contacts[self].j = p.contacts[self].i = 3;
  ReadOptions only_grain_0;
  only_grain_0.keep_contacts_of = [](const Packing& grains) {
    std::vector<bool> flags(grains.n_grains(), false);
    flags[0] = true;
    return flags;
  };
  // write_granet_hdf5 validates nothing of the contacts; the reader must.
  write_granet_hdf5(path, p);
  for (const ReadOptions& options : {ReadOptions{}, only_grain_0})
    expect_input_error([&] { read_packing(path, options); },
                       {"bad_row.h5: /states/000000/contacts/j", "contact 68000", "to itself"});
  p = many_stored_contacts();
  p.contacts[outside].j = 400;
  const std::string outside_path = testing::scratch_path("outside_row.h5");
  write_granet_hdf5(outside_path, p);
  for (const ReadOptions& options : {ReadOptions{}, only_grain_0})
    expect_input_error([&] { read_packing(outside_path, options); },
                       {"outside_row.h5: /states/000000/contacts/i", "contact 69000", "outside [0, 400)"});
}

}  // namespace
}  // namespace granet
