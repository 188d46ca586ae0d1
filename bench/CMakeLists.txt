# Benchmarks: built with the project, run by bench/run_moduli_bench.sh, never as tests.
add_executable(moduli_bench moduli_bench.cpp)
target_link_libraries(moduli_bench PRIVATE granet::solvers granet::trilinos ${CHOLMOD_LIBRARY}
  nlohmann_json::nlohmann_json MPI::MPI_CXX)
target_include_directories(moduli_bench PRIVATE ${CHOLMOD_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(dem_bench dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE granet::dynamics nlohmann_json::nlohmann_json)

# The eigenmode benchmark; its ARPACK variant when libarpack2-dev is installed
# (bench/run_modes_bench.sh installs it).
find_package(LAPACK REQUIRED)
find_path(ARPACK_INCLUDE_DIR arpack/arpack.h)
find_library(ARPACK_LIBRARY arpack)
add_executable(modes_bench modes_bench.cpp)
target_link_libraries(modes_bench PRIVATE granet::solvers granet::trilinos ${CHOLMOD_LIBRARY} ${LAPACK_LIBRARIES}
  nlohmann_json::nlohmann_json MPI::MPI_CXX)
target_include_directories(modes_bench PRIVATE ${CHOLMOD_INCLUDE_DIR})
if(ARPACK_INCLUDE_DIR AND ARPACK_LIBRARY)
  target_compile_definitions(modes_bench PRIVATE GRANET_HAVE_ARPACK)
  target_include_directories(modes_bench PRIVATE ${ARPACK_INCLUDE_DIR})
  target_link_libraries(modes_bench PRIVATE ${ARPACK_LIBRARY})
endif()

# The grains read whole by every rank against read in parts (network/grain_part.hpp).
add_executable(grain_read_bench grain_read_bench.cpp)
target_link_libraries(grain_read_bench PRIVATE granet::network nlohmann_json::nlohmann_json MPI::MPI_CXX)
