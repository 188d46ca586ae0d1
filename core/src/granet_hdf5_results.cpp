// results/ of the states of a granet HDF5 file (docs/hdf5_schema.md): sets of named numbers,
// texts and 6x6 matrices written after the series itself, by the commands that compute them.
#include <filesystem>

#include "granet/core/packing_io.hpp"
#include "granet/core/state_results.hpp"
#include "granet_hdf5_groups.hpp"
#include "hdf5_handles.hpp"

namespace granet {
namespace {

using detail::H5Location;
using detail::Hid;

/// The names of the links (sets, datasets) of a group, in name order.
std::vector<std::string> link_names(hid_t group) {
  H5G_info_t info;
  GRANET_REQUIRE(H5Gget_info(group, &info) >= 0, "HDF5: cannot list a group");
  std::vector<std::string> names;
  for (hsize_t k = 0; k < info.nlinks; ++k) {
    const ssize_t size = H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, nullptr, 0, H5P_DEFAULT);
    std::string name(static_cast<std::size_t>(size), '\0');
    H5Lget_name_by_idx(group, ".", H5_INDEX_NAME, H5_ITER_INC, k, name.data(), name.size() + 1, H5P_DEFAULT);
    names.push_back(name);
  }
  return names;
}

/// The group of state `index` of an open, checked file.
Hid open_state(hid_t file, const std::string& path, std::size_t n_states, std::size_t index) {
  GRANET_REQUIRE(index < n_states, path + ": state " + std::to_string(index) + " requested, the file has " +
                                       std::to_string(n_states) + " state(s)");
  Hid states = detail::open_group(H5Location{file, path, "/"}, "states");
  return detail::open_group(H5Location{states.get(), path, "/states"}, detail::state_name(index));
}

}  // namespace

void write_state_results(const std::string& path, std::size_t index, const std::map<std::string, StateResults>& results) {
  write_atomically(path, [&](const std::string& temporary) {
    std::filesystem::copy_file(path, temporary, std::filesystem::copy_options::overwrite_existing);
    detail::QuietHdf5Errors quiet;
    Hid file;
    const std::size_t n_states = detail::open_checked(temporary, file, H5F_ACC_RDWR);
    Hid state = open_state(file.get(), path, n_states, index);
    const std::string where = "/states/" + detail::state_name(index) + "/results";
    const H5Location state_at{state.get(), path, "/states/" + detail::state_name(index)};
    Hid group = detail::has_link(state_at, "results") ? detail::open_group(state_at, "results")
                                                      : detail::create_group(state_at, "results");
    const H5Location at{group.get(), path, where};
    for (const auto& [name, set] : results) {
      if (detail::has_link(at, name)) H5Ldelete(group.get(), name.c_str(), H5P_DEFAULT);
      Hid one = detail::create_group(at, name);
      const H5Location in{one.get(), path, where + "/" + name};
      for (const auto& [key, value] : set.numbers) detail::write_attribute(one.get(), key, value);
      for (const auto& [key, value] : set.texts) detail::write_attribute(one.get(), key, value);
      for (const auto& [key, m] : set.matrices) {
        const Eigen::Matrix<double, 6, 6, Eigen::RowMajor> rows = m;
        detail::write_doubles(in, key, rows.data(), {6, 6});
      }
    }
    GRANET_REQUIRE(H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0, temporary + ": flush failed");
  });
}

std::map<std::string, StateResults> read_state_results(const std::string& path, std::size_t index) {
  detail::QuietHdf5Errors quiet;
  Hid file;
  const std::size_t n_states = detail::open_checked(path, file);
  const std::string state = "/states/" + detail::state_name(index);
  Hid state_group = open_state(file.get(), path, n_states, index);
  const H5Location at{state_group.get(), path, state};
  std::map<std::string, StateResults> out;
  if (!detail::has_link(at, "results")) return out;
  Hid group = detail::open_group(at, "results");
  for (const std::string& name : link_names(group.get())) {
    const H5Location results{group.get(), path, state + "/results"};
    Hid one = detail::open_group(results, name);
    const H5Location in{one.get(), path, results.path + "/" + name};
    const std::string where = path + ": " + in.path;
    StateResults& set = out[name];
    for (const std::string& key : detail::attribute_names(one.get())) {
      if (detail::is_string_attribute(one.get(), key))
        set.texts[key] = detail::read_string_attribute(one.get(), key, where);
      else
        set.numbers[key] = detail::read_double_attribute(one.get(), key, where);
    }
    for (const std::string& key : link_names(one.get())) {
      std::vector<hsize_t> dims{6, 6};
      const std::vector<double> values = detail::read_doubles(in, key, dims);
      set.matrices[key] = Eigen::Map<const Eigen::Matrix<double, 6, 6, Eigen::RowMajor>>(values.data());
    }
  }
  return out;
}

}  // namespace granet
