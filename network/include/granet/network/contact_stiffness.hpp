#pragma once
// Contact stiffnesses of the backbone for the stiffness-matrix method.
#include <optional>
#include <string>
#include <vector>

#include "granet/core/hertz_mindlin.hpp"
#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"

namespace granet::network {

/// `hertz`: K_N of seed eq. (2) at each contact's overlap. `linear`: one K_N for every contact
/// (the seed's Sec. VI.B.2 comparison). Both use K_T = alpha_T K_N (eq. 3).
enum class ContactLaw { hertz, linear };

/// "hertz" or "linear"; throws InputError otherwise.
ContactLaw parse_contact_law(const std::string& name);
std::string contact_law_name(ContactLaw law);

struct ContactLawOptions {
  ContactLaw law = ContactLaw::hertz;
  /// K_N of the linear law [N/m]; default: the backbone mean of the Hertz K_N.
  std::optional<double> linear_normal_stiffness;
};

struct ContactStiffness {
  double normal = 0.0;      ///< K_N [N/m]
  double tangential = 0.0;  ///< K_T [N/m]
};

/// K_N and K_T of one contact under the Hertz law, from the kernel the DEM uses.
ContactStiffness hertz_stiffness(const HertzMindlinLaw& law, const Contact& contact);

/// One entry per backbone contact, in the order of network.backbone.
std::vector<ContactStiffness> backbone_stiffnesses(const Packing& packing, const ContactNetwork& network,
                                                   const ContactLawOptions& options);

}  // namespace granet::network
