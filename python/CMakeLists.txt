# The Python module `granet` (docs/python.md): a pybind11 extension over the command line's
# commands (granet_apps) plus the pure-Python package around it. In the build tree it is
# build/python/granet (PYTHONPATH=build/python); installed under GRANET_PYTHON_INSTALL_DIR.

include(granetPython)  # the interpreter
set(PYBIND11_FINDPYTHON ON)
find_package(Python3 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

set(GRANET_PYTHON_DIR ${CMAKE_CURRENT_BINARY_DIR}/granet)
pybind11_add_module(granet_python MODULE NO_EXTRAS  # no LTO: links in seconds, not minutes
  src/granet_module.cpp
  src/packing_arrays.cpp
  src/runtime.cpp)
set_target_properties(granet_python PROPERTIES OUTPUT_NAME _granet LIBRARY_OUTPUT_DIRECTORY ${GRANET_PYTHON_DIR}
  # installed beside the libraries' dist-packages: lib/python3/dist-packages/granet -> lib
  INSTALL_RPATH "$ORIGIN/../../..")
target_link_libraries(granet_python PRIVATE granet_apps granet_warnings)

# The pure-Python part, copied next to the extension so that the build tree is importable.
set(GRANET_PYTHON_SOURCES __init__.py _results.py lammps.py)
foreach(file ${GRANET_PYTHON_SOURCES})
  configure_file(granet/${file} ${GRANET_PYTHON_DIR}/${file} COPYONLY)
endforeach()

set(GRANET_PYTHON_INSTALL_DIR "${CMAKE_INSTALL_LIBDIR}/python3/dist-packages" CACHE PATH
    "Where `cmake --install` puts the granet package (relative to the prefix)")
install(TARGETS granet_python LIBRARY DESTINATION ${GRANET_PYTHON_INSTALL_DIR}/granet)
list(TRANSFORM GRANET_PYTHON_SOURCES PREPEND granet/)
install(FILES ${GRANET_PYTHON_SOURCES} DESTINATION ${GRANET_PYTHON_INSTALL_DIR}/granet)
