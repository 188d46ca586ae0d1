# Trilinos, wrapped once as imported targets (Trilinos 13.2 exports no modern targets):
#   granet::trilinos_headers  include directories (for the forward-declaration headers) and teuchoscore
#   granet::trilinos          headers and the libraries of the packages granet uses
# Imported targets are not exported: granet's build includes this file and so does the
# installed granetConfig.cmake, which finds Trilinos again on the machine that uses granet
# (the package holds no Trilinos path of the build machine, and static builds export too).
if(TARGET granet::trilinos)
  return()
endif()
find_package(Trilinos 13.2 REQUIRED COMPONENTS Tpetra Teuchos Amesos2 Belos Ifpack2 MueLu Anasazi)
add_library(granet::trilinos_headers INTERFACE IMPORTED)
target_include_directories(granet::trilinos_headers SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
# The public headers hold Teuchos::RCP handles, whose reference counting lives in teuchoscore.
find_library(GRANET_TEUCHOSCORE_LIBRARY trilinos_teuchoscore HINTS ${Trilinos_LIBRARY_DIRS} REQUIRED)
target_link_libraries(granet::trilinos_headers INTERFACE ${GRANET_TEUCHOSCORE_LIBRARY})
add_library(granet::trilinos INTERFACE IMPORTED)
target_link_libraries(granet::trilinos INTERFACE granet::trilinos_headers ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES})
