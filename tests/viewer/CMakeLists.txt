# The viewer in a real window on an Xvfb display of the test's own.
vkphong_add_binary_test(viewer_tests viewer_test.cpp)
