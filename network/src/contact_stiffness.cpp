#include "granet/network/contact_stiffness.hpp"

#include <cmath>

#include "granet/core/error.hpp"
#include "granet/core/hertz_mindlin.hpp"

namespace granet::network {

ContactLaw parse_contact_law(const std::string& name) {
  if (name == "hertz") return ContactLaw::hertz;
  if (name == "linear") return ContactLaw::linear;
  throw InputError("contact law: unknown name '" + name + "' (expected hertz or linear)");
}

std::string contact_law_name(ContactLaw law) { return law == ContactLaw::hertz ? "hertz" : "linear"; }

ContactStiffness hertz_stiffness(const HertzMindlinLaw& law, const Contact& contact) {
  const ContactResponse response = law.respond(contact.contact_diameter, contact.overlap);
  return {response.normal_stiffness, response.tangential_stiffness};
}

std::vector<ContactStiffness> backbone_stiffnesses(const Packing& packing, const ContactNetwork& network,
                                                   const ContactLawOptions& options) {
  const HertzMindlinLaw law(packing.material);
  std::vector<ContactStiffness> stiffness(network.backbone.size());
  double sums[2] = {0.0, 0.0};  // K_N, contacts: of a part, those it counts, over the ranks
  for (std::size_t b = 0; b < network.backbone.size(); ++b) {
    stiffness[b] = hertz_stiffness(law, network.contacts[network.backbone[b]]);
    if (!network.counts(network.backbone[b])) continue;
    sums[0] += stiffness[b].normal;
    sums[1] += 1.0;
  }
  if (options.law == ContactLaw::hertz) return stiffness;
  // Collective for a part, whether or not K_N is given, so that every rank takes this step.
  sum_over_parts(network, sums, 2);
  const double uniform = options.linear_normal_stiffness.value_or(sums[1] == 0.0 ? 0.0 : sums[0] / sums[1]);
  GRANET_REQUIRE(std::isfinite(uniform) && uniform > 0.0, "linear contact law: K_N must be positive");
  for (auto& s : stiffness) s = {uniform, law.tangential_stiffness(uniform)};
  return stiffness;
}

}  // namespace granet::network
