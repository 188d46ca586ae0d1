# Regression against stored results of small prepared packings (test_regression.cpp). Runs
# the granet command, on 1 and 2 ranks: the test process itself does not initialise MPI.
add_executable(regression_tests test_regression.cpp)
target_link_libraries(regression_tests PRIVATE GTest::gtest nlohmann_json::nlohmann_json granet_warnings)
target_include_directories(regression_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)  # cli_runner.hpp
target_compile_definitions(regression_tests PRIVATE
  GRANET_EXECUTABLE="$<TARGET_FILE:granet>"
  GRANET_MPIEXEC="${MPIEXEC_EXECUTABLE}"
  GRANET_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
add_dependencies(regression_tests granet)
add_test(NAME regression COMMAND regression_tests)
set_tests_properties(regression PROPERTIES ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT 300 PROCESSORS 2 LABELS np2)
