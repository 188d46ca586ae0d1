# Regression against stored results of small prepared packings (test_regression.cpp),
# through the granet command on 1 and 2 ranks. Its own main: --regenerate rewrites the
# references (regenerate.sh).
granet_add_cli_test(NAME regression_tests SOURCES test_regression.cpp MAIN GTest::gtest
  LIBS nlohmann_json::nlohmann_json
  DEFINITIONS GRANET_REGRESSION_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
