#pragma once
// LAMMPS's frame for a periodic cell: a along x, b in the xy plane (an upper-triangular h with
// a positive diagonal, LAMMPS's "restricted triclinic" box with tilts xy, xz, yz). A cell that
// has tilted under shear-stress control (docs/dynamics.md) is general; the writers of the
// LAMMPS dump and of plain text rotate a packing into this frame before writing it.
#include <Eigen/Core>

#include "granet/core/packing.hpp"

namespace granet {

/// h(1,0), h(2,0) and h(2,1) are zero and the diagonal positive.
bool is_lammps_frame(const Cell& cell);

/// The rotation Q with h = Q R, R upper triangular with a positive diagonal (Gram-Schmidt on
/// the cell vectors in order). Exactly the identity when the cell is in LAMMPS's frame already.
Eigen::Matrix3d lammps_frame_rotation(const Cell& cell);

/// The same packing seen in LAMMPS's frame: the cell becomes R, and positions (about the
/// origin), velocities, spins, reported forces and the stored tangential forces and
/// displacements are rotated by Q^T; scalars and images are unchanged. Tensors measured on the
/// result (stress, moduli) are those of the rotated axes. Returned unchanged, bit for bit,
/// when the cell is in that frame already.
Packing in_lammps_frame(const Packing& packing);

}  // namespace granet
