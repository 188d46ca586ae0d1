# The one choice of Python interpreter: Debian's /usr/bin/python3, which has python3-numpy,
# python3-matplotlib, python3-mpi4py and python3-lammps (a python3 earlier on PATH, e.g. pyenv's
# or a venv, usually has none of them). -DPython3_EXECUTABLE=... chooses another. Used by the
# Python module (python/), the figures of `granet study` and their tests.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with numpy, matplotlib, mpi4py and lammps")
endif()
find_package(Python3 COMPONENTS Interpreter)
