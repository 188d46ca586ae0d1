# CHOLMOD (SuiteSparse, no CMake package in Debian 12) as the imported target granet::cholmod;
# CHOLMOD_INCLUDE_DIR and CHOLMOD_LIBRARY stay set for the benchmarks. Found again by the
# installed granetConfig.cmake of a static build, which links it into the consumer.
if(TARGET granet::cholmod)
  return()
endif()
find_path(CHOLMOD_INCLUDE_DIR suitesparse/cholmod.h REQUIRED)
find_library(CHOLMOD_LIBRARY cholmod REQUIRED)
add_library(granet::cholmod INTERFACE IMPORTED)
target_include_directories(granet::cholmod INTERFACE ${CHOLMOD_INCLUDE_DIR})
target_link_libraries(granet::cholmod INTERFACE ${CHOLMOD_LIBRARY})
