# The package tests: install granet into a scratch prefix, move the prefix (an installed
# package must not depend on where it was installed, nor on the build machine's paths), then
# build and run a tiny project that finds it with find_package(granet) and computes moduli, as
# another solver would. The scratch folder is removed at the end.
set(GRANET_TEST_PACKAGE_DIR ${CMAKE_BINARY_DIR}/test-package)
set(GRANET_TEST_PREFIX ${GRANET_TEST_PACKAGE_DIR}/installed)
set(GRANET_TEST_MOVED_PREFIX ${GRANET_TEST_PACKAGE_DIR}/moved)
set(DOWNSTREAM_BUILD ${GRANET_TEST_PACKAGE_DIR}/consumer)
# A sanitized granet needs the sanitizer runtimes in the consumer's link too.
set(consumer_link_flags "")
if(GRANET_SANITIZE)
  set(consumer_link_flags "-fsanitize=address,undefined")
endif()

add_test(NAME install_granet
  COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${CMAKE_BINARY_DIR} -DPREFIX=${GRANET_TEST_PREFIX}
          -DMOVED_PREFIX=${GRANET_TEST_MOVED_PREFIX} -P ${CMAKE_CURRENT_SOURCE_DIR}/install_and_move.cmake)
add_test(NAME installed_package_is_relocatable
  COMMAND ${CMAKE_COMMAND} -DPREFIX=${GRANET_TEST_MOVED_PREFIX} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -DBUILD_DIR=${CMAKE_BINARY_DIR} -P ${CMAKE_CURRENT_SOURCE_DIR}/check_relocatable.cmake)
add_test(NAME downstream_configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${DOWNSTREAM_BUILD}
          -DCMAKE_PREFIX_PATH=${GRANET_TEST_MOVED_PREFIX} -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER} "-DCMAKE_EXE_LINKER_FLAGS=${consumer_link_flags}")
add_test(NAME downstream_build COMMAND ${CMAKE_COMMAND} --build ${DOWNSTREAM_BUILD})
add_test(NAME downstream_run COMMAND ${DOWNSTREAM_BUILD}/granet_consumer)
add_test(NAME downstream_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${GRANET_TEST_PACKAGE_DIR})
set_tests_properties(install_granet PROPERTIES FIXTURES_SETUP granet_installed)
set_tests_properties(downstream_clean PROPERTIES FIXTURES_CLEANUP granet_installed)
set_tests_properties(installed_package_is_relocatable PROPERTIES FIXTURES_REQUIRED granet_installed)
set_tests_properties(downstream_configure PROPERTIES FIXTURES_REQUIRED granet_installed FIXTURES_SETUP consumer_configured)
set_tests_properties(downstream_build PROPERTIES FIXTURES_REQUIRED "granet_installed;consumer_configured"
  FIXTURES_SETUP consumer_built)
set_tests_properties(downstream_run PROPERTIES FIXTURES_REQUIRED "granet_installed;consumer_built"
  ENVIRONMENT "${GRANET_MPI_TEST_ENV}")

# A static granet must generate its export too (it did not when a link dependency was in no
# export set). Configuring costs seconds; building and linking a static granet is the CI's
# static leg (.ci/run), too long for the suite.
set(static_configure ${CMAKE_BINARY_DIR}/test-static-configure)
add_test(NAME static_package_generates
  COMMAND ${CMAKE_COMMAND} -S ${PROJECT_SOURCE_DIR} -B ${static_configure} -DBUILD_SHARED_LIBS=OFF
          -DGRANET_BUILD_TESTS=OFF -DGRANET_BUILD_BENCHMARKS=OFF -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}
          -DCMAKE_C_COMPILER=${CMAKE_C_COMPILER})
add_test(NAME static_package_clean COMMAND ${CMAKE_COMMAND} -E rm -rf ${static_configure})
set_tests_properties(static_package_generates PROPERTIES FIXTURES_SETUP static_configured TIMEOUT 300)
set_tests_properties(static_package_clean PROPERTIES FIXTURES_CLEANUP static_configured)
