# vkphong_compile_shader(OUT_VAR SOURCE): SPIR-V is a build output. glslangValidator
# writes a C header (uint32_t array named after the file) and a depfile, so editing
# an #included file rebuilds every shader that uses it. The flags here are the ones
# the runtime compiler (src/gpu/glsl_compiler) uses too.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
set(VKPHONG_GLSL_FLAGS --target-env vulkan1.3 -I${CMAKE_SOURCE_DIR}/shaders)

function(vkphong_compile_shader out_var source)
  get_filename_component(name ${source} NAME)
  string(REPLACE "." "_" symbol "${name}")
  set(header ${CMAKE_BINARY_DIR}/shaders/${name}.h)
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} ${VKPHONG_GLSL_FLAGS} --quiet
            --vn ${symbol}_spv --depfile ${header}.d -o ${header} ${source}
    DEPENDS ${source}
    DEPFILE ${header}.d
    COMMENT "glslang ${name}"
    VERBATIM)
  set(${out_var} ${header} PARENT_SCOPE)
endfunction()
