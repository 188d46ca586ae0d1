# Fuzz targets, one per reader (docs/fuzzing.md). Each target is a LLVMFuzzerTestOneInput in
# <name>_fuzz.cpp. With -DGRANET_FUZZ=ON (clang) it links libFuzzer's main and is run by
# hand; in every build it also links replay_main.cpp as <name>_replay, which the regression
# test fuzz_corpus_<name> runs over fuzz/corpus/<name>/ (the seeds and the inputs that
# found bugs).

# The mode file reader lives in solvers/, whose other sources need Trilinos; the fuzz targets
# compile that one source so that a fuzz build never builds Trilinos code.
add_library(granet_fuzz_mode_file STATIC ${PROJECT_SOURCE_DIR}/solvers/src/mode_file.cpp)
target_include_directories(granet_fuzz_mode_file PUBLIC ${PROJECT_SOURCE_DIR}/solvers/include)
target_link_libraries(granet_fuzz_mode_file PRIVATE granet_core_hdf5 granet_warnings)

function(granet_add_fuzz_target name)
  set(libraries ${ARGN})
  add_executable(${name}_replay ${name}_fuzz.cpp replay_main.cpp)
  target_link_libraries(${name}_replay PRIVATE ${libraries} granet_warnings)
  add_test(NAME fuzz_corpus_${name} COMMAND ${name}_replay ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
  set_tests_properties(fuzz_corpus_${name} PROPERTIES TIMEOUT 120 LABELS fuzz)
  if(GRANET_FUZZ)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_libraries(${name}_fuzz PRIVATE ${libraries} granet_warnings)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
  endif()
endfunction()

granet_add_fuzz_target(plain_text granet::core)
granet_add_fuzz_target(lammps_dump granet::core)
granet_add_fuzz_target(granet_hdf5 granet::core)
granet_add_fuzz_target(mode_file granet_fuzz_mode_file granet::core)
