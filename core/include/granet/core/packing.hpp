#pragma once
// The data model: a periodic packing of spheres, optionally with its contact state.
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "granet/core/cell.hpp"
#include "granet/core/material.hpp"

namespace granet {

/// A contact as stored with a state (by the DEM, or read from a file): grains i and j
/// (indices into the packing's arrays), the image shift of j (branch vector
/// r_ij = x_j + h image - x_i), and its mechanical state. Forces are those exerted by i on j.
struct StoredContact {
  std::size_t i = 0;
  std::size_t j = 0;
  Eigen::Vector3i image = Eigen::Vector3i::Zero();
  Eigen::Vector3d tangential_displacement = Eigen::Vector3d::Zero();  ///< [m]
  double normal_force = 0.0;                                          ///< F_N [N]
  Eigen::Vector3d tangential_force = Eigen::Vector3d::Zero();         ///< F_T [N]
  /// K_T at which F_T was last updated [N/m] (a DEM's history, needed to resume it exactly);
  /// 0 when unknown.
  double tangential_stiffness = 0.0;
};

/// N spheres in a periodic cell. All per-grain arrays have n_grains() entries, except
/// `reported_force`, which is empty unless the source file carried per-grain net forces.
struct Packing {
  Cell cell;
  Material material;
  std::vector<std::int64_t> id;               ///< user-visible grain ids, unique
  std::vector<Eigen::Vector3d> position;      ///< centres [m]
  std::vector<double> diameter;               ///< [m]
  std::vector<Eigen::Vector3d> velocity;      ///< [m/s]
  std::vector<Eigen::Vector3d> angular_velocity;  ///< [rad/s]
  std::vector<Eigen::Vector3d> reported_force;    ///< net force per grain from the file [N]
  bool has_contacts = false;                  ///< whether `contacts` was stored
  std::vector<StoredContact> contacts;
  /// Empty when `contacts` holds every stored contact. When a reader kept only the stored
  /// contacts that touch some grains (ReadOptions::keep_contacts_of: an MPI rank's part of a
  /// large packing), one flag per grain, those grains; such a packing cannot be written or run.
  std::vector<bool> contacts_kept_for;

  std::size_t n_grains() const { return position.size(); }
  /// Appends a grain at rest.
  void add_grain(std::int64_t grain_id, const Eigen::Vector3d& centre, double grain_diameter);
  /// Checks sizes, finiteness, positive diameters, unique ids, contact indices and the
  /// material; throws InputError with `source` as the location prefix. A packing holding grains
  /// [first_grain, ...) of a larger one (a reader's rows) names its grains by their numbers in
  /// that one.
  void validate(const std::string& source = "packing", std::size_t first_grain = 0) const;
  bool holds_every_stored_contact() const { return contacts_kept_for.empty(); }
  /// Throws InputError naming `what` (the operation) unless the packing holds every stored
  /// contact: writing or running a packing read in part would lose the contacts left out.
  void require_every_stored_contact(const std::string& what) const;
  /// Maps every centre into the cell, the stored contacts' images following their grains;
  /// returns how many grains were moved. With `shifts`, each grain's move in cell vectors
  /// (x' = x + h shift), for contacts read afterwards (shift_images).
  std::size_t wrap_into_cell(std::vector<Eigen::Vector3i>* shifts = nullptr);
};

/// Moves the images of `contacts` with grains moved by `shifts` (Packing::wrap_into_cell), so that
/// every branch vector r_ij = x_j + h image - x_i is unchanged; nothing when `shifts` is empty.
void shift_images(std::vector<StoredContact>& contacts, const std::vector<Eigen::Vector3i>& shifts);

/// One state along a loading path, as the granet HDF5 format stores it.
struct PackingState {
  Packing packing;
  std::string label;
  std::int64_t step = 0;
  double time = 0.0;
  /// Imposed stress [Pa]; NaN entries are components not imposed (strain-controlled).
  Eigen::Matrix3d imposed_stress = Eigen::Matrix3d::Constant(std::numeric_limits<double>::quiet_NaN());
  /// Cumulated strain of the cell from the path's start (compression positive).
  Eigen::Matrix3d strain = Eigen::Matrix3d::Zero();
  /// Velocity gradient of the cell, L = (dh/dt) h^-1 [1/s]; zero for a state at rest.
  Eigen::Matrix3d cell_rate = Eigen::Matrix3d::Zero();
  /// Named numbers and texts of the run that produced the state: engine parameters, the
  /// equilibrium criteria and whether they were met, checkpoint data. Stored as attributes of
  /// the state's `run` group; granet never requires them to read a packing.
  std::map<std::string, double> run_numbers;
  std::map<std::string, std::string> run_texts;
  /// Named integers that a double would round (a 64-bit random seed): stored exactly, as
  /// unsigned 64-bit attributes of `run`.
  std::map<std::string, std::uint64_t> run_integers;
};

}  // namespace granet
