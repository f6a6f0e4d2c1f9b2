# The scene file reader: every field, its errors with JSON paths, hostile files, the
# warnings for singular transforms (which name the nodes by JSON path), and its fast
# parse against the checked one.
vkphong_add_unit_test(scenefile_tests
  SOURCES loader_test.cpp loader_safety_test.cpp transform_check_test.cpp fast_parse_test.cpp
  LIBS vkphong_scenefile_internals)
