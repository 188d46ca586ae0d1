#pragma once
// A packing from numpy arrays: shapes, finiteness and signs checked field by field, so that a
// bad array is a ValueError that names it (docs/python.md).
#include <optional>
#include <string>

#include <pybind11/numpy.h>

#include "granet/core/packing_io.hpp"

namespace granet::python {

namespace py = pybind11;
using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
using Integers = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

/// The arrays of a packing as given from Python; optional ones are absent (None).
struct PackingArrays {
  Doubles positions;  ///< (N, 3) [m]
  Doubles diameters;  ///< (N,) [m]
  Doubles cell;       ///< (3, 3): rows are the cell vectors [m]
  std::optional<Doubles> origin;             ///< (3,), default 0
  std::optional<Integers> ids;               ///< (N,), default 0..N-1
  std::optional<Doubles> velocities;         ///< (N, 3)
  std::optional<Doubles> angular_velocities; ///< (N, 3)
  std::optional<Integers> contacts;          ///< (M, 2) grain indices i, j
  std::optional<Doubles> tangential_forces;  ///< (M, 3), exerted by i on j [N]
  std::optional<Doubles> normal_forces;      ///< (M,) [N]
  std::optional<Integers> images;            ///< (M, 3), default the minimum image
  Material material;
};

/// The packing, validated (Packing::validate) and wrapped into its cell, with the reader's
/// notes. Throws py::value_error naming the field for bad arrays.
ReadResult packing_from_arrays(const PackingArrays& arrays, const std::string& name);

}  // namespace granet::python
