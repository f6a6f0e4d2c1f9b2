# The io library: input files and their record, the confine fence, SHA-256.
vkphong_add_unit_test(io_tests
  SOURCES input_file_test.cpp input_record_test.cpp confine_test.cpp sha256_test.cpp
  LIBS vkphong_io)
