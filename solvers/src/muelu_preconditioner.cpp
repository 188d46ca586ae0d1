// MueLu in a translation unit of its own: its headers are the heaviest granet includes.
#include <MueLu_CreateTpetraPreconditioner.hpp>
#include <Tpetra_CrsMatrix.hpp>

#include "granet/network/tpetra_types.hpp"

namespace granet::solvers {

Teuchos::RCP<Tpetra::Operator<double>> make_muelu_preconditioner(const Teuchos::RCP<const tpetra::CrsMatrix>& matrix,
                                                                  Teuchos::ParameterList& parameters) {
  Teuchos::RCP<Tpetra::Operator<double>> op = Teuchos::rcp_const_cast<tpetra::CrsMatrix>(matrix);
  return MueLu::CreateTpetraPreconditioner(op, parameters);
}

}  // namespace granet::solvers
