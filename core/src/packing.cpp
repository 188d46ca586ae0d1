#include "granet/core/packing.hpp"

#include <cmath>
#include <unordered_map>

#include "granet/core/error.hpp"

namespace granet {
namespace {

/// How far from the cell a grain may lie before validation calls it a mistake (fractional
/// coordinates; far below the int range of the image counts of Cell::wrap).
constexpr double max_cells_away = 1e6;

}  // namespace

void Packing::add_grain(std::int64_t grain_id, const Eigen::Vector3d& centre, double grain_diameter) {
  id.push_back(grain_id);
  position.push_back(centre);
  diameter.push_back(grain_diameter);
  velocity.push_back(Eigen::Vector3d::Zero());
  angular_velocity.push_back(Eigen::Vector3d::Zero());
}

void Packing::validate(const std::string& source, std::size_t first_grain) const {
  const std::size_t n = n_grains();
  GRANET_REQUIRE(n > 0, source + ": the packing has no grains");
  GRANET_REQUIRE(id.size() == n && diameter.size() == n && velocity.size() == n &&
                     angular_velocity.size() == n,
                 source + ": per-grain arrays have different lengths");
  GRANET_REQUIRE(reported_force.empty() || reported_force.size() == n,
                 source + ": per-grain forces do not match the number of grains");
  GRANET_REQUIRE(contacts_kept_for.empty() || contacts_kept_for.size() == n,
                 source + ": the grains whose contacts were kept do not match the number of grains");
  try {
    material.validate();
  } catch (const InputError& e) {
    throw InputError(source + ": material: " + e.what());
  }
  std::unordered_map<std::int64_t, std::size_t> seen;
  seen.reserve(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::string grain = source + ": grain " + std::to_string(id[k]);
    GRANET_REQUIRE(position[k].allFinite(), grain + ": position is not finite");
    // Wrapping counts whole cells in an int; a grain this far out is a unit or cell mistake.
    const double cells_away = cell.to_fractional(position[k]).cwiseAbs().maxCoeff();
    GRANET_REQUIRE(cells_away < max_cells_away, grain + ": position lies " + std::to_string(cells_away) +
                                                    " cell lengths from the cell (wrong units, or the wrong cell?)");
    GRANET_REQUIRE(std::isfinite(diameter[k]) && diameter[k] > 0.0,
                   grain + ": diameter must be positive and finite");
    GRANET_REQUIRE(velocity[k].allFinite() && angular_velocity[k].allFinite(),
                   grain + ": velocity is not finite");
    GRANET_REQUIRE(reported_force.empty() || reported_force[k].allFinite(),
                   grain + ": force is not finite");
    const auto [it, inserted] = seen.emplace(id[k], k);
    GRANET_REQUIRE(inserted, grain + ": duplicate id (also grain number " + std::to_string(first_grain + it->second + 1) + ")");
  }
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    const StoredContact& contact = contacts[c];
    const std::string where = source + ": contact " + std::to_string(c);
    GRANET_REQUIRE(contact.i < n && contact.j < n && contact.i != contact.j,
                   where + ": grain indices must be distinct and below " + std::to_string(n));
    GRANET_REQUIRE(contact.tangential_displacement.allFinite() && std::isfinite(contact.normal_force) &&
                       contact.tangential_force.allFinite(),
                   where + ": contact state is not finite");
  }
}

void Packing::require_every_stored_contact(const std::string& what) const {
  GRANET_REQUIRE(holds_every_stored_contact(), what + ": the packing holds only part of its stored contacts (read for "
                                                      "one MPI rank's part of the network); read it whole");
}

std::size_t Packing::wrap_into_cell(std::vector<Eigen::Vector3i>* shifts) {
  std::vector<Eigen::Vector3i> shift;
  std::size_t moved = 0;
  for (std::size_t k = 0; k < n_grains(); ++k) {
    if (!cell.contains(position[k])) {
      if (shift.empty()) shift.assign(n_grains(), Eigen::Vector3i::Zero());
      position[k] = cell.wrap(position[k], &shift[k]);
      ++moved;
    }
  }
  shift_images(contacts, shift);
  if (shifts) *shifts = std::move(shift);
  return moved;
}

void shift_images(std::vector<StoredContact>& contacts, const std::vector<Eigen::Vector3i>& shifts) {
  // Moving grain k by h s_k changes the branch vector r_ij = x_j + h image - x_i unless the
  // stored image shifts follow: image' = image + s_i - s_j.
  if (shifts.empty()) return;
  for (auto& contact : contacts) contact.image += shifts[contact.i] - shifts[contact.j];
}

}  // namespace granet
