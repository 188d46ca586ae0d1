# cmake -DBUILD_DIR=... -DPREFIX=... -DMOVED_PREFIX=... -P install_and_move.cmake
# Installs granet into PREFIX, then moves the whole prefix to MOVED_PREFIX: what a package
# manager or a user copying the install does. The consumer then uses the moved copy only.
file(REMOVE_RECURSE "${PREFIX}" "${MOVED_PREFIX}")
execute_process(COMMAND ${CMAKE_COMMAND} --install "${BUILD_DIR}" --prefix "${PREFIX}" RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cmake --install failed (${status})")
endif()
file(RENAME "${PREFIX}" "${MOVED_PREFIX}")
