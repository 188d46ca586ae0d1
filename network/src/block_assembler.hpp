#pragma once
// Private to network/: the one assembler of granet's sparse symmetric matrices (K~ of the
// moduli, A of the modes) over a DofLayout, each rank its own rows.
//
// Graph once, values many times. The constructor builds the sparsity of the rank's own rows
// from the block pattern of the contacts touching its nodes (contact i-j couples the dofs of i
// and j: blocks ii, ij, ji, jj; the rank holds every such contact, of the whole network or of
// its part); the graph is then fixed. Each rank sums its rows whole, so nothing is exchanged:
// a row is the same sum, in the same order, on any number of ranks.
//
// Fixed dofs (the grounded translations of the moduli) keep only their diagonal: their rows
// and columns are left out of every contact block, and their owner sets the diagonal.
//
// Fill contract:
//   begin_fill()  the matrix leaves its fill-complete state and every value becomes zero;
//   add()         sums the rows of this rank's nodes of one touching contact's block, 2p x 2p
//                 (p = dofs per node): the dofs of node i, then those of node j, in the order
//                 of the ContactNodes given; every touching contact must be added once;
//   end_fill()    sets the fixed diagonals and calls fillComplete() (domain = range = the
//                 owned map). Collective.
// matrix() is fill-complete before the first begin_fill() (all zeros) and after each
// end_fill(); between the two it must not be applied. Each fill overwrites the last.
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "dof_maps.hpp"
#include "granet/network/dof_layout.hpp"
#include "granet/network/tpetra_types.hpp"

namespace granet::network {

class BlockAssembler {
public:
  /// Collective. `contacts` are every contact's nodes, as given to `layout`.
  BlockAssembler(const tpetra::CommPtr& comm, const DofLayout& layout, const std::vector<ContactNodes>& contacts,
                 std::vector<long long> fixed_dofs = {});
  ~BlockAssembler();
  BlockAssembler(const BlockAssembler&) = delete;
  BlockAssembler& operator=(const BlockAssembler&) = delete;

  void begin_fill();
  /// `contact` indexes the contact list; it must touch this rank's nodes (layout.touching_contacts()).
  void add(std::size_t contact, const Eigen::Ref<const Eigen::MatrixXd>& block);
  void end_fill(double fixed_diagonal = 1.0);

  const DofLayout& layout() const { return layout_; }
  const DofMaps& maps() const { return maps_; }
  /// Owned rows; the same object across fills.
  const Teuchos::RCP<tpetra::CrsMatrix>& matrix() const { return owned_; }
  bool is_fixed(long long dof) const;

private:
  void build_graph(const std::vector<ContactNodes>& contacts);

  DofLayout layout_;
  DofMaps maps_;
  std::vector<long long> fixed_;  ///< ascending
  /// Per touching contact: the local rows and columns of its 2p dofs; -1 for a fixed dof, and
  /// for the rows of another rank's node.
  std::vector<int> contact_rows_, contact_columns_;
  Teuchos::RCP<tpetra::CrsGraph> graph_;
  Teuchos::RCP<tpetra::CrsMatrix> owned_;
  bool filling_ = false;
};

}  // namespace granet::network
