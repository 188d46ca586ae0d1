// The groups of a granet HDF5 state, a write/read pair each (granet_hdf5_groups.hpp).
#include "granet_hdf5_groups.hpp"

#include <algorithm>
#include <cmath>

#include "granet/core/error.hpp"

namespace granet::detail {
namespace {

/// A group held open, with its location for the datasets inside it.
struct Group {
  Hid hid;
  H5Location at;
};

Group create(const H5Location& parent, const std::string& name) {
  Hid hid = create_group(parent, name);
  const hid_t id = hid.get();
  return {std::move(hid), H5Location{id, parent.file, parent.path + "/" + name}};
}

Group open(const H5Location& parent, const std::string& name) {
  Hid hid = open_group(parent, name);
  const hid_t id = hid.get();
  return {std::move(hid), H5Location{id, parent.file, parent.path + "/" + name}};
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

void require_finite(const std::vector<double>& values, const std::string& where) {
  for (double v : values) GRANET_REQUIRE(std::isfinite(v), where + ": contains a non-finite value");
}

std::vector<Eigen::Vector3d> read_vector_rows(const H5Location& at, const std::string& name, hsize_t n, RowRange rows,
                                              const std::string& which_rows) {
  std::vector<hsize_t> dims{n, 3};
  const auto values = read_double_rows(at, name, dims, rows);
  require_finite(values, at.where(name) + which_rows);
  return unflatten(values);
}

}  // namespace

// ---- material/ -------------------------------------------------------------------------------

void write_material(const H5Location& state, const Material& material) {
  const Group g = create(state, "material");
  write_attribute(g.hid.get(), "youngs_modulus", material.youngs_modulus);
  write_attribute(g.hid.get(), "poisson_ratio", material.poisson_ratio);
  write_attribute(g.hid.get(), "friction", material.friction);
  write_attribute(g.hid.get(), "density", material.density);
}

void read_material(const H5Location& state, Material& material) {
  if (!has_link(state, "material")) return;
  const Group g = open(state, "material");
  const std::string where = g.at.file + ": " + g.at.path;
  material.youngs_modulus = read_double_attribute(g.hid.get(), "youngs_modulus", where);
  material.poisson_ratio = read_double_attribute(g.hid.get(), "poisson_ratio", where);
  material.friction = read_double_attribute(g.hid.get(), "friction", where);
  material.density = read_double_attribute(g.hid.get(), "density", where);
}

// ---- cell_vectors, cell_origin ---------------------------------------------------------------

void write_cell(const H5Location& state, const Cell& cell) {
  // Cell vectors are stored as rows (row k = vector a_k), the usual convention of LAMMPS/ASE.
  write_doubles(state, "cell_vectors", rows_of(cell.h().transpose()).data(), {3, 3});
  write_doubles(state, "cell_origin", cell.origin().data(), {3});
}

Cell read_cell(const H5Location& state) {
  std::vector<hsize_t> d33{3, 3}, d3{3};
  const auto rows = read_doubles(state, "cell_vectors", d33);
  const auto origin = read_doubles(state, "cell_origin", d3);
  require_finite(rows, state.where("cell_vectors"));
  require_finite(origin, state.where("cell_origin"));
  try {
    return Cell(matrix_of(rows).transpose(), Eigen::Vector3d(origin[0], origin[1], origin[2]));
  } catch (const InputError& e) {
    throw InputError(state.where("cell_vectors") + ": " + e.what());
  }
}

// ---- grains/ ---------------------------------------------------------------------------------

void write_grains(const H5Location& state, const Packing& p) {
  const Group g = create(state, "grains");
  const hsize_t n = p.n_grains();
  const std::vector<long long> ids(p.id.begin(), p.id.end());
  write_int64s(g.at, "id", ids.data(), {n});
  write_doubles(g.at, "position", flatten(p.position).data(), {n, 3});
  write_doubles(g.at, "diameter", p.diameter.data(), {n});
  write_doubles(g.at, "velocity", flatten(p.velocity).data(), {n, 3});
  write_doubles(g.at, "angular_velocity", flatten(p.angular_velocity).data(), {n, 3});
  if (!p.reported_force.empty()) write_doubles(g.at, "force", flatten(p.reported_force).data(), {n, 3});
}

std::size_t read_grains(const H5Location& state, Packing& p, const RowRange* only) {
  const Group g = open(state, "grains");
  const H5Location& grains = g.at;
  std::vector<hsize_t> dn{0};
  read_int64_rows(grains, "id", dn, {0, 0});
  const hsize_t n = dn[0];
  GRANET_REQUIRE(n > 0, grains.where("id") + ": no grains");
  const RowRange rows = only ? *only : RowRange{0, n};
  GRANET_ASSERT(rows.first <= n && rows.count <= n - rows.first, "read_grains: rows outside the grains");
  // The rows, for the messages of the checks on whole datasets.
  const std::string in_rows = only ? " (grains " + std::to_string(rows.first) + " to " +
                                         std::to_string(rows.first + rows.count - 1) + ")"
                                   : "";
  std::vector<hsize_t> d1{n};
  const auto ids = read_int64_rows(grains, "id", d1, rows);
  p.id.assign(ids.begin(), ids.end());
  p.position = read_vector_rows(grains, "position", n, rows, in_rows);
  p.diameter = read_double_rows(grains, "diameter", d1, rows);
  require_finite(p.diameter, grains.where("diameter") + in_rows);
  for (std::size_t k = 0; k < rows.count; ++k)
    GRANET_REQUIRE(p.diameter[k] > 0.0, grains.where("diameter") + ": entry " + std::to_string(rows.first + k) +
                                            " is not positive");
  const std::vector<Eigen::Vector3d> zero(rows.count, Eigen::Vector3d::Zero());
  p.velocity = has_link(grains, "velocity") ? read_vector_rows(grains, "velocity", n, rows, in_rows) : zero;
  p.angular_velocity =
      has_link(grains, "angular_velocity") ? read_vector_rows(grains, "angular_velocity", n, rows, in_rows) : zero;
  if (has_link(grains, "force")) p.reported_force = read_vector_rows(grains, "force", n, rows, in_rows);
  return static_cast<std::size_t>(n);
}

// ---- contacts/ -------------------------------------------------------------------------------

void write_contacts(const H5Location& state, const Packing& p) {
  if (!p.has_contacts) return;
  const Group g = create(state, "contacts");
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
  write_int64s(g.at, "i", i.data(), {nc});
  write_int64s(g.at, "j", j.data(), {nc});
  write_int32s(g.at, "image", image.data(), {nc, 3});
  write_doubles(g.at, "tangential_displacement", flatten(displacement).data(), {nc, 3});
  write_doubles(g.at, "normal_force", normal.data(), {nc});
  write_doubles(g.at, "tangential_force", flatten(tangential).data(), {nc, 3});
  write_doubles(g.at, "tangential_stiffness", stiffness.data(), {nc});
}

std::size_t read_contacts(const H5Location& state, Packing& p, const std::vector<bool>* keep, const HeldGrains* held) {
  if (!has_link(state, "contacts")) return 0;
  const Group g = open(state, "contacts");
  const H5Location& contacts = g.at;
  GRANET_ASSERT(!held || (keep && held->global->size() == p.n_grains()), "read_contacts: held grains need flags");
  const hsize_t n = held ? held->n_grains : p.n_grains();
  GRANET_ASSERT(!keep || keep->size() == p.n_grains(), "read_contacts: one flag per grain");
  // A held grain's index among the held ones (held->global ascending), or `none`.
  const std::size_t none = p.n_grains();
  const auto local_of = [&](std::size_t grain) {
    if (!held) return grain;
    const auto at = std::lower_bound(held->global->begin(), held->global->end(), grain);
    return at != held->global->end() && *at == grain ? static_cast<std::size_t>(at - held->global->begin()) : none;
  };
  std::size_t far = 0;
  for (const char* name : {"i", "j", "image", "tangential_displacement", "normal_force", "tangential_force"})
    GRANET_REQUIRE(has_link(contacts, name), contacts.where(name) + ": missing dataset");
  std::vector<hsize_t> dc{0};
  read_int64_rows(contacts, "i", dc, {0, 0});
  const hsize_t nc = dc[0];
  const bool has_stiffness = has_link(contacts, "tangential_stiffness");
  p.has_contacts = true;
  p.contacts.clear();
  // Every row when all are kept (nc is bounded by the bytes the file holds, read_dataset checks).
  if (!keep) p.contacts.reserve(nc);
  // In blocks of rows, so that a reader keeping a few of many contacts never holds them all.
  constexpr hsize_t block = hsize_t{1} << 16;
  for (hsize_t first = 0; first < nc; first += block) {
    const RowRange rows{first, std::min(block, nc - first)};
    std::vector<hsize_t> d1{nc}, d3{nc, 3};
    const auto i = read_int64_rows(contacts, "i", d1, rows);
    const auto j = read_int64_rows(contacts, "j", d1, rows);
    const auto image = read_int32_rows(contacts, "image", d3, rows);
    // The block's rows, for the messages of the checks on whole blocks.
    const std::string in_rows = " (contacts " + std::to_string(first) + " to " + std::to_string(first + rows.count - 1) + ")";
    const auto displacement = read_vector_rows(contacts, "tangential_displacement", nc, rows, in_rows);
    const auto tangential = read_vector_rows(contacts, "tangential_force", nc, rows, in_rows);
    const auto normal = read_double_rows(contacts, "normal_force", d1, rows);
    require_finite(normal, contacts.where("normal_force") + in_rows);
    std::vector<double> stiffness(rows.count, 0.0);
    if (has_stiffness) {
      stiffness = read_double_rows(contacts, "tangential_stiffness", d1, rows);
      require_finite(stiffness, contacts.where("tangential_stiffness") + in_rows);
    }
    for (std::size_t r = 0; r < rows.count; ++r) {
      const auto row = [&] { return ": contact " + std::to_string(first + r); };  // for a message only
      GRANET_REQUIRE(i[r] >= 0 && j[r] >= 0 && static_cast<hsize_t>(i[r]) < n && static_cast<hsize_t>(j[r]) < n,
                     contacts.where("i") + row() + " refers to a grain index outside [0, " + std::to_string(n) + ")");
      GRANET_REQUIRE(i[r] != j[r], contacts.where("j") + row() + " joins grain " + std::to_string(i[r]) + " to itself");
      // (Packing::validate checks these too, but of the kept contacts only: every row is checked
      // here so that every reader, whatever it keeps, fails on the same row.)
      StoredContact s;
      s.i = local_of(static_cast<std::size_t>(i[r]));
      s.j = local_of(static_cast<std::size_t>(j[r]));
      const bool keep_i = s.i != none && (!keep || (*keep)[s.i]), keep_j = s.j != none && (!keep || (*keep)[s.j]);
      if (!keep_i && !keep_j) continue;
      if (s.i == none || s.j == none) {
        // Its other grain is not held: counted by the reader that keeps its lower grain.
        if (std::min(i[r], j[r]) == (keep_i ? i[r] : j[r])) ++far;
        continue;
      }
      s.image = Eigen::Vector3i(image[3 * r], image[3 * r + 1], image[3 * r + 2]);
      s.tangential_displacement = displacement[r];
      s.tangential_force = tangential[r];
      s.normal_force = normal[r];
      s.tangential_stiffness = stiffness[r];
      p.contacts.push_back(s);
    }
  }
  // A few of many kept: the vector's doubling would hold up to twice them for the whole run.
  if (keep) p.contacts.shrink_to_fit();
  return far;
}

// ---- loading/ --------------------------------------------------------------------------------

void write_loading(const H5Location& state, const PackingState& values) {
  const Group g = create(state, "loading");
  write_doubles(g.at, "imposed_stress", rows_of(values.imposed_stress).data(), {3, 3});
  write_doubles(g.at, "strain", rows_of(values.strain).data(), {3, 3});
  write_doubles(g.at, "cell_rate", rows_of(values.cell_rate).data(), {3, 3});
}

void read_loading(const H5Location& state, PackingState& values) {
  if (!has_link(state, "loading")) return;
  const Group g = open(state, "loading");
  std::vector<hsize_t> dims{3, 3};
  values.imposed_stress = matrix_of(read_doubles(g.at, "imposed_stress", dims));
  values.strain = matrix_of(read_doubles(g.at, "strain", dims));
  if (has_link(g.at, "cell_rate")) {
    values.cell_rate = matrix_of(read_doubles(g.at, "cell_rate", dims));
    require_finite(rows_of(values.cell_rate), g.at.where("cell_rate"));
  }
}

// ---- run/ ------------------------------------------------------------------------------------

void write_run(const H5Location& state, const PackingState& values) {
  if (values.run_numbers.empty() && values.run_texts.empty() && values.run_integers.empty()) return;
  const Group g = create(state, "run");
  for (const auto& [name, value] : values.run_numbers) write_attribute(g.hid.get(), name, value);
  for (const auto& [name, value] : values.run_texts) write_attribute(g.hid.get(), name, value);
  for (const auto& [name, value] : values.run_integers) write_attribute(g.hid.get(), name, value);
}

void read_run(const H5Location& state, PackingState& values) {
  if (!has_link(state, "run")) return;
  const Group g = open(state, "run");
  const std::string where = g.at.file + ": " + g.at.path;
  for (const std::string& name : attribute_names(g.hid.get())) {
    if (is_string_attribute(g.hid.get(), name))
      values.run_texts[name] = read_string_attribute(g.hid.get(), name, where);
    else if (is_unsigned_attribute(g.hid.get(), name))
      values.run_integers[name] = read_unsigned_attribute(g.hid.get(), name, where);
    else
      values.run_numbers[name] = read_double_attribute(g.hid.get(), name, where);
  }
}

// ---- results/ --------------------------------------------------------------------------------

void write_results(const H5Location& state) {
  create_group(state, "results");  // room for results (moduli, spectra) written later
}

}  // namespace granet::detail
