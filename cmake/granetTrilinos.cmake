# Trilinos, wrapped once (Trilinos 13.2 exports no modern targets).
#   granet::trilinos_headers  include directories (for the forward-declaration headers) and teuchoscore
#   granet::trilinos          headers and the libraries of the packages granet uses
if(TARGET granet::trilinos)
  return()
endif()
find_package(Trilinos 13.2 REQUIRED COMPONENTS Tpetra Teuchos Amesos2 Belos Ifpack2 MueLu Anasazi)
add_library(granet_trilinos_headers INTERFACE)
target_include_directories(granet_trilinos_headers SYSTEM INTERFACE ${Trilinos_INCLUDE_DIRS} ${Trilinos_TPL_INCLUDE_DIRS})
# The public headers hold Teuchos::RCP handles, whose reference counting lives in teuchoscore.
find_library(GRANET_TEUCHOSCORE_LIBRARY trilinos_teuchoscore HINTS ${Trilinos_LIBRARY_DIRS} REQUIRED)
target_link_libraries(granet_trilinos_headers INTERFACE ${GRANET_TEUCHOSCORE_LIBRARY})
add_library(granet::trilinos_headers ALIAS granet_trilinos_headers)
add_library(granet_trilinos INTERFACE)
target_link_libraries(granet_trilinos INTERFACE granet_trilinos_headers ${Trilinos_LIBRARIES} ${Trilinos_TPL_LIBRARIES})
add_library(granet::trilinos ALIAS granet_trilinos)
install(TARGETS granet_trilinos_headers EXPORT granetTargets)
