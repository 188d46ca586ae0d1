# Benchmarks: built with the project, run by bench/run_moduli_bench.sh, never as tests.
add_executable(moduli_bench moduli_bench.cpp)
target_link_libraries(moduli_bench PRIVATE granet::solvers granet::trilinos ${CHOLMOD_LIBRARY}
  nlohmann_json::nlohmann_json MPI::MPI_CXX)
target_include_directories(moduli_bench PRIVATE ${CHOLMOD_INCLUDE_DIR} ${CMAKE_CURRENT_SOURCE_DIR})

add_executable(dem_bench dem_bench.cpp)
target_link_libraries(dem_bench PRIVATE granet::dynamics nlohmann_json::nlohmann_json)
