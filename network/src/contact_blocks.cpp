#include "contact_blocks.hpp"

namespace granet::network {

ContactBlocks contact_blocks(const Packing& packing, const ContactNetwork& network, const ElasticDofs& dofs,
                             const ContactLawOptions& contact_law) {
  ContactBlocks out;
  out.stiffness = backbone_stiffnesses(packing, network, contact_law);
  const std::size_t nb = network.backbone.size();
  out.blocks.reserve(nb);
  out.nodes.resize(nb);
  for (std::size_t b = 0; b < nb; ++b) {
    const Contact& c = network.contacts[network.backbone[b]];
    out.blocks.push_back(rigidity_block(c, 0.5 * packing.diameter[c.i], 0.5 * packing.diameter[c.j]));
    out.nodes[b] = {static_cast<std::size_t>(dofs.node_of_grain[c.i]), static_cast<std::size_t>(dofs.node_of_grain[c.j])};
  }
  return out;
}

}  // namespace granet::network
