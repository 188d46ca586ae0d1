# Test helpers.
#
# granet_add_gtest(NAME <name> SOURCES ... LIBS ... [NP 1 2] [MAIN <main library>])
#   Builds one GoogleTest binary with the MPI-aware main of tests/support and registers
#   <name>_np<N> for every N in NP (default: 1), run through mpiexec, so that every test
#   runs on 1 and 2 ranks with the rank count in its name.
find_package(GTest REQUIRED)

# A test binary's time limit [s]. The sanitized Debug build runs the same tests many times
# slower (unoptimised Eigen loops under ASan; a periodicity test: 29 ms -> 24 s), so it gets
# three times the limit.
if(GRANET_SANITIZE)
  set(GRANET_TEST_TIMEOUT_DEFAULT 900)
else()
  set(GRANET_TEST_TIMEOUT_DEFAULT 300)
endif()
set(GRANET_TEST_TIMEOUT ${GRANET_TEST_TIMEOUT_DEFAULT} CACHE STRING "Time limit of one test binary [s]")

# OpenMPI refuses to run as root (CI runs as root) and to place more ranks than cores
# unless told; these variables say so without changing the command line.
set(GRANET_MPI_TEST_ENV
  "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;OMPI_MCA_btl_vader_single_copy_mechanism=none;OMP_NUM_THREADS=1;OPENBLAS_NUM_THREADS=1")

function(granet_add_gtest)
  cmake_parse_arguments(T "" "NAME;MAIN" "SOURCES;LIBS;NP" ${ARGN})
  if(NOT T_MAIN)
    set(T_MAIN granet_gtest_mpi_main)
  endif()
  if(NOT T_NP)
    set(T_NP 1)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_LIBS} granet_test_support ${T_MAIN} granet_warnings)
  foreach(np IN LISTS T_NP)
    add_test(NAME ${T_NAME}_np${np}
      COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} ${np} --oversubscribe
              $<TARGET_FILE:${T_NAME}>)
    set_tests_properties(${T_NAME}_np${np} PROPERTIES
      ENVIRONMENT "${GRANET_MPI_TEST_ENV}" PROCESSORS ${np} TIMEOUT ${GRANET_TEST_TIMEOUT}
      LABELS "np${np}")
  endforeach()
endfunction()

# granet_add_cli_test(NAME <name> SOURCES ... [LIBS ...] [MAIN <library with main>] [DEFINITIONS ...])
#   A GoogleTest binary that runs the granet executable as a user would (cli_runner.hpp), on
#   1 rank and under mpiexec -np 2, registered as the test <name> with PROCESSORS 2. It must
#   not initialise MPI itself: a singleton MPI process cannot launch mpiexec.
function(granet_add_cli_test)
  cmake_parse_arguments(T "" "NAME;MAIN" "SOURCES;LIBS;DEFINITIONS" ${ARGN})
  if(NOT T_MAIN)
    set(T_MAIN GTest::gtest_main)
  endif()
  add_executable(${T_NAME} ${T_SOURCES})
  target_link_libraries(${T_NAME} PRIVATE ${T_MAIN} ${T_LIBS} granet_warnings)
  target_include_directories(${T_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/apps)
  target_compile_definitions(${T_NAME} PRIVATE GRANET_EXECUTABLE="$<TARGET_FILE:granet>"
    GRANET_MPIEXEC="${MPIEXEC_EXECUTABLE}" ${T_DEFINITIONS})
  add_dependencies(${T_NAME} granet)
  add_test(NAME ${T_NAME} COMMAND ${T_NAME})
  set_tests_properties(${T_NAME} PROPERTIES ENVIRONMENT "${GRANET_MPI_TEST_ENV}" TIMEOUT ${GRANET_TEST_TIMEOUT} PROCESSORS 2
    LABELS np2)
endfunction()
