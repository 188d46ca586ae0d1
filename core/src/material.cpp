#include "granet/core/material.hpp"

#include <cmath>
#include <string>

#include "granet/core/error.hpp"

namespace granet {

void Material::validate() const {
  GRANET_REQUIRE(std::isfinite(youngs_modulus) && youngs_modulus > 0.0,
                 "Young's modulus E must be positive and finite, got " + std::to_string(youngs_modulus));
  GRANET_REQUIRE(std::isfinite(poisson_ratio) && poisson_ratio >= 0.0 && poisson_ratio < 0.5,
                 "Poisson's ratio nu must be in [0, 0.5), got " + std::to_string(poisson_ratio));
  GRANET_REQUIRE(std::isfinite(friction) && friction >= 0.0,
                 "friction coefficient mu must be >= 0 and finite, got " + std::to_string(friction));
  GRANET_REQUIRE(std::isfinite(density) && density > 0.0,
                 "density must be positive and finite, got " + std::to_string(density));
}

}  // namespace granet
