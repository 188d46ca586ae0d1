// The projector off the structural kernel on a distributed vector: the local modes grain by
// grain on each rank's rows, the translations with one all-reduce of their dot products.
#include <Teuchos_CommHelpers.hpp>
#include <Tpetra_Map.hpp>
#include <Tpetra_MultiVector.hpp>

#include <memory>

#include "eigen_internals.hpp"

namespace granet::solvers::detail {

using MV = tpetra::MultiVector;

Projection structural_projection(const network::VibrationSystem& system, const network::StructuralKernel& kernel) {
  const auto projector = std::make_shared<network::StructuralProjector>(kernel);
  const std::size_t first_node = system.layout.owned_nodes().begin, end_node = system.layout.owned_nodes().end;
  return [projector, first_node, end_node](MV& v) {
    const std::size_t columns = v.getNumVectors(), t = projector->translations();
    std::vector<double> dots(t * columns, 0.0), total(t * columns, 0.0);
    auto view = v.getLocalViewHost(Tpetra::Access::ReadWrite);
    const std::size_t stride = view.extent(1) > 1 ? view.stride(1) : view.extent(0);
    for (std::size_t j = 0; j < columns; ++j) {
      double* column = view.data() + j * stride;
      projector->remove_local_modes(first_node, end_node, column);
      projector->translation_dots(first_node, end_node, column, dots.data() + j * t);
    }
    if (t > 0)
      Teuchos::reduceAll<int, double>(*v.getMap()->getComm(), Teuchos::REDUCE_SUM, static_cast<int>(t * columns), dots.data(),
                                      total.data());
    for (std::size_t j = 0; j < columns; ++j) projector->remove_translations(first_node, end_node, total.data() + j * t, view.data() + j * stride);
  };
}

}  // namespace granet::solvers::detail
