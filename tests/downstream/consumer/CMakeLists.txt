cmake_minimum_required(VERSION 3.20)
project(granet_consumer CXX)
find_package(granet 0.1 REQUIRED)
add_executable(granet_consumer main.cpp)
# granet::solvers alone: MPI, Trilinos and (static builds) HDF5, CHOLMOD, LAPACK come with it.
target_link_libraries(granet_consumer PRIVATE granet::solvers)
