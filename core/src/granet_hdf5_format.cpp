// The granet HDF5 format (docs/hdf5_schema.md): a series of states along a loading path.
#include <cmath>
#include <cstdio>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "granet/version.hpp"
#include "hdf5_handles.hpp"

namespace granet {
namespace {

using detail::H5Location;
using detail::Hid;

std::string state_name(std::size_t index) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu", index);
  return name;
}

std::vector<double> flatten(const std::vector<Eigen::Vector3d>& vectors) {
  std::vector<double> flat(3 * vectors.size());
  for (std::size_t k = 0; k < vectors.size(); ++k)
    for (int d = 0; d < 3; ++d) flat[3 * k + d] = vectors[k][d];
  return flat;
}

std::vector<Eigen::Vector3d> unflatten(const std::vector<double>& flat) {
  std::vector<Eigen::Vector3d> vectors(flat.size() / 3);
  for (std::size_t k = 0; k < vectors.size(); ++k) vectors[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
  return vectors;
}

/// Row-major 3x3 dataset <-> Eigen matrix (row a = first index).
std::vector<double> rows_of(const Eigen::Matrix3d& m) {
  std::vector<double> flat(9);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) flat[3 * a + b] = m(a, b);
  return flat;
}

Eigen::Matrix3d matrix_of(const std::vector<double>& flat) {
  Eigen::Matrix3d m;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) m(a, b) = flat[3 * a + b];
  return m;
}

void write_state(const H5Location& states, std::size_t index, const PackingState& state) {
  const Packing& p = state.packing;
  const hsize_t n = p.n_grains();
  Hid group = detail::create_group(states, state_name(index));
  const H5Location at{group.get(), states.file, states.path + "/" + state_name(index)};
  detail::write_attribute(group.get(), "label", state.label);
  detail::write_attribute(group.get(), "step", static_cast<long long>(state.step));
  detail::write_attribute(group.get(), "time", state.time);

  Hid material = detail::create_group(at, "material");
  detail::write_attribute(material.get(), "youngs_modulus", p.material.youngs_modulus);
  detail::write_attribute(material.get(), "poisson_ratio", p.material.poisson_ratio);
  detail::write_attribute(material.get(), "friction", p.material.friction);
  detail::write_attribute(material.get(), "density", p.material.density);

  // Cell vectors are stored as rows (row k = vector a_k), the usual convention of LAMMPS/ASE.
  detail::write_doubles(at, "cell_vectors", rows_of(p.cell.h().transpose()).data(), {3, 3});
  detail::write_doubles(at, "cell_origin", p.cell.origin().data(), {3});

  Hid grains_group = detail::create_group(at, "grains");
  const H5Location grains{grains_group.get(), at.file, at.path + "/grains"};
  const std::vector<long long> ids(p.id.begin(), p.id.end());
  detail::write_int64s(grains, "id", ids.data(), {n});
  detail::write_doubles(grains, "position", flatten(p.position).data(), {n, 3});
  detail::write_doubles(grains, "diameter", p.diameter.data(), {n});
  detail::write_doubles(grains, "velocity", flatten(p.velocity).data(), {n, 3});
  detail::write_doubles(grains, "angular_velocity", flatten(p.angular_velocity).data(), {n, 3});
  if (!p.reported_force.empty()) detail::write_doubles(grains, "force", flatten(p.reported_force).data(), {n, 3});

  if (p.has_contacts) {
    Hid contacts_group = detail::create_group(at, "contacts");
    const H5Location contacts{contacts_group.get(), at.file, at.path + "/contacts"};
    const hsize_t nc = p.contacts.size();
    std::vector<long long> i(nc), j(nc);
    std::vector<int> image(3 * nc);
    std::vector<Eigen::Vector3d> displacement(nc), tangential(nc);
    std::vector<double> normal(nc), stiffness(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      const StoredContact& s = p.contacts[c];
      stiffness[c] = s.tangential_stiffness;
      i[c] = static_cast<long long>(s.i);
      j[c] = static_cast<long long>(s.j);
      for (int d = 0; d < 3; ++d) image[3 * c + d] = s.image[d];
      displacement[c] = s.tangential_displacement;
      tangential[c] = s.tangential_force;
      normal[c] = s.normal_force;
    }
    detail::write_int64s(contacts, "i", i.data(), {nc});
    detail::write_int64s(contacts, "j", j.data(), {nc});
    detail::write_int32s(contacts, "image", image.data(), {nc, 3});
    detail::write_doubles(contacts, "tangential_displacement", flatten(displacement).data(), {nc, 3});
    detail::write_doubles(contacts, "normal_force", normal.data(), {nc});
    detail::write_doubles(contacts, "tangential_force", flatten(tangential).data(), {nc, 3});
    detail::write_doubles(contacts, "tangential_stiffness", stiffness.data(), {nc});
  }

  Hid loading_group = detail::create_group(at, "loading");
  const H5Location loading{loading_group.get(), at.file, at.path + "/loading"};
  detail::write_doubles(loading, "imposed_stress", rows_of(state.imposed_stress).data(), {3, 3});
  detail::write_doubles(loading, "strain", rows_of(state.strain).data(), {3, 3});
  detail::write_doubles(loading, "cell_rate", rows_of(state.cell_rate).data(), {3, 3});
  if (!state.run_numbers.empty() || !state.run_texts.empty()) {
    Hid run = detail::create_group(at, "run");
    for (const auto& [name, value] : state.run_numbers) detail::write_attribute(run.get(), name, value);
    for (const auto& [name, value] : state.run_texts) detail::write_attribute(run.get(), name, value);
  }
  detail::create_group(at, "results");  // room for results (moduli, spectra) written later
}

void require_finite(const std::vector<double>& values, const std::string& where) {
  for (double v : values) GRANET_REQUIRE(std::isfinite(v), where + ": contains a non-finite value");
}

PackingState read_state(const H5Location& states, std::size_t index) {
  const std::string name = state_name(index);
  Hid group = detail::open_group(states, name);
  const H5Location at{group.get(), states.file, states.path + "/" + name};
  PackingState state;
  const std::string where = at.file + ": " + at.path;
  if (detail::has_attribute(group.get(), "label")) state.label = detail::read_string_attribute(group.get(), "label", where);
  if (detail::has_attribute(group.get(), "step")) state.step = detail::read_int_attribute(group.get(), "step", where);
  if (detail::has_attribute(group.get(), "time")) state.time = detail::read_double_attribute(group.get(), "time", where);

  Packing& p = state.packing;
  if (detail::has_link(at, "material")) {
    Hid material = detail::open_group(at, "material");
    const std::string mwhere = where + "/material";
    p.material.youngs_modulus = detail::read_double_attribute(material.get(), "youngs_modulus", mwhere);
    p.material.poisson_ratio = detail::read_double_attribute(material.get(), "poisson_ratio", mwhere);
    p.material.friction = detail::read_double_attribute(material.get(), "friction", mwhere);
    p.material.density = detail::read_double_attribute(material.get(), "density", mwhere);
  }
  std::vector<hsize_t> d33{3, 3}, d3{3};
  const auto cell_rows = detail::read_doubles(at, "cell_vectors", d33);
  const auto origin = detail::read_doubles(at, "cell_origin", d3);
  require_finite(cell_rows, at.where("cell_vectors"));
  require_finite(origin, at.where("cell_origin"));
  try {
    p.cell = Cell(matrix_of(cell_rows).transpose(), Eigen::Vector3d(origin[0], origin[1], origin[2]));
  } catch (const InputError& e) {
    throw InputError(at.where("cell_vectors") + ": " + e.what());
  }

  Hid grains_group = detail::open_group(at, "grains");
  const H5Location grains{grains_group.get(), at.file, at.path + "/grains"};
  std::vector<hsize_t> dn{0};
  const auto ids = detail::read_int64s(grains, "id", dn);
  const hsize_t n = dn[0];
  GRANET_REQUIRE(n > 0, grains.where("id") + ": no grains");
  std::vector<hsize_t> dn3{n, 3}, dn1{n};
  auto vectors = [&](const std::string& field) {
    std::vector<hsize_t> dims = dn3;
    auto values = detail::read_doubles(grains, field, dims);
    require_finite(values, grains.where(field));
    return unflatten(values);
  };
  p.id.assign(ids.begin(), ids.end());
  p.position = vectors("position");
  p.diameter = detail::read_doubles(grains, "diameter", dn1);
  require_finite(p.diameter, grains.where("diameter"));
  for (std::size_t k = 0; k < n; ++k)
    GRANET_REQUIRE(p.diameter[k] > 0.0, grains.where("diameter") + ": entry " + std::to_string(k) + " is not positive");
  p.velocity = detail::has_link(grains, "velocity") ? vectors("velocity") : std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero());
  p.angular_velocity = detail::has_link(grains, "angular_velocity") ? vectors("angular_velocity")
                                                                    : std::vector<Eigen::Vector3d>(n, Eigen::Vector3d::Zero());
  if (detail::has_link(grains, "force")) p.reported_force = vectors("force");

  if (detail::has_link(at, "contacts")) {
    Hid contacts_group = detail::open_group(at, "contacts");
    const H5Location contacts{contacts_group.get(), at.file, at.path + "/contacts"};
    std::vector<hsize_t> dc{0};
    const auto i = detail::read_int64s(contacts, "i", dc);
    const hsize_t nc = dc[0];
    std::vector<hsize_t> dc1{nc}, dc3{nc, 3};
    const auto j = detail::read_int64s(contacts, "j", dc1);
    const auto image = detail::read_int32s(contacts, "image", dc3);
    auto cvectors = [&](const std::string& field) {
      std::vector<hsize_t> dims{nc, 3};
      auto values = detail::read_doubles(contacts, field, dims);
      require_finite(values, contacts.where(field));
      return unflatten(values);
    };
    const auto displacement = cvectors("tangential_displacement");
    const auto tangential = cvectors("tangential_force");
    std::vector<hsize_t> dn_c{nc};
    const auto normal = detail::read_doubles(contacts, "normal_force", dn_c);
    require_finite(normal, contacts.where("normal_force"));
    std::vector<double> stiffness(nc, 0.0);
    if (detail::has_link(contacts, "tangential_stiffness")) {
      stiffness = detail::read_doubles(contacts, "tangential_stiffness", dn_c);
      require_finite(stiffness, contacts.where("tangential_stiffness"));
    }
    p.has_contacts = true;
    p.contacts.resize(nc);
    for (std::size_t c = 0; c < nc; ++c) {
      GRANET_REQUIRE(i[c] >= 0 && j[c] >= 0 && static_cast<hsize_t>(i[c]) < n && static_cast<hsize_t>(j[c]) < n,
                     contacts.where("i") + ": contact " + std::to_string(c) + " refers to a grain index outside [0, " +
                         std::to_string(n) + ")");
      StoredContact& s = p.contacts[c];
      s.i = static_cast<std::size_t>(i[c]);
      s.j = static_cast<std::size_t>(j[c]);
      s.image = Eigen::Vector3i(image[3 * c], image[3 * c + 1], image[3 * c + 2]);
      s.tangential_displacement = displacement[c];
      s.tangential_force = tangential[c];
      s.normal_force = normal[c];
      s.tangential_stiffness = stiffness[c];
    }
  }
  if (detail::has_link(at, "loading")) {
    Hid loading_group = detail::open_group(at, "loading");
    const H5Location loading{loading_group.get(), at.file, at.path + "/loading"};
    std::vector<hsize_t> dims{3, 3};
    state.imposed_stress = matrix_of(detail::read_doubles(loading, "imposed_stress", dims));
    state.strain = matrix_of(detail::read_doubles(loading, "strain", dims));
    if (detail::has_link(loading, "cell_rate")) {
      state.cell_rate = matrix_of(detail::read_doubles(loading, "cell_rate", dims));
      require_finite(rows_of(state.cell_rate), loading.where("cell_rate"));
    }
  }
  if (detail::has_link(at, "run")) {
    Hid run = detail::open_group(at, "run");
    const std::string run_where = where + "/run";
    for (const std::string& name : detail::attribute_names(run.get())) {
      if (detail::is_string_attribute(run.get(), name))
        state.run_texts[name] = detail::read_string_attribute(run.get(), name, run_where);
      else
        state.run_numbers[name] = detail::read_double_attribute(run.get(), name, run_where);
    }
  }
  return state;
}

/// Opens a file and checks its root attributes; returns the number of states.
std::size_t open_checked(const std::string& path, Hid& file) {
  GRANET_REQUIRE(H5Fis_hdf5(path.c_str()) > 0, path + ": not an HDF5 file (or cannot be opened)");
  file = Hid(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT));
  GRANET_REQUIRE(file.valid(), path + ": cannot open HDF5 file (truncated or corrupt?)");
  const std::string where = path + ": /";
  GRANET_REQUIRE(detail::has_attribute(file.get(), "format") &&
                     detail::read_string_attribute(file.get(), "format", where) == "granet",
                 where + ": attribute 'format' is not \"granet\": not a granet HDF5 file");
  const long long version = detail::read_int_attribute(file.get(), "schema_version", where);
  GRANET_REQUIRE(version == granet_hdf5_schema_version,
                 where + ": schema_version " + std::to_string(version) + " is not supported (this granet reads " +
                     std::to_string(granet_hdf5_schema_version) + ")");
  const long long n_states = detail::read_int_attribute(file.get(), "n_states", where);
  GRANET_REQUIRE(n_states > 0, where + ": n_states must be positive");
  const H5Location root{file.get(), path, "/"};
  Hid states = detail::open_group(root, "states");
  return static_cast<std::size_t>(n_states);
}

}  // namespace

void write_granet_hdf5(const std::string& path, const std::vector<PackingState>& states) {
  GRANET_REQUIRE(!states.empty(), path + ": nothing to write (no states)");
  write_atomically(path, [&](const std::string& temporary) {
    detail::QuietHdf5Errors quiet;
    Hid file(H5Fcreate(temporary.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT));
    GRANET_REQUIRE(file.valid(), temporary + ": cannot create HDF5 file");
    detail::write_attribute(file.get(), "format", std::string("granet"));
    detail::write_attribute(file.get(), "schema_version", static_cast<long long>(granet_hdf5_schema_version));
    detail::write_attribute(file.get(), "granet_version", std::string(version_string));
    detail::write_attribute(file.get(), "n_states", static_cast<long long>(states.size()));
    const H5Location root{file.get(), path, "/"};
    Hid states_group = detail::create_group(root, "states");
    const H5Location at{states_group.get(), path, "/states"};
    for (std::size_t k = 0; k < states.size(); ++k) write_state(at, k, states[k]);
    GRANET_REQUIRE(H5Fflush(file.get(), H5F_SCOPE_GLOBAL) >= 0, temporary + ": flush failed");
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
  return open_checked(path, file);
}

PackingState read_granet_hdf5_state(const std::string& path, long index) {
  detail::QuietHdf5Errors quiet;
  Hid file;
  const long n_states = static_cast<long>(open_checked(path, file));
  const long k = index < 0 ? n_states + index : index;
  GRANET_REQUIRE(k >= 0 && k < n_states, path + ": state " + std::to_string(index) + " requested, the file has " +
                                             std::to_string(n_states) + " state(s)");
  const H5Location root{file.get(), path, "/"};
  Hid states_group = detail::open_group(root, "states");
  return read_state(H5Location{states_group.get(), path, "/states"}, static_cast<std::size_t>(k));
}

std::vector<PackingState> read_granet_hdf5(const std::string& path) {
  detail::QuietHdf5Errors quiet;
  Hid file;
  const std::size_t n_states = open_checked(path, file);
  const H5Location root{file.get(), path, "/"};
  Hid states_group = detail::open_group(root, "states");
  const H5Location at{states_group.get(), path, "/states"};
  std::vector<PackingState> states;
  states.reserve(n_states);
  for (std::size_t k = 0; k < n_states; ++k) states.push_back(read_state(at, k));
  return states;
}

}  // namespace granet
