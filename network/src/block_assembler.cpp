#include "block_assembler.hpp"

#include <Tpetra_CrsGraph.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include <algorithm>
#include <stdexcept>

namespace granet::network {
namespace {

using GO = tpetra::GlobalOrdinal;

bool is_listed(const std::vector<long long>& sorted, long long dof) {
  return std::binary_search(sorted.begin(), sorted.end(), dof);
}

/// For each of this rank's nodes, in order, the nodes its rows couple to: itself, when a
/// touching contact does, and the other node of each such contact; ascending, unique.
std::vector<std::vector<std::size_t>> column_nodes(const DofLayout& layout, const std::vector<ContactNodes>& contacts) {
  const NodeRange owned = layout.owned_nodes();
  std::vector<std::vector<std::size_t>> columns(owned.size());
  for (const std::size_t c : layout.touching_contacts()) {
    const ContactNodes& nodes = contacts[c];
    for (const auto& [row, other] : {std::pair{nodes.i, nodes.j}, std::pair{nodes.j, nodes.i}}) {
      if (!owned.contains(row)) continue;
      auto& list = columns[row - owned.begin];
      list.push_back(row);
      list.push_back(other);
    }
  }
  for (auto& list : columns) {
    std::sort(list.begin(), list.end());
    list.erase(std::unique(list.begin(), list.end()), list.end());
  }
  return columns;
}

/// The fill-complete graph on `map` (rows: the dofs of this rank's nodes, in order; `columns`
/// the nodes each node's rows couple to), fixed dofs reduced to their diagonal.
Teuchos::RCP<tpetra::CrsGraph> block_graph(const Teuchos::RCP<const tpetra::Map>& map, const DofLayout& layout,
                                           const std::vector<std::vector<std::size_t>>& columns,
                                           const std::vector<long long>& fixed) {
  const int p = layout.dofs_per_node();
  const NodeRange owned = layout.owned_nodes();
  std::vector<std::vector<GO>> row_columns(owned.size());
  Teuchos::Array<std::size_t> counts(owned.size() * static_cast<std::size_t>(p), 0);
  for (std::size_t r = 0; r < owned.size(); ++r) {
    for (const std::size_t node : columns[r])
      for (int k = 0; k < p; ++k)
        if (!is_listed(fixed, layout.dof(node, k))) row_columns[r].push_back(layout.dof(node, k));
    for (int k = 0; k < p; ++k)
      counts[r * p + k] = is_listed(fixed, layout.dof(owned.begin + r, k)) ? 1 : row_columns[r].size();
  }
  auto graph = Teuchos::rcp(new tpetra::CrsGraph(map, counts()));
  for (std::size_t r = 0; r < owned.size(); ++r)
    for (int k = 0; k < p; ++k) {
      const GO row = layout.dof(owned.begin + r, k);
      if (is_listed(fixed, row)) {
        graph->insertGlobalIndices(row, Teuchos::tuple<GO>(row));  // a fixed row holds its diagonal
      } else if (!row_columns[r].empty()) {
        graph->insertGlobalIndices(row, Teuchos::ArrayView<const GO>(row_columns[r]));
      }
    }
  graph->fillComplete(map, map);
  return graph;
}

}  // namespace

BlockAssembler::BlockAssembler(const tpetra::CommPtr& comm, const DofLayout& layout,
                               const std::vector<ContactNodes>& contacts, std::vector<long long> fixed_dofs)
    : layout_(layout), maps_(build_dof_maps(comm, layout)), fixed_(std::move(fixed_dofs)) {
  std::sort(fixed_.begin(), fixed_.end());
  fixed_.erase(std::unique(fixed_.begin(), fixed_.end()), fixed_.end());
  build_graph(contacts);
  owned_ = Teuchos::rcp(new tpetra::CrsMatrix(graph_));
  begin_fill();
  end_fill(0.0);
}

BlockAssembler::~BlockAssembler() = default;

bool BlockAssembler::is_fixed(long long dof) const { return is_listed(fixed_, dof); }

void BlockAssembler::build_graph(const std::vector<ContactNodes>& contacts) {
  graph_ = block_graph(maps_.owned, layout_, column_nodes(layout_, contacts), fixed_);
  // Local indices of each touching contact's dofs, so that a fill needs no global lookups.
  const int p = layout_.dofs_per_node();
  const auto row_map = graph_->getRowMap();
  const auto column_map = graph_->getColMap();
  contact_rows_.clear();
  contact_columns_.clear();
  for (const std::size_t c : layout_.touching_contacts())
    for (const std::size_t node : {contacts[c].i, contacts[c].j})
      for (int k = 0; k < p; ++k) {
        const GO dof = layout_.dof(node, k);
        const bool fixed = is_fixed(dof);
        contact_rows_.push_back(fixed || !layout_.owns_node(node) ? -1 : row_map->getLocalElement(dof));
        contact_columns_.push_back(fixed ? -1 : column_map->getLocalElement(dof));
      }
}

void BlockAssembler::begin_fill() {
  if (filling_) throw std::logic_error("BlockAssembler: begin_fill() twice without end_fill()");
  owned_->resumeFill();
  owned_->setAllToScalar(0.0);
  filling_ = true;
}

void BlockAssembler::add(std::size_t contact, const Eigen::Ref<const Eigen::MatrixXd>& block) {
  const auto& touching = layout_.touching_contacts();
  const auto at = std::lower_bound(touching.begin(), touching.end(), contact);
  if (!filling_ || at == touching.end() || *at != contact)
    throw std::logic_error("BlockAssembler: add() of a contact not touching this rank's nodes, or outside a fill");
  const int width = 2 * layout_.dofs_per_node();
  if (block.rows() != width || block.cols() != width) throw std::logic_error("BlockAssembler: block of the wrong size");
  const std::size_t first = static_cast<std::size_t>(at - touching.begin()) * static_cast<std::size_t>(width);
  const int* rows = contact_rows_.data() + first;
  const int* columns = contact_columns_.data() + first;
  std::vector<int> kept_columns;
  std::vector<double> values;
  kept_columns.reserve(width);
  values.reserve(width);
  for (int r = 0; r < width; ++r) {
    if (rows[r] < 0) continue;
    kept_columns.clear();
    values.clear();
    for (int k = 0; k < width; ++k)
      if (columns[k] >= 0) {
        kept_columns.push_back(columns[k]);
        values.push_back(block(r, k));
      }
    owned_->sumIntoLocalValues(rows[r], static_cast<int>(values.size()), values.data(), kept_columns.data(), false);
  }
}

void BlockAssembler::end_fill(double fixed_diagonal) {
  if (!filling_) throw std::logic_error("BlockAssembler: end_fill() without begin_fill()");
  for (const long long dof : fixed_)
    if (layout_.owns_node(static_cast<std::size_t>(dof / layout_.dofs_per_node())))
      owned_->sumIntoGlobalValues(dof, Teuchos::tuple<GO>(dof), Teuchos::tuple<double>(fixed_diagonal));
  owned_->fillComplete(maps_.owned, maps_.owned);
  filling_ = false;
}

}  // namespace granet::network
