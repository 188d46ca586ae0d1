#pragma once
// Private to network/: the per-contact data the assemblers share.
#include <vector>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/contact_stiffness.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/rigidity_block.hpp"

namespace granet::network {

/// The rigidity block, local stiffness and two nodes of every backbone contact, in the order
/// of network.backbone.
struct ContactBlocks {
  std::vector<RigidityBlock> blocks;
  std::vector<ContactStiffness> stiffness;
  std::vector<ContactNodes> nodes;
};

ContactBlocks contact_blocks(const Packing& packing, const ContactNetwork& network, const ElasticDofs& dofs,
                             const ContactLawOptions& contact_law);

}  // namespace granet::network
