# The viewer in a real window on an Xvfb display of the test's own.
vkphong_add_binary_test(viewer_tests viewer_test.cpp)
vkphong_add_binary_test(viewer_keys_tests viewer_keys_test.cpp)
