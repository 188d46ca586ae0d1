# Tests of the `granet` command line, run as a user would: through the executable,
# under mpiexec with 1 and 2 ranks (granet_add_cli_test, cmake/granetTesting.cmake).
granet_add_cli_test(NAME cli_tests
  SOURCES test_info_cli.cpp test_moduli_cli.cpp test_relax_cli.cpp test_prepare_cli.cpp
          test_modes_cli.cpp test_checks_cli.cpp test_errors_cli.cpp
  LIBS granet_test_support granet::core granet::solvers nlohmann_json::nlohmann_json
  DEFINITIONS GRANET_EXAMPLE_PACKING="${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt")
