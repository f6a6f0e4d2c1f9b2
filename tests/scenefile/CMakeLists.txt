# The scene file reader: every field, its errors with JSON paths, and hostile files.
vkphong_add_unit_test(scenefile_tests
  SOURCES loader_test.cpp loader_safety_test.cpp
  LIBS vkphong_scenefile)
