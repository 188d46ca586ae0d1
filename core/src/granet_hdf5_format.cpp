// The granet HDF5 format (docs/hdf5_schema.md): a series of states along a loading path. This
// file holds the file and its states; each group of a state is written and read in
// granet_hdf5_groups.cpp.
#include <cstdio>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/version.hpp"
#include "granet_hdf5_groups.hpp"
#include "hdf5_handles.hpp"

namespace granet {

namespace detail {

std::string state_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

/// Opens a file and checks its root attributes; returns the number of states.
std::size_t open_checked(const std::string& path, Hid& file, unsigned access) {
  GRANET_REQUIRE(H5Fis_hdf5(path.c_str()) > 0, path + ": not an HDF5 file (or cannot be opened)");
  file = Hid(H5Fopen(path.c_str(), access, H5P_DEFAULT));
  GRANET_REQUIRE(file.valid(), path + ": cannot open HDF5 file (truncated or corrupt?)");
  const std::string where = path + ": /";
  GRANET_REQUIRE(has_attribute(file.get(), "format") &&
                     read_string_attribute(file.get(), "format", where) == "granet",
                 where + ": attribute 'format' is not \"granet\": not a granet HDF5 file");
  const long long version = read_int_attribute(file.get(), "schema_version", where);
  GRANET_REQUIRE(version == granet_hdf5_schema_version,
                 where + ": schema_version " + std::to_string(version) + " is not supported (this granet reads " +
                     std::to_string(granet_hdf5_schema_version) + ")");
  const long long n_states = read_int_attribute(file.get(), "n_states", where);
  GRANET_REQUIRE(n_states > 0, where + ": n_states must be positive");
  const H5Location root{file.get(), path, "/"};
  Hid states = open_group(root, "states");
  return static_cast<std::size_t>(n_states);
}

}  // namespace detail

namespace {

using detail::H5Location;
using detail::Hid;

void write_state(const H5Location& states, std::size_t index, const PackingState& state) {
  const std::string name = detail::state_name(index);
  Hid group = detail::create_group(states, name);
  const H5Location at{group.get(), states.file, states.path + "/" + name};
  detail::write_attribute(group.get(), "label", state.label);
  detail::write_attribute(group.get(), "step", static_cast<long long>(state.step));
  detail::write_attribute(group.get(), "time", state.time);
  detail::write_material(at, state.packing.material);
  detail::write_cell(at, state.packing.cell);
  detail::write_grains(at, state.packing);
  detail::write_contacts(at, state.packing);
  detail::write_loading(at, state);
  detail::write_run(at, state);
  detail::write_results(at);
}

/// With `grains_only`, no stored contacts (read_granet_hdf5_contacts reads them after); with
/// `rows` as well, only those grains.
PackingState read_state(const H5Location& states, std::size_t index, bool grains_only = false,
                        const detail::RowRange* rows = nullptr) {
  const std::string name = detail::state_name(index);
  Hid group = detail::open_group(states, name);
  const H5Location at{group.get(), states.file, states.path + "/" + name};
  PackingState state;
  const std::string where = at.file + ": " + at.path;
  if (detail::has_attribute(group.get(), "label")) state.label = detail::read_string_attribute(group.get(), "label", where);
  if (detail::has_attribute(group.get(), "step")) state.step = detail::read_int_attribute(group.get(), "step", where);
  if (detail::has_attribute(group.get(), "time")) state.time = detail::read_double_attribute(group.get(), "time", where);
  detail::read_material(at, state.packing.material);
  state.packing.cell = detail::read_cell(at);
  detail::read_grains(at, state.packing, rows);
  if (!grains_only) detail::read_contacts(at, state.packing);
  // Some grains' stored contacts are read for them afterwards (read_granet_hdf5_contacts).
  if (rows && detail::has_link(at, "contacts")) {
    state.packing.has_contacts = true;
    state.packing.contacts_kept_for.assign(rows->count, false);
  }
  detail::read_loading(at, state);
  detail::read_run(at, state);
  return state;
}

}  // namespace

void write_granet_hdf5(const std::string& path, const std::vector<PackingState>& states) {
  GRANET_REQUIRE(!states.empty(), path + ": nothing to write (no states)");
  for (const PackingState& state : states) state.packing.require_every_stored_contact(path + ": cannot write");
  write_atomically(path, [&](const std::string& temporary) {
    detail::QuietHdf5Errors quiet;
    Hid file = detail::create_file_in_memory(temporary);
    detail::write_attribute(file.get(), "format", std::string("granet"));
    detail::write_attribute(file.get(), "schema_version", static_cast<long long>(granet_hdf5_schema_version));
    detail::write_attribute(file.get(), "granet_version", std::string(version_string));
    detail::write_attribute(file.get(), "n_states", static_cast<long long>(states.size()));
    const H5Location root{file.get(), path, "/"};
    Hid states_group = detail::create_group(root, "states");
    const H5Location at{states_group.get(), path, "/states"};
    for (std::size_t k = 0; k < states.size(); ++k) write_state(at, k, states[k]);
    detail::write_file_image(file.get(), temporary);
  });
}

void write_granet_hdf5(const std::string& path, const Packing& packing) {
  PackingState state;
  state.packing = packing;
  write_granet_hdf5(path, std::vector<PackingState>{state});
}

std::size_t count_granet_hdf5_states(const std::string& path) {
  detail::QuietHdf5Errors quiet;
  Hid file;
  return detail::open_checked(path, file);
}

namespace {

/// Opens `path` and its state `index` (negative from the end) for `read`.
template <class Read>
auto with_state(const std::string& path, long index, const Read& read) {
  detail::QuietHdf5Errors quiet;
  Hid file;
  const long n_states = static_cast<long>(detail::open_checked(path, file));
  const long k = index < 0 ? n_states + index : index;
  GRANET_REQUIRE(k >= 0 && k < n_states, path + ": state " + std::to_string(index) + " requested, the file has " +
                                             std::to_string(n_states) + " state(s)");
  const H5Location root{file.get(), path, "/"};
  Hid states_group = detail::open_group(root, "states");
  return read(H5Location{states_group.get(), path, "/states"}, static_cast<std::size_t>(k));
}

/// Opens `path`'s state `index` (negative from the end) and gives `read` its group.
template <class Read>
auto with_state_group(const std::string& path, long index, const Read& read) {
  return with_state(path, index, [&](const H5Location& states, std::size_t k) {
    const std::string name = detail::state_name(k);
    Hid group = detail::open_group(states, name);
    return read(H5Location{group.get(), states.file, states.path + "/" + name});
  });
}

}  // namespace

PackingState read_granet_hdf5_state(const std::string& path, long index, StoredContactsRead contacts) {
  return with_state(path, index, [&](const H5Location& states, std::size_t k) {
    return read_state(states, k, contacts == StoredContactsRead::later);
  });
}

void read_granet_hdf5_contacts(const std::string& path, long index, Packing& packing, const std::vector<bool>& keep) {
  with_state_group(path, index, [&](const H5Location& state) {
    detail::read_contacts(state, packing, &keep);
    if (packing.has_contacts) packing.contacts_kept_for = keep;
    return 0;
  });
}

std::size_t read_granet_hdf5_contacts(const std::string& path, long index, Packing& packing,
                                      const std::vector<bool>& keep, const HeldGrains& held) {
  GRANET_ASSERT(held.global && held.global->size() == packing.n_grains(), "read_granet_hdf5_contacts: one index per held grain");
  return with_state_group(path, index, [&](const H5Location& state) {
    const std::size_t far = detail::read_contacts(state, packing, &keep, &held);
    if (packing.has_contacts) packing.contacts_kept_for = keep;
    return far;
  });
}

std::size_t count_granet_hdf5_grains(const std::string& path, long index) {
  return with_state_group(path, index, [&](const H5Location& state) {
    // No rows: the datasets' shapes checked, their number of grains returned.
    Packing none;
    const detail::RowRange rows{0, 0};
    return detail::read_grains(state, none, &rows);
  });
}

PackingState read_granet_hdf5_grain_rows(const std::string& path, long index, std::size_t first, std::size_t count) {
  return with_state(path, index, [&](const H5Location& states, std::size_t k) {
    const detail::RowRange rows{first, count};
    return read_state(states, k, true, &rows);
  });
}

std::vector<PackingState> read_granet_hdf5(const std::string& path) {
  detail::QuietHdf5Errors quiet;
  Hid file;
  const std::size_t n_states = detail::open_checked(path, file);
  const H5Location root{file.get(), path, "/"};
  Hid states_group = detail::open_group(root, "states");
  const H5Location at{states_group.get(), path, "/states"};
  // No reserve: n_states comes from the file, and a corrupt count must meet the missing
  // state's error, not a length_error from reserving 10^18 states.
  std::vector<PackingState> states;
  for (std::size_t k = 0; k < n_states; ++k) states.push_back(read_state(at, k));
  return states;
}

}  // namespace granet
