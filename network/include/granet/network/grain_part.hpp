#pragma once
// A rank's grains of a large packing, read without any rank holding them all: each rank reads
// a block of rows (HDF5 hyperslabs), and the ranks send every grain to the rank whose home
// grain it is (grain_partition.hpp's blocks of the spatial order, the same home sets) and to the
// ranks whose home grains it may touch, their halo. MPI, no Trilinos.
//
//   rows      rank r reads grains [first[r], first[r + 1]) of the file, even_blocks(n, P)
//   home      rank r's block of the spatial order (by bin of SpatialBins, then by index)
//   halo      the other ranks' grains in the bins adjacent to the bins of r's home grains:
//             every grain that may touch one of them (bins at least two largest diameters wide)
//   held      home and halo, in ascending index of the whole packing
#include <cstddef>
#include <string>
#include <vector>

#include <mpi.h>

#include "granet/core/packing.hpp"
#include "granet/core/packing_io.hpp"

namespace granet::network {

struct GrainPart {
  /// The held grains: the packing's cell and material, and per-grain arrays of the held grains
  /// only, in ascending index of the whole packing; validated and wrapped into the cell.
  Packing packing;
  std::vector<std::size_t> global;        ///< each held grain's index in the whole packing
  std::vector<bool> home;                 ///< whether a held grain is one of this rank's
  std::vector<int> owner;                 ///< the rank each held grain is a home grain of
  std::vector<Eigen::Vector3i> shift;     ///< its wrap into the cell: x = x_stored + h shift
  std::size_t n_grains = 0;               ///< of the whole packing
  double largest_diameter = 0.0;          ///< of the whole packing (its SpatialBins')
  /// The halo exchange with another rank: the held home grains it holds as halo (`send`) and the
  /// held halo grains that are its home grains (`receive`), local indices in ascending global
  /// index on both sides.
  struct Neighbour {
    int rank = 0;
    std::vector<std::size_t> send, receive;
  };
  std::vector<Neighbour> neighbours;      ///< ascending rank
  /// Stored contacts of home grains, the lower of the two, to grains not held: too far apart
  /// to touch (stale), and not read (read_stored_contacts_of_part).
  std::size_t n_far_stored_contacts = 0;

  std::size_t n_held() const { return global.size(); }
  /// The local index of grain `global_index` of the whole packing, or n_held() when not held.
  std::size_t local_of(std::size_t global_index) const;
};

/// Checks that the grain ids of every rank's `rows` (grains [first, first + rows.n_grains())
/// of a packing) are unique over all of them: the first grain whose id an earlier grain has is
/// named as Packing::validate names it on the whole packing, with `source`. Collective on
/// `comm`; the InputError is thrown on every rank.
void check_unique_ids(MPI_Comm comm, const Packing& rows, std::size_t first, const std::string& source);

/// The part of this rank from the rows it has read: `rows` holds grains [first, first +
/// rows.n_grains()) of a packing of `n_grains` grains, validated, ids unique over the whole
/// packing (check_unique_ids), and wrapped into the cell (with `shifts` as
/// Packing::wrap_into_cell returned them, empty when none moved); the ranks' rows cover every
/// grain once, in rank order. The rows are let go once sent (pass them moved, for the memory).
/// Collective on `comm`.
GrainPart distribute_grains(MPI_Comm comm, Packing rows, const std::vector<Eigen::Vector3i>& shifts,
                            std::size_t first, std::size_t n_grains);

/// This rank's part of the grains of state `state` (negative from the end) of the granet HDF5
/// file `path`, the material overridden by `material`: each rank reads its block of rows
/// (read_granet_hdf5_grain_rows), checks the ids over all ranks, validates and wraps its rows,
/// and distribute_grains does the rest.
/// `wrapped`, when given, is set to how many grains of the whole packing were wrapped into the
/// cell. Collective; an error on one rank (a bad row, a duplicate id) is thrown on every rank.
GrainPart read_grain_part(MPI_Comm comm, const std::string& path, long state, const MaterialOverride& material,
                          std::size_t* wrapped = nullptr);

/// Reads into `part.packing` the stored contacts of its home grains from state `state` of
/// `path` (the file and state read_grain_part read), in the held grains' indices, their images
/// moved with the wrap of their grains; n_far_stored_contacts counts those left out. Every
/// stored contact is checked, in blocks of rows. Collective; an error is thrown on every rank.
void read_stored_contacts_of_part(MPI_Comm comm, const std::string& path, long state, GrainPart& part);

/// Sets each held halo grain's entry of `values` (one per held grain) to its owner's entry:
/// the halo exchange. Collective.
void exchange_halo(MPI_Comm comm, const GrainPart& part, std::vector<long long>& values);
void exchange_halo(MPI_Comm comm, const GrainPart& part, std::vector<unsigned char>& values);

}  // namespace granet::network
