# granet::network — the contact network of a packing (contacts, rattlers, fabric, stress) and
# its stiffness matrices. Only the assembly (dof_maps.cpp, block_assembler.cpp,
# elastic_system.cpp, vibration_system.cpp, matrix_export.cpp) includes Tpetra; the public
# headers use Tpetra's forward declarations (tpetra_types.hpp).
granet_add_module(NAME network
  SOURCES
    src/contact_network.cpp
    src/network_part.cpp
    src/rank_agreement.cpp
    src/state_summary.cpp
    src/physical_checks.cpp
    src/contact_stiffness.cpp
    src/rigidity_block.cpp
    src/grain_partition.cpp
    src/grain_part.cpp
    src/elastic_dofs.cpp
    src/dof_layout.cpp
    src/dof_maps.cpp
    src/contact_blocks.cpp
    src/block_assembler.cpp
    src/elastic_system.cpp
    src/matrix_export.cpp
    src/vibration_network.cpp
    src/structural_kernel.cpp
    src/vibration_system.cpp
  # MPI public: network_part.hpp's interface takes an MPI_Comm.
  PUBLIC_DEPS granet::core granet::trilinos_headers MPI::MPI_CXX
  PRIVATE_DEPS granet::trilinos)
