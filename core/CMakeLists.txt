# granet::core — the Trilinos-free data model shared by dynamics/ and network/: cell,
# material, packing, the contact law, and the packing file formats.
configure_file(version.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/include/granet/version.hpp @ONLY)

granet_add_module(NAME core
  SOURCES
    src/cell.cpp
    src/lammps_frame.cpp
    src/material.cpp
    src/packing.cpp
    src/replicate.cpp
    src/rattlers.cpp
    src/cell_list.cpp
    src/equilibrium_measures.cpp
    src/text_lines.cpp
    src/plain_text_format.cpp
    src/lammps_dump_format.cpp
    src/hdf5_handles.cpp
    src/granet_hdf5_format.cpp
    src/granet_hdf5_groups.cpp
    src/granet_hdf5_results.cpp
    src/packing_reader.cpp
    src/test_failure.cpp
  PUBLIC_DEPS Eigen3::Eigen
  PRIVATE_DEPS HDF5::HDF5 MPI::MPI_CXX)  # Debian's HDF5 is the parallel build: its headers include mpi.h
target_include_directories(granet_core PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/include>)

# The HDF5 helpers of core/src/hdf5_handles.hpp for granet's other file formats (the mode file
# of solvers/), never installed: HDF5's headers include mpi.h and stay out of public headers.
# Link it as $<BUILD_INTERFACE:granet_core_hdf5>, PRIVATE.
add_library(granet_core_hdf5 INTERFACE)
target_include_directories(granet_core_hdf5 INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(granet_core_hdf5 INTERFACE granet::core HDF5::HDF5 MPI::MPI_CXX)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/include/granet/version.hpp DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/granet)
