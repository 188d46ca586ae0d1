# Tests of the `granet` command line, run as a user would: through the executable,
# under mpiexec with 1 and 2 ranks. The test binary itself must not initialise MPI: a
# singleton MPI process cannot launch mpiexec.
add_executable(cli_tests test_info_cli.cpp test_moduli_cli.cpp test_relax_cli.cpp test_prepare_cli.cpp
  test_modes_cli.cpp test_checks_cli.cpp test_replicate_cli.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json granet_warnings)
target_compile_definitions(cli_tests PRIVATE
  GRANET_EXECUTABLE="$<TARGET_FILE:granet>"
  GRANET_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  GRANET_EXAMPLE_PACKING="${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt")
add_dependencies(cli_tests granet)
add_test(NAME cli_tests COMMAND cli_tests --gtest_filter=-ReplicateCli.*)
# Two small DEM preparations and multigrid solves of their replicas on 1 and 2 ranks: minutes,
# in a process of its own that ctest runs beside the others.
add_test(NAME replicate_cli_tests COMMAND cli_tests --gtest_filter=ReplicateCli.*)
set_tests_properties(cli_tests PROPERTIES ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT 300)
set_tests_properties(replicate_cli_tests PROPERTIES ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT 600)
