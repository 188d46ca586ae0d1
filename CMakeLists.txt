cmake_minimum_required(VERSION 3.20)
project(granet VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Elasticity of granular contact networks")

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(GNUInstallDirs)
include(granetModule)
include(CMakePackageConfigHelpers)
include(granetSanitizers)

option(GRANET_BUILD_TESTS "Build the test suite" ON)
# Shared libraries keep HDF5, MPI and (later) Trilinos private to granet: a program that links
# granet::network needs none of them on its own include or link line.
option(BUILD_SHARED_LIBS "Build shared libraries" ON)
set(CMAKE_INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
option(GRANET_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)

# Third-party dependencies, all from Debian packages (see README.md).
find_package(MPI REQUIRED COMPONENTS C CXX)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
set(HDF5_PREFER_PARALLEL ON)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.9 REQUIRED)
include(granetTrilinos)
include(granetCholmod)
include(granetMumps)

# Common warning flags for our own targets only.
add_library(granet_warnings INTERFACE)
target_compile_options(granet_warnings INTERFACE -Wall -Wextra -Wpedantic
  $<$<BOOL:${GRANET_WARNINGS_AS_ERRORS}>:-Werror>)

add_subdirectory(core)
add_subdirectory(dynamics)
add_subdirectory(network)
add_subdirectory(solvers)
add_subdirectory(apps)
option(GRANET_BUILD_PYTHON "Build the Python module in python/ (pybind11, numpy)" ON)
if(GRANET_BUILD_PYTHON)
  add_subdirectory(python)
endif()
option(GRANET_BUILD_BENCHMARKS "Build the benchmarks in bench/" ON)
if(GRANET_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()

if(GRANET_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(GRANET_BUILD_TESTS OR GRANET_FUZZ)
  add_subdirectory(fuzz)
endif()

# ---- Installed CMake package: find_package(granet) ----
set(GRANET_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/granet")
install(EXPORT granetTargets NAMESPACE granet:: DESTINATION "${GRANET_CMAKE_DIR}")
configure_package_config_file(cmake/granetConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/granetConfig.cmake"
  INSTALL_DESTINATION "${GRANET_CMAKE_DIR}")
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/granetConfigVersion.cmake"
  COMPATIBILITY SameMajorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/granetConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/granetConfigVersion.cmake"
              cmake/granetTrilinos.cmake cmake/granetCholmod.cmake cmake/granetMumps.cmake
        DESTINATION "${GRANET_CMAKE_DIR}")
