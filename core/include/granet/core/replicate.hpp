#pragma once
// A periodic packing repeated n1 x n2 x n3 times along its cell vectors: the same grains in
// every copy, the cell vectors multiplied, and the stored contacts (with their tangential
// displacements and forces) carried over to the copies, so that the replica is in the same
// mechanical state as its cell. Its moduli are exactly the cell's (the strain is periodic on
// either cell) and its spectrum contains the cell's.
#include <array>

#include "granet/core/packing.hpp"

namespace granet {

/// Copy p = (p1, p2, p3) of grain k is grain k + N (p1 + n1 (p2 + n2 p3)), at x_k + h p, with
/// id k-th id + copy * (max id + 1) (ids stay unique). Requires every n_d >= 1 and the centres
/// inside the cell (read_packing wraps them). Throws InputError otherwise.
Packing replicate(const Packing& cell, const std::array<int, 3>& times);

}  // namespace granet
