# vkphong_compile_shader(OUT_VAR SOURCE): SPIR-V is a build output. glslangValidator
# writes a C header (uint32_t array named after the file) and a depfile, so editing
# an #included file rebuilds every shader that uses it.
find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)

# The GLSL compile flags, defined once: glslangValidator gets them as options, the
# runtime compiler (src/glsl/glsl_compiler.cpp, libglslang) as compile definitions
# through vkphong_glsl_flags, so a shader compiled at run time is the build's SPIR-V.
set(VKPHONG_GLSL_VULKAN 1.3)  # the client API whose rules apply
set(VKPHONG_GLSL_SPIRV 1.6)   # the SPIR-V version (what vulkan1.3 implies, said outright)
set(VKPHONG_GLSL_INCLUDE_DIR ${CMAKE_SOURCE_DIR}/shaders)
set(VKPHONG_GLSL_FLAGS
  --target-env vulkan${VKPHONG_GLSL_VULKAN} --target-env spirv${VKPHONG_GLSL_SPIRV} -I${VKPHONG_GLSL_INCLUDE_DIR})

# The same values as glslang's enumerators (EShTargetVulkan_1_3, EShTargetSpv_1_6): a
# version glslang does not know fails the build of the runtime compiler.
string(REPLACE "." "_" vulkan_version "${VKPHONG_GLSL_VULKAN}")
string(REPLACE "." "_" spirv_version "${VKPHONG_GLSL_SPIRV}")
add_library(vkphong_glsl_flags INTERFACE)
target_compile_definitions(vkphong_glsl_flags INTERFACE
  VKPHONG_GLSL_CLIENT=EShTargetVulkan_${vulkan_version}
  VKPHONG_GLSL_TARGET=EShTargetSpv_${spirv_version}
  VKPHONG_GLSL_INCLUDE_DIR="${VKPHONG_GLSL_INCLUDE_DIR}")

function(vkphong_compile_shader out_var source)
  get_filename_component(name ${source} NAME)
  vkphong_compile_shader_variant(header ${source} ${name} "")
  set(${out_var} ${header} PARENT_SCOPE)
endfunction()

# vkphong_compile_shader_variant(OUT_VAR SOURCE NAME DEFINES): SOURCE compiled with
# -D for each of DEFINES ("VARY_LIT=0;..."), into NAME.h with the array NAME_spv (dots
# in NAME become underscores).
function(vkphong_compile_shader_variant out_var source name defines)
  string(REPLACE "." "_" symbol "${name}")
  set(header ${CMAKE_BINARY_DIR}/shaders/${name}.h)
  list(TRANSFORM defines PREPEND "-D")
  add_custom_command(
    OUTPUT ${header}
    COMMAND ${GLSLANG_VALIDATOR} ${VKPHONG_GLSL_FLAGS} ${defines} --quiet
            --vn ${symbol}_spv --depfile ${header}.d -o ${header} ${source}
    DEPENDS ${source}
    DEPFILE ${header}.d
    COMMENT "glslang ${name}"
    VERBATIM)
  set(${out_var} ${header} PARENT_SCOPE)
endfunction()
