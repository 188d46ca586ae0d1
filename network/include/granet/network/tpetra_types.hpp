#pragma once
// The Tpetra types granet uses, fixed once. Forward declarations only: including this header
// does not pull in the Tpetra implementation headers (they stay in .cpp files).
#include <Teuchos_RCP.hpp>
#include <Tpetra_CrsGraph_fwd.hpp>
#include <Tpetra_CrsMatrix_fwd.hpp>
#include <Tpetra_Export_fwd.hpp>
#include <Tpetra_Import_fwd.hpp>
#include <Tpetra_Map_fwd.hpp>
#include <Tpetra_MultiVector_fwd.hpp>

namespace Teuchos {
template <class Ordinal>
class Comm;
}

namespace granet::tpetra {

using Map = Tpetra::Map<>;
using LocalOrdinal = int;
using GlobalOrdinal = long long;
using CrsGraph = Tpetra::CrsGraph<>;
using CrsMatrix = Tpetra::CrsMatrix<double>;
using Export = Tpetra::Export<>;
using Import = Tpetra::Import<>;
using MultiVector = Tpetra::MultiVector<double>;
using Comm = Teuchos::Comm<int>;
using CommPtr = Teuchos::RCP<const Comm>;

}  // namespace granet::tpetra
