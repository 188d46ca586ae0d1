#include "granet/solvers/trilinos_session.hpp"

#include <Tpetra_Core.hpp>

namespace granet::solvers {

TrilinosSession::TrilinosSession(int* argc, char*** argv) { Tpetra::initialize(argc, argv); }

TrilinosSession::~TrilinosSession() { Tpetra::finalize(); }

}  // namespace granet::solvers
