# The install test: install granet into a scratch prefix, then build and run a tiny
# project that finds it with find_package(granet), as another solver would.
set(GRANET_TEST_PREFIX ${CMAKE_BINARY_DIR}/test-install)
set(DOWNSTREAM_BUILD ${CMAKE_BINARY_DIR}/test-downstream)
add_test(NAME install_granet
  COMMAND ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${GRANET_TEST_PREFIX})
add_test(NAME downstream_configure
  COMMAND ${CMAKE_COMMAND} -S ${CMAKE_CURRENT_SOURCE_DIR}/consumer -B ${DOWNSTREAM_BUILD}
          -DCMAKE_PREFIX_PATH=${GRANET_TEST_PREFIX} -DCMAKE_BUILD_TYPE=Release
          -DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER})
add_test(NAME downstream_build COMMAND ${CMAKE_COMMAND} --build ${DOWNSTREAM_BUILD})
add_test(NAME downstream_run COMMAND ${DOWNSTREAM_BUILD}/granet_consumer)
set_tests_properties(install_granet PROPERTIES FIXTURES_SETUP granet_installed)
set_tests_properties(downstream_configure PROPERTIES FIXTURES_REQUIRED granet_installed FIXTURES_SETUP consumer_configured)
set_tests_properties(downstream_build PROPERTIES FIXTURES_REQUIRED consumer_configured FIXTURES_SETUP consumer_built)
set_tests_properties(downstream_run PROPERTIES FIXTURES_REQUIRED consumer_built
  PASS_REGULAR_EXPRESSION "consumer: 32 grains, z = 12")
