#pragma once
// The springs of the vibration problem K~ v = omega^2 M v (docs/modes.md) and the grains'
// inertia. Trilinos-free. Which contacts act as springs:
//   backbone  the force-carrying network, the same K~ as the moduli (default);
//   all       every overlapping pair, so that grains with one contact keep their spring.
// Grains without a spring ("springless": with `backbone` the rattlers of core/rattlers.hpp, with
// `all` the isolated grains, which touch nothing) are left out of the matrix: their rows would
// be zero, and their 6 (frictionless: 3) zero modes are counted exactly instead.
#include <cstddef>
#include <string>
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/network/elastic_dofs.hpp"

namespace granet::network {

enum class SpringSet { backbone, all };

/// "backbone" or "all"; throws InputError otherwise.
SpringSet parse_spring_set(const std::string& name);
std::string spring_set_name(SpringSet set);

struct VibrationOptions {
  SpringSet springs = SpringSet::backbone;
  /// Normal springs only (K_T = 0). The rotations then carry no stiffness at all and are left
  /// out: 3 unknowns (translations) per grain instead of 6.
  bool frictionless = false;
  /// K~ v = omega^2 M v (true) or the plain stiffness problem K~ v = lambda v (false).
  bool mass_weighted = true;
  ContactLawOptions contact_law;
};

/// A copy of `network` whose `backbone` lists the spring contacts. Its `is_rattler` and
/// `n_rattlers` then flag and count the springless grains: the rattlers for `backbone`, the
/// isolated grains for `all` (not rattlers: the rattler rule is not applied).
ContactNetwork spring_network(const ContactNetwork& network, SpringSet set);

/// Unknowns per grain: 6 (u, theta), or 3 (u) when frictionless.
inline int dofs_per_grain(bool frictionless) { return frictionless ? 3 : 6; }

/// The coordinate scaling y = S v of the symmetric problem A y = lambda y, A = S^-1 K~ S^-1:
/// S = M^(1/2) (sqrt of the mass, or of the moment of inertia, per unknown) when mass-weighted,
/// 1 otherwise. One entry per unknown, node-major in the order of `dofs`.
std::vector<double> coordinate_scale(const Packing& packing, const ElasticDofs& dofs, const VibrationOptions& options);

}  // namespace granet::network
