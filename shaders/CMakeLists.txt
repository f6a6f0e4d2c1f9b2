vkphong_compile_shader(PHONG_VERT ${CMAKE_CURRENT_SOURCE_DIR}/phong.vert)
vkphong_compile_shader(PHONG_FRAG ${CMAKE_CURRENT_SOURCE_DIR}/phong.frag)

# The built-in shaders, embedded as SPIR-V arrays so the binary runs from anywhere.
add_library(vkphong_builtin_shaders INTERFACE ${PHONG_VERT} ${PHONG_FRAG})
target_include_directories(vkphong_builtin_shaders INTERFACE ${CMAKE_BINARY_DIR}/shaders)
add_custom_target(vkphong_spirv DEPENDS ${PHONG_VERT} ${PHONG_FRAG})
add_dependencies(vkphong_builtin_shaders vkphong_spirv)
