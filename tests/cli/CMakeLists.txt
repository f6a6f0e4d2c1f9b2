# End to end: build/vkphong run as outside tools run it (CLI.md).
vkphong_add_binary_test(cli_tests cli_test.cpp)
vkphong_add_binary_test(output_tests output_test.cpp)
vkphong_add_binary_test(options_tests options_test.cpp)
vkphong_add_binary_test(scene_safety_tests scene_safety_test.cpp)
vkphong_add_binary_test(shader_safety_tests shader_safety_test.cpp)
vkphong_add_binary_test(fit_option_tests fit_option_test.cpp)
vkphong_add_binary_test(metadata_tests metadata_test.cpp)
vkphong_add_binary_test(compare_tests compare_test.cpp)
