include(granetTesting)

add_library(granet_test_support STATIC support/scratch.cpp)
target_include_directories(granet_test_support PUBLIC support)
target_link_libraries(granet_test_support PUBLIC GTest::gtest granet::core MPI::MPI_CXX)
add_library(granet_gtest_mpi_main STATIC support/gtest_mpi_main.cpp)
target_link_libraries(granet_gtest_mpi_main PUBLIC GTest::gtest MPI::MPI_CXX)
add_library(granet_gtest_trilinos_main STATIC support/gtest_trilinos_main.cpp)
target_link_libraries(granet_gtest_trilinos_main PUBLIC GTest::gtest MPI::MPI_CXX granet::solvers)

set(GRANET_TEST_DATA_DIR ${CMAKE_CURRENT_SOURCE_DIR}/data)

granet_add_gtest(NAME core_tests NP 1 2
  SOURCES unit/core/test_cell.cpp
          unit/core/test_cell_list.cpp
          unit/core/test_equilibrium_measures.cpp
          unit/core/test_hertz_mindlin.cpp
          unit/core/test_plain_text.cpp
          unit/core/test_lammps_dump.cpp
          unit/core/test_granet_hdf5.cpp
          unit/core/test_stored_contacts_read.cpp
          unit/core/test_replicate.cpp
  LIBS granet::core HDF5::HDF5 MPI::MPI_CXX)
target_compile_definitions(core_tests PRIVATE GRANET_TEST_DATA_DIR="${GRANET_TEST_DATA_DIR}")

granet_add_gtest(NAME dynamics_tests NP 1 2
  SOURCES unit/dynamics/test_tangential_law.cpp
          unit/dynamics/test_contact_force.cpp
          unit/dynamics/test_collision.cpp
          unit/dynamics/test_periodicity.cpp
          unit/dynamics/test_cell_control.cpp
          unit/dynamics/test_checkpoint.cpp
          unit/dynamics/test_run_record.cpp
          unit/dynamics/test_blow_up.cpp
          unit/dynamics/test_sliding_counts.cpp
          unit/dynamics/test_minimisation.cpp
  LIBS granet::dynamics)

# The protocols are serial DEM runs of seconds each: one rank, the two families of states in
# two processes that ctest runs side by side.
add_executable(preparation_tests unit/dynamics/test_preparation.cpp unit/dynamics/test_preparation_stages.cpp
  unit/dynamics/test_protocol_checkpoints.cpp)
target_link_libraries(preparation_tests PRIVATE granet::dynamics granet::network granet_test_support
  granet_gtest_mpi_main granet_warnings)
add_test(NAME preparation_isotropic COMMAND preparation_tests
  --gtest_filter=PreparationIsotropic.*:Preparation.*:OedometricPath.*)
# The fingerprints of the stage tables go with the shorter family.
add_test(NAME preparation_oedometric COMMAND preparation_tests --gtest_filter=PreparationOedometric.*:PreparationStages.*)
add_test(NAME protocol_checkpoints COMMAND preparation_tests --gtest_filter=ProtocolCheckpoints.*)
set_tests_properties(preparation_isotropic preparation_oedometric protocol_checkpoints PROPERTIES
  ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT 600)

granet_add_gtest(NAME network_tests NP 1 2 3
  SOURCES unit/network/test_contacts.cpp
          unit/network/test_state_summary.cpp
          unit/network/test_structural_projector.cpp
          unit/network/test_network_part.cpp
          unit/network/test_grain_part.cpp
  LIBS granet::network)
target_compile_definitions(network_tests PRIVATE GRANET_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/regression")

# The layout of the unknowns and the block assembler: private to network/, tested through
# its private headers.
granet_add_gtest(NAME layout_tests NP 1 2 MAIN granet_gtest_trilinos_main
  SOURCES unit/network/test_dof_layout.cpp
  LIBS granet::network granet::trilinos)
target_include_directories(layout_tests PRIVATE ${PROJECT_SOURCE_DIR}/network/src)

granet_add_gtest(NAME solver_tests NP 1 2 MAIN granet_gtest_trilinos_main
  SOURCES unit/solvers/test_elastic_system.cpp
          unit/solvers/test_moduli.cpp
          unit/solvers/test_elastic_analysis.cpp
          unit/solvers/test_estimates.cpp
          unit/solvers/test_rank_agreement.cpp
          unit/solvers/test_solver_choice.cpp
  LIBS granet::solvers granet::trilinos)

# The multigrid path's near-null space and structural reduction: private to solvers/, tested
# through its private headers on a stored packing of the regression set.
granet_add_gtest(NAME multigrid_tests NP 1 2 MAIN granet_gtest_trilinos_main
  SOURCES unit/solvers/test_multigrid_modes.cpp
          unit/solvers/test_network_parts.cpp
  LIBS granet::solvers granet::trilinos)
target_include_directories(multigrid_tests PRIVATE ${PROJECT_SOURCE_DIR}/solvers/src)
target_compile_definitions(multigrid_tests PRIVATE GRANET_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/regression")

# The estimates on small DEM states made in the test (seconds of DEM): one rank for the DEM,
# the moduli on MPI_COMM_WORLD.
granet_add_gtest(NAME estimates_dem_tests NP 1 MAIN granet_gtest_trilinos_main
  SOURCES unit/solvers/test_estimates_dem.cpp
  LIBS granet::dynamics granet::solvers)

granet_add_gtest(NAME modes_tests NP 1 2 MAIN granet_gtest_trilinos_main
  SOURCES unit/solvers/test_modes.cpp
  LIBS granet::solvers granet::trilinos)
# The preconditioner's near-null space (solvers/src/rigid_body_modes.hpp) is checked on A.
target_include_directories(modes_tests PRIVATE ${PROJECT_SOURCE_DIR}/solvers/src)

# The DEM against the stiffness-matrix method. One rank: the probe is serial, and the moduli
# are computed on MPI_COMM_SELF.
granet_add_gtest(NAME integration_tests NP 1 MAIN granet_gtest_trilinos_main
  SOURCES integration/test_probe_vs_moduli.cpp
          integration/test_contact_kernel.cpp
          integration/test_equilibrium_agreement.cpp
  LIBS granet::dynamics granet::solvers)

add_subdirectory(apps)
if(GRANET_BUILD_PYTHON)
  add_subdirectory(python)
endif()
add_subdirectory(downstream)
add_subdirectory(regression)

add_test(NAME tests_declare_their_processors
  COMMAND ${CMAKE_COMMAND} -DCTEST=${CMAKE_CTEST_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR}
          -P ${CMAKE_CURRENT_SOURCE_DIR}/check_processors.cmake)
