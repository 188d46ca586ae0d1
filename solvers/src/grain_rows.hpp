#pragma once
// Private to solvers/. A grain's six rows of a matrix as 6x6 blocks by column grain: the form in
// which the multigrid path changes the unknowns grain by grain (structural_reduction.hpp,
// block_scaling.hpp). Each rank's rows must be whole grains, six consecutive rows each.
#include <array>
#include <vector>

#include <Eigen/Core>

#include "granet/network/tpetra_types.hpp"

namespace granet::solvers::detail {

class GrainRows {
public:
  using Matrix6 = Eigen::Matrix<double, 6, 6>;
  struct Block {
    long long node;                             ///< the column grain
    Matrix6 values;                             ///< zero where the graph has no entry
    Eigen::Matrix<bool, 6, 6> present;          ///< which entries the graph holds
    std::array<tpetra::LocalOrdinal, 6> local_column;  ///< of each component, -1 if in none of the rows
  };

  /// Reads the six rows from local row `first` (6 g for the rank's grain g); the storage is
  /// reused from grain to grain, so one GrainRows serves a whole loop without allocating.
  void read(const tpetra::CrsMatrix& a, tpetra::LocalOrdinal first);
  /// The grain of these rows.
  long long node() const { return node_; }
  std::vector<Block>& blocks() { return blocks_; }
  const std::vector<Block>& blocks() const { return blocks_; }
  /// Writes the blocks' values into the same rows of `a`, fill-active and with the graph and
  /// column map of the matrix read. A value where the graph has no entry must be zero: checked,
  /// since it could not be stored.
  void write(tpetra::CrsMatrix& a);

private:
  tpetra::LocalOrdinal first_ = 0;
  long long node_ = -1;
  std::vector<Block> blocks_;
  std::array<std::vector<std::size_t>, 6> block_of_entry_;  ///< per row, each entry's block
  std::vector<double> values_;
};

}  // namespace granet::solvers::detail
