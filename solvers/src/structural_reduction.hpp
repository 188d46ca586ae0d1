#pragma once
// Private to solvers/. The local zero modes of K~ (the spins of two-coordinated grains, and any
// other mode of one grain that its contacts do not see: network/structural_kernel.hpp) taken out
// of the system before an iterative solve. Per affected grain an orthogonal 6x6 change of basis
// Q = [N | R] puts the m kernel directions N first; in the new basis K~' = Q^T K~ Q has zero rows
// and columns for them, which are replaced by a decoupled diagonal entry (as the grounded
// translations are), so K~' is non-singular wherever the structure explains the kernel. The
// right-hand side gets no component on N (the local modes do not couple to strain) and the
// solution x = Q y none either. Nodes without a local mode keep Q = I and cost nothing.
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "granet/core/packing.hpp"
#include "granet/network/contact_network.hpp"
#include "granet/network/elastic_system.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::solvers::detail {

class StructuralReduction {
public:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  /// The local kernel of every backbone grain (replicated on every rank of the whole network;
  /// of a part of it, a rank's own grains' and its neighbours', imported from their owners). The
  /// grounded grain keeps Q = I: with its translations fixed it has no local mode. Collective.
  StructuralReduction(const Packing& packing, const network::ContactNetwork& network, const network::ElasticSystem& system);

  std::size_t removed_modes() const { return removed_; }
  /// K~' = Q^T K~ Q with the kernel rows and columns decoupled; same graph and maps as K~.
  Teuchos::RCP<tpetra::CrsMatrix> reduce(const tpetra::CrsMatrix& k_tilde) const;
  /// v <- Q^T v, then the kernel components set to zero (right-hand sides, near-null vectors).
  void to_reduced(tpetra::MultiVector& v) const;
  /// v <- Q v (solutions back to u, theta).
  void from_reduced(tpetra::MultiVector& v) const;
  /// Whether component k of `node` is a decoupled kernel direction.
  bool is_removed(std::size_t node, int component) const;

private:
  /// A grain's Q and how many of its columns span its kernel.
  struct NodeBasis {
    std::size_t node = 0;
    Matrix6 q;
    int kernel_size = 0;
  };

  const NodeBasis* basis_of(std::size_t node) const;  ///< null for Q = I
  const Matrix6* basis(std::size_t node) const;       ///< Q, or null for Q = I
  void transform(tpetra::MultiVector& v, bool transpose) const;
  void add_basis(std::size_t node, const Matrix6& q, int kernel_size);
  void import_neighbour_bases(const network::ElasticSystem& system);

  std::size_t first_node_ = 0;
  /// The grains with a basis (this rank's and its neighbours', a few in a hundred), ascending
  /// by node once built: none of the whole network's size is held on each rank.
  std::vector<NodeBasis> bases_;
  std::size_t removed_ = 0;  ///< of the whole network
};

}  // namespace granet::solvers::detail
