#pragma once
// The 6x6 matrices of granet: moduli tensors and the strain blocks of the stiffness matrix, in
// Voigt order 11, 22, 33, 23, 31, 12 with engineering shear strains (docs/conventions.md).
#include <Eigen/Core>

namespace granet {

using Matrix6 = Eigen::Matrix<double, 6, 6>;

}  // namespace granet
