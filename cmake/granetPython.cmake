# Debian's python3, which has python3-matplotlib (a python earlier on PATH, e.g. pyenv's, may
# lack it): for the figures of `granet study` and their test. -DPython3_EXECUTABLE=... chooses
# another one.
if(NOT Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python with matplotlib for granet's figures")
endif()
find_package(Python3 COMPONENTS Interpreter)
