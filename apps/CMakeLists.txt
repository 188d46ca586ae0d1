# The `granet` command line: thin drivers over the libraries.
add_executable(granet
  granet/main.cpp
  granet/mpi_session.cpp
  granet/packing_options.cpp
  granet/json_output.cpp
  granet/state_checks.cpp
  granet/provenance.cpp
  granet/info_command.cpp
  granet/moduli_command.cpp
  granet/progress_line.cpp
  granet/engine_options.cpp
  granet/relax_command.cpp
  granet/probe_command.cpp
  granet/prepare_command.cpp
  granet/compress_command.cpp
  granet/mode_options.cpp
  granet/modes_command.cpp
  granet/floppy_command.cpp
  granet/replicate_command.cpp)
target_link_libraries(granet PRIVATE granet::dynamics granet::network granet::solvers CLI11::CLI11 nlohmann_json::nlohmann_json
  MPI::MPI_CXX granet_warnings)
install(TARGETS granet EXPORT granetTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
