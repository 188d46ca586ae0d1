#include "packing_arrays.hpp"

#include <cmath>
#include <sstream>

#include "granet/core/error.hpp"

namespace granet::python {
namespace {

std::string shape_of(const py::array& a) {
  std::ostringstream out;
  out << '(';
  for (py::ssize_t d = 0; d < a.ndim(); ++d) out << (d ? ", " : "") << a.shape(d);
  out << (a.ndim() == 1 ? ",)" : ")");
  return out.str();
}

/// Requires shape (rows,) when columns is 0, else (rows, columns); rows < 0: any.
void require_shape(const py::array& a, const char* field, py::ssize_t rows, py::ssize_t columns, const char* expected) {
  const bool ok = a.ndim() == (columns ? 2 : 1) && (rows < 0 || a.shape(0) == rows) && (!columns || a.shape(1) == columns);
  if (!ok) throw py::value_error(std::string(field) + ": expected shape " + expected + ", got " + shape_of(a));
}

template <class T>
void require_finite(const py::array_t<T, py::array::c_style | py::array::forcecast>& a, const char* field) {
  const T* v = a.data();
  const py::ssize_t per_row = a.ndim() == 2 ? a.shape(1) : 1;
  for (py::ssize_t k = 0; k < a.size(); ++k)
    if (!std::isfinite(static_cast<double>(v[k])))
      throw py::value_error(std::string(field) + ": not finite (" + (a.ndim() == 2 ? "row " : "entry ") +
                            std::to_string(k / per_row) + ")");
}

Eigen::Vector3d row3(const Doubles& a, py::ssize_t k) { return {a.at(k, 0), a.at(k, 1), a.at(k, 2)}; }

}  // namespace

ReadResult packing_from_arrays(const PackingArrays& in, const std::string& name) {
  require_shape(in.positions, "positions", -1, 3, "(N, 3)");
  const py::ssize_t n = in.positions.shape(0);
  if (n == 0) throw py::value_error("positions: the packing has no grains");
  require_finite(in.positions, "positions");
  require_shape(in.diameters, "diameters", n, 0, "(N,) with N the number of positions");
  require_finite(in.diameters, "diameters");
  for (py::ssize_t k = 0; k < n; ++k)
    if (!(in.diameters.at(k) > 0.0))
      throw py::value_error("diameters: must be positive (entry " + std::to_string(k) + " is " +
                            std::to_string(in.diameters.at(k)) + ")");
  require_shape(in.cell, "cell", 3, 3, "(3, 3), one cell vector per row");
  require_finite(in.cell, "cell");

  ReadResult result;
  result.format = PackingFormat::automatic;
  Packing& p = result.packing;
  Eigen::Matrix3d h;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) h(b, a) = in.cell.at(a, b);  // Cell's columns are the vectors
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();
  if (in.origin) {
    require_shape(*in.origin, "origin", 3, 0, "(3,)");
    require_finite(*in.origin, "origin");
    origin = {in.origin->at(0), in.origin->at(1), in.origin->at(2)};
  }
  try {
    p.cell = Cell(h, origin);
  } catch (const InputError& e) {
    throw py::value_error(std::string("cell: ") + e.what());
  }
  p.material = in.material;
  if (in.ids) require_shape(*in.ids, "ids", n, 0, "(N,)");
  for (py::ssize_t k = 0; k < n; ++k) p.add_grain(in.ids ? in.ids->at(k) : k, row3(in.positions, k), in.diameters.at(k));
  if (in.velocities) {
    require_shape(*in.velocities, "velocities", n, 3, "(N, 3)");
    require_finite(*in.velocities, "velocities");
    for (py::ssize_t k = 0; k < n; ++k) p.velocity[k] = row3(*in.velocities, k);
  }
  if (in.angular_velocities) {
    require_shape(*in.angular_velocities, "angular_velocities", n, 3, "(N, 3)");
    require_finite(*in.angular_velocities, "angular_velocities");
    for (py::ssize_t k = 0; k < n; ++k) p.angular_velocity[k] = row3(*in.angular_velocities, k);
  }

  if (!in.contacts && (in.tangential_forces || in.normal_forces || in.images))
    throw py::value_error("contacts: tangential_forces, normal_forces and images need the contacts (M, 2)");
  if (in.contacts) {
    require_shape(*in.contacts, "contacts", -1, 2, "(M, 2), grain indices i, j");
    const py::ssize_t m = in.contacts->shape(0);
    if (in.tangential_forces) {
      require_shape(*in.tangential_forces, "tangential_forces", m, 3, "(M, 3) with M the number of contacts");
      require_finite(*in.tangential_forces, "tangential_forces");
    }
    if (in.normal_forces) {
      require_shape(*in.normal_forces, "normal_forces", m, 0, "(M,) with M the number of contacts");
      require_finite(*in.normal_forces, "normal_forces");
    }
    if (in.images) require_shape(*in.images, "images", m, 3, "(M, 3) with M the number of contacts");
    p.has_contacts = true;
    for (py::ssize_t c = 0; c < m; ++c) {
      StoredContact s;
      const std::int64_t i = in.contacts->at(c, 0), j = in.contacts->at(c, 1);
      if (i < 0 || j < 0 || i >= n || j >= n || i == j)
        throw py::value_error("contacts: row " + std::to_string(c) + " (" + std::to_string(i) + ", " + std::to_string(j) +
                              ") is not a pair of distinct grain indices in [0, " + std::to_string(n) + ")");
      s.i = static_cast<std::size_t>(i);
      s.j = static_cast<std::size_t>(j);
      if (in.images) {
        s.image = {static_cast<int>(in.images->at(c, 0)), static_cast<int>(in.images->at(c, 1)),
                   static_cast<int>(in.images->at(c, 2))};
      } else {
        p.cell.min_image(p.position[s.j] - p.position[s.i], &s.image);  // before wrapping, which shifts images
      }
      if (in.tangential_forces) s.tangential_force = row3(*in.tangential_forces, c);
      if (in.normal_forces) s.normal_force = in.normal_forces->at(c);
      p.contacts.push_back(s);
    }
  }
  p.validate(name);  // ids, the material: InputError (a ValueError in Python) naming the field
  const std::size_t moved = p.wrap_into_cell();
  if (moved > 0) result.notes.push_back(std::to_string(moved) + " grain(s) outside the cell were wrapped into it");
  return result;
}

}  // namespace granet::python
