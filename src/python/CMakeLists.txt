# The `vkphong` Python module (docs/python.md): pybind11 bindings of the capture library,
# built into build/python (PYTHONPATH=build/python) and installed into the system
# Python's dist-packages by `cmake --install`. Built against Debian's /usr/bin/python3,
# where python3-numpy is (PITFALLS.md: python3 on PATH may be a version manager's shim).
# No link-time optimisation: pybind11 adds a bare -flto, whose link GCC runs serially with
# a warning under ninja; the module's own files are thin bindings over static libraries
# built without it, so it gains nothing.
set(CMAKE_INTERPROCEDURAL_OPTIMIZATION OFF)
pybind11_add_module(vkphong_python MODULE
  module.cpp
  errors.cpp
  arguments.cpp
  arrays.cpp
  scene_binding.cpp
  renderer_binding.cpp
  frames_binding.cpp
  compare_binding.cpp)
set_target_properties(vkphong_python PROPERTIES
  OUTPUT_NAME vkphong
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_link_libraries(vkphong_python PRIVATE vkphong_capture vkphong_warnings)

# Debian's python3 reads /usr/local/lib/python3.X/dist-packages (the default prefix) and
# /usr/lib/python3/dist-packages.
set(VKPHONG_PYTHON_INSTALL_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where `cmake --install` puts the vkphong Python module, under the prefix")
install(TARGETS vkphong_python LIBRARY DESTINATION ${VKPHONG_PYTHON_INSTALL_DIR})
