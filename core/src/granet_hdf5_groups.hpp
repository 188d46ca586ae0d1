#pragma once
// The groups of one state of the granet HDF5 format (docs/hdf5_schema.md), a write/read pair
// each; granet_hdf5_format.cpp puts them together into states and files. Private to core.
#include "granet/core/packing.hpp"
#include "granet/core/packing_io.hpp"
#include "hdf5_handles.hpp"

namespace granet::detail {

// Each pair takes the state's group. Readers check shapes and finiteness and name the HDF5
// path of what is wrong.

/// material/: attributes youngs_modulus, poisson_ratio, friction, density (optional group:
/// without it the material stays as it is).
void write_material(const H5Location& state, const Material& material);
void read_material(const H5Location& state, Material& material);

/// cell_vectors (rows are the cell vectors) and cell_origin.
void write_cell(const H5Location& state, const Cell& cell);
Cell read_cell(const H5Location& state);

/// grains/: id, position, diameter, velocity, angular_velocity (optional on read: zero), force
/// (optional).
void write_grains(const H5Location& state, const Packing& packing);
/// The grains, or with `rows` only those rows (HDF5 hyperslabs); returns how many the state stores.
std::size_t read_grains(const H5Location& state, Packing& packing, const RowRange* rows = nullptr);

/// contacts/ (when the packing has its contact state; needs the grains read first).
void write_contacts(const H5Location& state, const Packing& packing);
/// Read in blocks of rows, each row checked; with `keep` (one flag per grain), only the contacts
/// that touch a flagged grain are kept. With `held`, `packing` holds only those grains of the
/// state's (keep then required): contacts are kept in their indices, and those joining a flagged
/// grain to one not held are left out, and counted when the flagged grain is the lower; returns
/// that count.
std::size_t read_contacts(const H5Location& state, Packing& packing, const std::vector<bool>* keep = nullptr,
                          const HeldGrains* held = nullptr);

/// loading/: imposed_stress, strain, cell_rate (optional on read: zero).
void write_loading(const H5Location& state, const PackingState& values);
void read_loading(const H5Location& state, PackingState& values);

/// run/: the state's named numbers and texts (when it has any).
void write_run(const H5Location& state, const PackingState& values);
void read_run(const H5Location& state, PackingState& values);

/// results/: created empty with each state; filled by granet_hdf5_results.cpp.
void write_results(const H5Location& state);

/// The group name of state `index` under /states: 000000, 000001, ...
std::string state_name(std::size_t index);
/// Opens a granet file (`access`: H5F_ACC_RDONLY or H5F_ACC_RDWR) and checks its root
/// attributes; returns the number of states.
std::size_t open_checked(const std::string& path, Hid& file, unsigned access = H5F_ACC_RDONLY);

}  // namespace granet::detail
