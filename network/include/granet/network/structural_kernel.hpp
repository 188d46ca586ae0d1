#pragma once
// The floppy modes a contact network has for structural reasons, and their vectors: the zero
// modes of K~ = G^T Kloc G (at fixed strain) that are explained grain by grain. Trilinos-free.
//   springless    grains without a spring (vibration_network.hpp): 6 zero modes each
//                 (frictionless: 3), outside K~;
//   local modes   a grain that can move while its neighbours stay put: with one frictional
//                 contact, 3 rotations about the contact point; with two, the rotation about
//                 the chord through both contact points (with the matching translation);
//                 found as the null space of the grain's own rows of G, whatever its contacts;
//   translations  the three global translations (fewer only if some direction is already
//                 a local mode of every grain, as across a frictionless chain).
// Vectors are in the coordinates y = S v of the symmetric problem (vibration_network.hpp),
// orthonormal: local modes live on one grain each, translations are orthogonalised against them.
// Zero modes of K~ not in this span are mechanisms (collective floppy modes, found numerically).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_dofs.hpp"
#include "granet/network/vibration_network.hpp"

namespace granet::network {

struct LocalKernel {
  std::size_t node = 0;     ///< in the numbering of ElasticDofs
  std::size_t contacts = 0;  ///< spring contacts of the grain
  Eigen::MatrixXd basis;     ///< dofs_per_grain x dimension, orthonormal columns
};

struct StructuralKernel {
  int dofs_per_grain = 6;
  std::size_t springless = 0;        ///< grains without a spring, outside K~
  std::size_t one_contact = 0;       ///< grains of K~ with exactly one spring contact
  std::size_t two_contact = 0;       ///< ... with exactly two
  std::size_t translations = 0;      ///< independent global translations (3 as a rule)
  std::vector<LocalKernel> local;    ///< grains of K~ with a local zero mode
  /// Orthonormalised translations: one dofs_per_grain x translations block per node, of nodes
  /// [first_node, first_node + size): every node, or a part's own.
  std::vector<Eigen::MatrixXd> translation_blocks;
  std::size_t first_node = 0;

  std::size_t springless_modes() const { return springless * static_cast<std::size_t>(dofs_per_grain); }
  std::size_t local_modes() const;
  /// Zero modes of K~ explained structurally.
  std::size_t in_matrix() const { return translations + local_modes(); }
};

/// `springs` from spring_network(), `dofs` from number_elastic_dofs(packing, springs), `scale`
/// of the nodes dofs holds (dofs_per_grain entries each, from dofs.first_held_node on) from
/// coordinate_scale(). Of a part of the network (network_part.hpp), the local modes and
/// translation blocks of its own nodes only, with the counts and the translations of the
/// whole; local_modes() then counts this rank's. Collective for a part.
StructuralKernel structural_kernel(const Packing& packing, const ContactNetwork& springs, const ElasticDofs& dofs,
                                   const VibrationOptions& options, const std::vector<double>& scale);

}  // namespace granet::network

namespace granet::network {

/// v <- (I - Q Q^T) v for the structural kernel Q, using its structure: local modes act on one
/// grain each, translations need three dot products. O(unknowns) per vector, where a dense Q
/// would cost O(unknowns x kernel dimension). Works on a block of whole grains, nodes
/// [first_node, end_node), the rows of one MPI rank: `translation_dots` gives this block's part of
/// T^T v, which the caller sums over the ranks before `remove_translations`.
class StructuralProjector {
public:
  explicit StructuralProjector(const StructuralKernel& kernel);
  std::size_t translations() const { return kernel_.translations; }
  /// v: the block's rows, node-major.
  void remove_local_modes(std::size_t first_node, std::size_t end_node, double* v) const;
  void translation_dots(std::size_t first_node, std::size_t end_node, const double* v, double* dots) const;
  void remove_translations(std::size_t first_node, std::size_t end_node, const double* coefficients, double* v) const;

private:
  const StructuralKernel& kernel_;
  std::vector<long long> local_of_node_;  ///< index into kernel.local, or -1
};

}  // namespace granet::network
