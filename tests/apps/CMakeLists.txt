# Tests of the `granet` command line, run as a user would: through the executable,
# under mpiexec with 1 and 2 ranks. The test binary itself must not initialise MPI: a
# singleton MPI process cannot launch mpiexec.
add_executable(cli_tests test_info_cli.cpp test_moduli_cli.cpp test_relax_cli.cpp test_prepare_cli.cpp
  test_modes_cli.cpp test_checks_cli.cpp test_study_cli.cpp)
target_link_libraries(cli_tests PRIVATE GTest::gtest_main granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json granet_warnings)
target_compile_definitions(cli_tests PRIVATE
  GRANET_EXECUTABLE="$<TARGET_FILE:granet>"
  GRANET_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  GRANET_EXAMPLE_PACKING="${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt")
add_dependencies(cli_tests granet)
add_test(NAME cli_tests COMMAND cli_tests --gtest_filter=-StudyCli.*)
set_tests_properties(cli_tests PROPERTIES ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT 300)
# The study runs the DEM: its own entry, so that ctest -j2 runs it beside the others.
add_test(NAME study_cli COMMAND cli_tests --gtest_filter=StudyCli.*)
set_tests_properties(study_cli PROPERTIES ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT 300)

# tools/plot_study.py makes every figure from a small table (Debian's python3-matplotlib).
include(granetPython)
add_test(NAME plot_study COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_study.py)
set_tests_properties(plot_study PROPERTIES ENVIRONMENT "GRANET_TOOLS=${PROJECT_SOURCE_DIR}/tools" TIMEOUT 300)
