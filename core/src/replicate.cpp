#include "granet/core/replicate.hpp"

#include <algorithm>

#include "granet/core/error.hpp"

namespace granet {
namespace {

/// floor(a / n) for n > 0: the whole replicas an image shift crosses.
int floor_div(int a, int n) { return a >= 0 ? a / n : -((-a + n - 1) / n); }

}  // namespace

Packing replicate(const Packing& cell, const std::array<int, 3>& times) {
  cell.require_every_stored_contact("replicate");
  for (int d = 0; d < 3; ++d)
    GRANET_REQUIRE(times[d] >= 1, "replicate: --times must be three positive integers, got " + std::to_string(times[d]));
  const std::size_t n = cell.n_grains();
  for (std::size_t k = 0; k < n; ++k)
    GRANET_REQUIRE(cell.cell.contains(cell.position[k]),
                   "replicate: grain " + std::to_string(cell.id[k]) + " lies outside the cell");
  const std::size_t copies = static_cast<std::size_t>(times[0]) * times[1] * times[2];
  const Eigen::Matrix3d& h = cell.cell.h();
  Eigen::Matrix3d big = h;
  for (int d = 0; d < 3; ++d) big.col(d) *= times[d];

  Packing out;
  out.cell = Cell(big, cell.cell.origin());
  out.material = cell.material;
  out.has_contacts = cell.has_contacts;
  const std::int64_t id_stride = n == 0 ? 1 : *std::max_element(cell.id.begin(), cell.id.end()) + 1;
  auto copy_index = [&](const Eigen::Vector3i& p) {
    return static_cast<std::size_t>(p[0] + times[0] * (p[1] + times[1] * p[2]));
  };
  out.id.reserve(n * copies);
  out.position.reserve(n * copies);
  Eigen::Vector3i p;
  for (p[2] = 0; p[2] < times[2]; ++p[2])
    for (p[1] = 0; p[1] < times[1]; ++p[1])
      for (p[0] = 0; p[0] < times[0]; ++p[0]) {
        const auto copy = static_cast<std::int64_t>(copy_index(p));
        const Eigen::Vector3d shift = h * p.cast<double>();
        for (std::size_t k = 0; k < n; ++k) {
          out.id.push_back(cell.id[k] + copy * id_stride);
          out.position.push_back(cell.position[k] + shift);
          out.diameter.push_back(cell.diameter[k]);
          out.velocity.push_back(cell.velocity[k]);
          out.angular_velocity.push_back(cell.angular_velocity[k]);
          if (!cell.reported_force.empty()) out.reported_force.push_back(cell.reported_force[k]);
        }
      }
  // Contact (i, j, image) of copy p joins copy p of i to the copy q = (p + image) mod n of j,
  // across the big cell's boundary by the image floor((p + image) / n).
  out.contacts.reserve(cell.contacts.size() * copies);
  for (p[2] = 0; p[2] < times[2]; ++p[2])
    for (p[1] = 0; p[1] < times[1]; ++p[1])
      for (p[0] = 0; p[0] < times[0]; ++p[0])
        for (const StoredContact& c : cell.contacts) {
          StoredContact r = c;
          Eigen::Vector3i q;
          for (int d = 0; d < 3; ++d) {
            const int shifted = p[d] + c.image[d];
            r.image[d] = floor_div(shifted, times[d]);
            q[d] = shifted - r.image[d] * times[d];
          }
          r.i = c.i + n * copy_index(p);
          r.j = c.j + n * copy_index(q);
          out.contacts.push_back(r);
        }
  return out;
}

}  // namespace granet
