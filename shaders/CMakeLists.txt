vkphong_compile_shader(PHONG_VERT ${CMAKE_CURRENT_SOURCE_DIR}/phong.vert)
vkphong_compile_shader(PHONG_FRAG ${CMAKE_CURRENT_SOURCE_DIR}/phong.frag)
# The playground's full-screen triangle: the post pass and the no-scene mode.
vkphong_compile_shader(SCREEN_VERT ${CMAKE_CURRENT_SOURCE_DIR}/screen.vert)
# The viewer's depth and ID views, tints and outlines over the instrument image.
vkphong_compile_shader(INSTRUMENT_VIEW_FRAG ${CMAKE_CURRENT_SOURCE_DIR}/instrument_view.frag)

# The lean built-in pairs (varyings.glsl): each without the varyings phong.frag does not
# read for one interpolation mode ("lit": Phong and flat; "gouraud"), with or without
# material maps ("textured") and with or without vertex colours ("colored"). Without maps
# there is also the vertex-fed pair ("fed", VERTEX_FED): its fragment shader reads no push
# constant or storage buffer, the lit one taking the flat material (render/vertex_fed.h).
# src/render/builtin_variants.cpp picks one per pipeline when both stages are built in.
set(lean_headers)
function(vkphong_lean_pair suffix defines)
  foreach(stage vert frag)
    vkphong_compile_shader_variant(header ${CMAKE_CURRENT_SOURCE_DIR}/phong.${stage}
                                   phong_${suffix}.${stage} "${defines}")
    list(APPEND lean_headers ${header})
  endforeach()
  set(lean_headers ${lean_headers} PARENT_SCOPE)
endfunction()
foreach(mode lit gouraud)
  foreach(textured 0 1)
    foreach(colored 0 1)
      if(mode STREQUAL "lit")
        set(defines VARY_LIT=1 VARY_GOURAUD=0)
      else()
        set(defines VARY_LIT=0 VARY_GOURAUD=1)
      endif()
      list(APPEND defines VARY_TEXCOORD=${textured} VARY_COLOR=${colored})
      set(textures "")
      set(colors "")
      if(textured)
        set(textures _textured)
      endif()
      if(colored)
        set(colors _colored)
      endif()
      vkphong_lean_pair(${mode}${textures}${colors} "${defines};VARY_MATERIAL=0")
      if(NOT textured)
        vkphong_lean_pair(${mode}_fed${colors} "${defines};VARY_MATERIAL=1;VERTEX_FED=1")
      endif()
    endforeach()
  endforeach()
endforeach()

# The instruments (docs/instruments.md): the ID and depth pass draws with the lit textured
# coloured vertex shader above and phong.frag writing draw index and eye depth; the probe
# with the full pair's vertex shader and phong.frag recording the terms of one pixel.
vkphong_compile_shader_variant(header ${CMAKE_CURRENT_SOURCE_DIR}/phong.frag phong_instruments.frag
                               "VARY_LIT=1;VARY_GOURAUD=0;VARY_MATERIAL=0;VARY_TEXCOORD=1;VARY_COLOR=1;INSTRUMENTS=1")
list(APPEND lean_headers ${header})
vkphong_compile_shader_variant(header ${CMAKE_CURRENT_SOURCE_DIR}/phong.frag phong_probe.frag "PROBE=1")
list(APPEND lean_headers ${header})

# The built-in shaders, embedded as SPIR-V arrays so the binary runs from anywhere.
add_library(vkphong_builtin_shaders INTERFACE ${PHONG_VERT} ${PHONG_FRAG} ${SCREEN_VERT} ${INSTRUMENT_VIEW_FRAG} ${lean_headers})
target_include_directories(vkphong_builtin_shaders INTERFACE ${CMAKE_BINARY_DIR}/shaders)
add_custom_target(vkphong_spirv DEPENDS ${PHONG_VERT} ${PHONG_FRAG} ${SCREEN_VERT} ${INSTRUMENT_VIEW_FRAG} ${lean_headers})
add_dependencies(vkphong_builtin_shaders vkphong_spirv)
