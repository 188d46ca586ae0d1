# The `granet` command line: thin drivers over the libraries. The commands are a static library
# of their own so that the Python module (python/) runs the same code with the same options.
add_library(granet_apps STATIC
  granet/mpi_session.cpp
  granet/root_result.cpp
  granet/writable_outputs.cpp
  granet/option_checks.cpp
  granet/run_outcome.cpp
  granet/packing_options.cpp
  granet/json_output.cpp
  granet/state_checks.cpp
  granet/part_read.cpp
  granet/provenance.cpp
  granet/info_command.cpp
  granet/moduli_analysis.cpp
  granet/moduli_command.cpp
  granet/peak_memory.cpp
  granet/progress_line.cpp
  granet/engine_options.cpp
  granet/relax_command.cpp
  granet/checkpoint_options.cpp
  granet/probe_command.cpp
  granet/prepare_command.cpp
  granet/compress_command.cpp
  granet/mode_options.cpp
  granet/modes_command.cpp
  granet/floppy_command.cpp
  granet/study_description.cpp
  granet/study_series.cpp
  granet/study_moduli.cpp
  granet/study_table.cpp
  granet/study_progress.cpp
  granet/study_command.cpp
  granet/replicate_command.cpp)
target_include_directories(granet_apps PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/granet)
target_link_libraries(granet_apps PUBLIC granet::dynamics granet::network granet::solvers CLI11::CLI11
  nlohmann_json::nlohmann_json MPI::MPI_CXX PRIVATE granet_warnings)
add_executable(granet granet/main.cpp)
target_link_libraries(granet PRIVATE granet_apps granet_warnings)
# `granet study` draws its figures with tools/plot_study.py.
include(granetPython)
set(GRANET_PYTHON "${Python3_EXECUTABLE}")
if(NOT GRANET_PYTHON)
  set(GRANET_PYTHON python3)
endif()
# On its one source file, so that the other commands' objects do not depend on them.
set_source_files_properties(granet/study_command.cpp PROPERTIES COMPILE_DEFINITIONS
  "GRANET_PYTHON=\"${GRANET_PYTHON}\";GRANET_PLOT_STUDY=\"${PROJECT_SOURCE_DIR}/tools/plot_study.py\"")
install(TARGETS granet EXPORT granetTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
