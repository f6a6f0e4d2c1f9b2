# The Python module's tests (pytest, python3-pytest), each one ctest test
# (cmake/PytestDiscover.cmake): run by /usr/bin/python3 against build/python, on lavapipe
# with the validation layer on, as every test is. They compare the module with
# build/vkphong, so both are built first.
file(GLOB VKPHONG_PYTEST_FILES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.py)
list(JOIN VKPHONG_TEST_ENV "|" test_env)
string(APPEND test_env "|PYTHONPATH=${CMAKE_BINARY_DIR}/python|VKPHONG_BINARY=$<TARGET_FILE:vkphong>"
       "|VKPHONG_SOURCE_DIR=${CMAKE_SOURCE_DIR}|VKPHONG_BUILD_DIR=${CMAKE_BINARY_DIR}|VKPHONG_TEST_DATA_DIR=${CMAKE_SOURCE_DIR}/tests/data"
       "|PYTHONDONTWRITEBYTECODE=1")
set(discovered ${CMAKE_CURRENT_BINARY_DIR}/pytest_tests.cmake)
add_custom_command(
  OUTPUT ${discovered}
  COMMAND ${CMAKE_COMMAND} -DPYTHON=${Python_EXECUTABLE} -DTESTS_DIR=${CMAKE_CURRENT_SOURCE_DIR}
          -DWORKING_DIR=${CMAKE_SOURCE_DIR} -DOUT=${discovered} "-DENV=${test_env}" -DLABEL=python
          -P ${CMAKE_SOURCE_DIR}/cmake/PytestDiscover.cmake
  DEPENDS ${VKPHONG_PYTEST_FILES} ${CMAKE_SOURCE_DIR}/cmake/PytestDiscover.cmake vkphong_python vkphong
  COMMENT "pytest --collect-only tests/python"
  VERBATIM)
add_custom_target(vkphong_pytest_discovery ALL DEPENDS ${discovered})
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${discovered})
