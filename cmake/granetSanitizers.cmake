# Instrumented builds, set before the modules so that every granet target gets the flags.
#   -DGRANET_SANITIZE=ON  AddressSanitizer + UndefinedBehaviorSanitizer (the CI's Debug leg)
#   -DGRANET_FUZZ=ON      the same, plus libFuzzer's coverage instrumentation and the fuzz
#                         targets of fuzz/ (clang only; docs/fuzzing.md)
option(GRANET_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GRANET_FUZZ "Build the readers' libFuzzer targets (clang; implies GRANET_SANITIZE)" OFF)
if(GRANET_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GRANET_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_C_COMPILER=clang")
  endif()
  set(GRANET_SANITIZE ON)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
if(GRANET_SANITIZE)
  # An undefined behaviour stops the program (no recovery), so a test cannot pass over one.
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
