# MUMPS (Debian's libmumps-dev, the Open MPI build; no CMake package) as the imported target
# granet::mumps: its C interface for double precision and the library it builds on. Found again
# by the installed granetConfig.cmake of a static build, which links it into the consumer.
if(TARGET granet::mumps)
  return()
endif()
find_path(MUMPS_INCLUDE_DIR dmumps_c.h REQUIRED)
find_library(DMUMPS_LIBRARY dmumps REQUIRED)
find_library(MUMPS_COMMON_LIBRARY mumps_common REQUIRED)
add_library(granet::mumps INTERFACE IMPORTED)
target_include_directories(granet::mumps INTERFACE ${MUMPS_INCLUDE_DIR})
target_link_libraries(granet::mumps INTERFACE ${DMUMPS_LIBRARY} ${MUMPS_COMMON_LIBRARY})
