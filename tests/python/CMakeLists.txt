# The Python module's tests (pytest, Debian python3-pytest) against the granet executable's
# output, on one rank; the MPI and LAMMPS tests also on two (mpiexec -np 2 python3 -m pytest).
set(GRANET_PYTEST_ENV ${GRANET_MPI_TEST_ENV}
  "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
  "PYTHONDONTWRITEBYTECODE=1"
  "GRANET_EXECUTABLE=$<TARGET_FILE:granet>"
  "GRANET_EXAMPLE_PACKING=${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt"
  "GRANET_EXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples")
set(GRANET_PYTEST ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider --rootdir=${CMAKE_CURRENT_SOURCE_DIR})

add_test(NAME python_tests COMMAND ${GRANET_PYTEST} ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME python_mpi_np2 COMMAND ${MPIEXEC_EXECUTABLE} ${MPIEXEC_NUMPROC_FLAG} 2 --oversubscribe
  ${GRANET_PYTEST} ${CMAKE_CURRENT_SOURCE_DIR}/test_mpi.py ${CMAKE_CURRENT_SOURCE_DIR}/test_lammps.py)
set_tests_properties(python_tests python_mpi_np2 PROPERTIES ENVIRONMENT "${GRANET_PYTEST_ENV}" TIMEOUT 300)
set_tests_properties(python_mpi_np2 PROPERTIES PROCESSORS 2)

# The installed package (tests/downstream installs granet and moves the prefix to
# build/test-package/moved): importable from its install directory alone, the extension finding
# granet's libraries by its relative RPATH wherever the prefix went.
set(GRANET_INSTALLED_PYTHON ${CMAKE_BINARY_DIR}/test-package/moved/${GRANET_PYTHON_INSTALL_DIR})
add_test(NAME python_installed COMMAND ${Python3_EXECUTABLE} -c
  "import sys, granet; assert granet.__file__.startswith(sys.argv[2]), granet.__file__; print(len(granet.read(sys.argv[1])), 'grains')"
  ${PROJECT_SOURCE_DIR}/data/examples/perturbed_fcc_500.txt ${GRANET_INSTALLED_PYTHON})
set_tests_properties(python_installed PROPERTIES FIXTURES_REQUIRED granet_installed PASS_REGULAR_EXPRESSION "500 grains"
  ENVIRONMENT "PYTHONPATH=${GRANET_INSTALLED_PYTHON};PYTHONDONTWRITEBYTECODE=1;${GRANET_MPI_TEST_ENV}")
