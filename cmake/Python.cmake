# What the Python module (src/python) needs. Debian's interpreter, where apt puts
# python3-numpy and python3-pytest, unless Python_EXECUTABLE names another: python3 on
# PATH may be a version manager's shim without them (PITFALLS.md).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
set(PYBIND11_FINDPYTHON ON)
find_package(pybind11 CONFIG REQUIRED)
# The module is a shared object linking the static libraries, so they are built
# position-independent (for the vkphong executable too: Debian's GCC makes PIE anyway).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
