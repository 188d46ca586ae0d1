#include "granet/network/matrix_export.hpp"

#include <MatrixMarket_Tpetra.hpp>
#include <TpetraExt_MatrixMatrix.hpp>
#include <Tpetra_CrsMatrix.hpp>
#include <Tpetra_Map.hpp>

#include <filesystem>
#include <fstream>

#include "granet/core/error.hpp"
#include "granet/core/packing_io.hpp"
#include "contact_blocks.hpp"

namespace granet::network {

RigidityMatrices build_rigidity_matrices(const tpetra::CommPtr& comm, const Packing& packing,
                                         const ContactNetwork& network, const ContactLawOptions& contact_law) {
  using GO = tpetra::GlobalOrdinal;
  // The rows of G are the backbone's contacts by index: every contact, once.
  GRANET_ASSERT(network.holds_every_contact(), "matrix export: needs the whole network, not a part");
  RigidityMatrices out;
  out.dofs = number_elastic_dofs(packing, network);
  const ElasticDofs& dofs = out.dofs;
  const ContactBlocks contacts = contact_blocks(packing, network, dofs, contact_law);
  const DofLayout layout(dofs.n_nodes(), 6, comm->getRank(), comm->getSize(), contacts.nodes);
  const auto invalid = Teuchos::OrdinalTraits<Tpetra::global_size_t>::invalid();

  // Rows of G: 3 per contact, on the rank that owns the contact; columns: the owned grain DOFs
  // of the layout, then the six strains on rank 0.
  std::vector<GO> contact_rows;
  for (const std::size_t b : layout.owned_contacts())
    for (int k = 0; k < 3; ++k) contact_rows.push_back(static_cast<GO>(3 * b + k));
  std::vector<GO> dof_ids = layout.owned_dofs();
  const GO strain0 = static_cast<GO>(dofs.n_dofs());
  if (comm->getRank() == 0)
    for (int k = 0; k < 6; ++k) dof_ids.push_back(strain0 + k);
  out.contact_map = Teuchos::rcp(new tpetra::Map(invalid, Teuchos::ArrayView<const GO>(contact_rows), GO(0), comm));
  out.dof_map = Teuchos::rcp(new tpetra::Map(invalid, Teuchos::ArrayView<const GO>(dof_ids), GO(0), comm));

  out.rigidity = Teuchos::rcp(new tpetra::CrsMatrix(out.contact_map, 18));
  out.local_stiffness = Teuchos::rcp(new tpetra::CrsMatrix(out.contact_map, 1));
  for (const std::size_t b : layout.owned_contacts()) {
    const RigidityBlock& g = contacts.blocks[b];
    std::array<GO, 18> columns;
    for (int k = 0; k < 6; ++k) {
      columns[k] = layout.dof(contacts.nodes[b].i, k);
      columns[6 + k] = layout.dof(contacts.nodes[b].j, k);
      columns[12 + k] = strain0 + k;
    }
    const double local[3] = {contacts.stiffness[b].normal, contacts.stiffness[b].tangential,
                             contacts.stiffness[b].tangential};
    for (int r = 0; r < 3; ++r) {
      const GO row = static_cast<GO>(3 * b + r);
      std::array<double, 18> values;
      for (int k = 0; k < 12; ++k) values[k] = g.grains(r, k);
      for (int k = 0; k < 6; ++k) values[12 + k] = g.strain(r, k);
      out.rigidity->insertGlobalValues(row, Teuchos::ArrayView<const GO>(columns.data(), 18),
                                       Teuchos::ArrayView<const double>(values.data(), 18));
      out.local_stiffness->insertGlobalValues(row, Teuchos::tuple<GO>(row), Teuchos::tuple<double>(local[r]));
    }
  }
  out.rigidity->fillComplete(out.dof_map, out.contact_map);
  out.local_stiffness->fillComplete();
  // K = G^T (Kloc G), two sparse products.
  tpetra::CrsMatrix kg(out.contact_map, 0);
  Tpetra::MatrixMatrix::Multiply(*out.local_stiffness, false, *out.rigidity, false, kg);
  out.stiffness = Teuchos::rcp(new tpetra::CrsMatrix(out.dof_map, 0));
  Tpetra::MatrixMatrix::Multiply(*out.rigidity, true, kg, false, *out.stiffness);
  return out;
}

void write_matrices(const std::string& directory, const RigidityMatrices& matrices, const Packing& packing) {
  using Writer = Tpetra::MatrixMarket::Writer<tpetra::CrsMatrix>;
  const auto comm = matrices.rigidity->getComm();
  int ok = 1;
  if (comm->getRank() == 0) {
    std::error_code error;
    std::filesystem::create_directories(directory, error);
    ok = error ? 0 : 1;
  }
  Teuchos::broadcast(*comm, 0, &ok);
  GRANET_CHECK_IO(ok, directory + ": cannot create the output directory");
  // Tpetra's writer writes in place; write to temporaries and rename, so each file is atomic.
  auto write = [&](const std::string& name, const Teuchos::RCP<tpetra::CrsMatrix>& matrix, const std::string& what) {
    const std::string path = directory + "/" + name;
    const std::string temporary = path + ".tmp";
    Writer::writeSparseFile(temporary, matrix, name, what, false);
    // The rename is rank 0's alone; its failure must stop every rank before the next write.
    std::error_code renamed;
    if (comm->getRank() == 0) std::filesystem::rename(temporary, path, renamed);
    int moved = renamed ? 0 : 1;
    Teuchos::broadcast(*comm, 0, &moved);
    GRANET_CHECK_IO(moved, path + ": cannot write: " + (renamed ? renamed.message() : "the rename failed on rank 0"));
  };
  write("G.mtx", matrices.rigidity, "rigidity matrix G (seed eq. A3); rows: 3 per contact (n, t1, t2)");
  write("Kloc.mtx", matrices.local_stiffness, "local stiffness (seed eq. A2), diag(K_N, K_T, K_T) per contact");
  write("K.mtx", matrices.stiffness, "stiffness matrix K = G^T Kloc G (seed eq. A6)");
  if (comm->getRank() == 0) {
    write_atomically(directory + "/dofs.txt", [&](const std::string& temporary) {
      std::ofstream out(temporary);
      out << "# column (1-based, as in the .mtx files) -> grain id and component; then the six Voigt strains\n";
      out << "# components: ux uy uz (m), thetax thetay thetaz (rad); strains e11 e22 e33 g23 g31 g12\n";
      const char* names[6] = {"ux", "uy", "uz", "thetax", "thetay", "thetaz"};
      for (std::size_t node = 0; node < matrices.dofs.n_nodes(); ++node)
        for (int k = 0; k < 6; ++k)
          out << matrices.dofs.dof(node, k) + 1 << ' ' << packing.id[matrices.dofs.grain_of_node[node]] << ' ' << names[k]
              << '\n';
      const char* strains[6] = {"e11", "e22", "e33", "g23", "g31", "g12"};
      for (int k = 0; k < 6; ++k) out << matrices.dofs.n_dofs() + k + 1 << " strain " << strains[k] << '\n';
    });
  }
}

}  // namespace granet::network
