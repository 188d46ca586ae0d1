# Tests of the `granet` command line, run as a user would: through the executable,
# under mpiexec with 1 and 2 ranks (granet_add_cli_test, cmake/granetTesting.cmake).
granet_add_cli_test(NAME cli_tests
  SOURCES test_info_cli.cpp test_moduli_cli.cpp test_relax_cli.cpp test_prepare_cli.cpp
          test_modes_cli.cpp test_checks_cli.cpp
  LIBS granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json
  DEFINITIONS GRANET_EXAMPLE_PACKING="${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt")
# The errors (docs/errors.md) in their own process, beside the others under ctest -j, so that
# neither entry comes near its timeout on a loaded machine.
granet_add_cli_test(NAME cli_errors SOURCES test_errors_cli.cpp
  LIBS granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json
  DEFINITIONS GRANET_EXAMPLE_PACKING="${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt")
# The study runs the DEM: its own entry, so that ctest -j2 runs it beside the others.
granet_add_cli_test(NAME study_cli SOURCES test_study_cli.cpp
  LIBS granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json)
# `granet replicate` and the multigrid solver: two small DEM preparations and multigrid solves
# of their replicas on 1 and 2 ranks, minutes; its own entry for the same reason. With the
# multigrid path's errors.
granet_add_cli_test(NAME replicate_cli SOURCES test_replicate_cli.cpp test_multigrid_errors_cli.cpp
  LIBS granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json
  DEFINITIONS GRANET_REGRESSION_DIR="${PROJECT_SOURCE_DIR}/tests/regression")
set_tests_properties(replicate_cli PROPERTIES TIMEOUT 600)

# prepare and compress killed (SIGKILL) and resumed: DEM runs of seconds, their own entry.
granet_add_cli_test(NAME cli_checkpoints SOURCES test_checkpoints_cli.cpp
  LIBS granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json)

# tools/plot_study.py makes every figure from a small table (Debian's python3-matplotlib).
include(granetPython)
add_test(NAME plot_study COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
  ${CMAKE_CURRENT_SOURCE_DIR}/test_plot_study.py)
set_tests_properties(plot_study PROPERTIES ENVIRONMENT "GRANET_TOOLS=${PROJECT_SOURCE_DIR}/tools" TIMEOUT 300)
