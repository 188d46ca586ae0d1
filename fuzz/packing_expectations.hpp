#pragma once
// What every accepted packing holds (Packing::validate and wrap_into_cell promise it): the
// fuzz targets of the packing readers check it on each input the reader accepts.
#include <cmath>

#include "fuzz_input.hpp"
#include "granet/core/packing_io.hpp"

namespace granet::fuzz {

inline void expect_valid_packing(const Packing& packing) {
  GRANET_FUZZ_EXPECT(packing.n_grains() > 0);
  GRANET_FUZZ_EXPECT(packing.id.size() == packing.n_grains() && packing.diameter.size() == packing.n_grains() &&
                     packing.velocity.size() == packing.n_grains() &&
                     packing.angular_velocity.size() == packing.n_grains());
  GRANET_FUZZ_EXPECT(packing.cell.volume() > 0.0 && std::isfinite(packing.cell.volume()));
  for (std::size_t k = 0; k < packing.n_grains(); ++k) {
    GRANET_FUZZ_EXPECT(packing.position[k].allFinite() && packing.cell.contains(packing.position[k]));
    GRANET_FUZZ_EXPECT(std::isfinite(packing.diameter[k]) && packing.diameter[k] > 0.0);
  }
  for (const auto& contact : packing.contacts) {
    GRANET_FUZZ_EXPECT(contact.i < packing.n_grains() && contact.j < packing.n_grains() && contact.i != contact.j);
  }
}

}  // namespace granet::fuzz
