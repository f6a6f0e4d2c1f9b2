# Fails unless every #include in the given files names one of the allowed things: a
# header of the library's own folder ("scene/..."), GLM (<glm/...>) or the C++ standard
# library (<vector>, <cstdint>: no extension). Run by the scene library's build, so that
# scene stays the GLM-only core (DESIGN.md): cmake/forbid's shadow headers stop Vulkan
# and GLFW, this stops everything else (io, import, JSON, stb, ...).
#   cmake -DPREFIX=scene/ -DSTAMP=file -DFILES="a.h;b.cpp" -P forbid_includes.cmake
set(bad "")
foreach(file IN LISTS FILES)
  file(STRINGS "${file}" lines REGEX "^[ \t]*#[ \t]*include")
  foreach(line IN LISTS lines)
    if(line MATCHES "#[ \t]*include[ \t]*\"([^\"]+)\"")
      string(FIND "${CMAKE_MATCH_1}" "${PREFIX}" at)
      if(NOT at EQUAL 0)
        list(APPEND bad "${file}: ${line}")
      endif()
    elseif(line MATCHES "#[ \t]*include[ \t]*<([^>]+)>")
      if(NOT CMAKE_MATCH_1 MATCHES "^(glm/.+|[a-z_]+)$")
        list(APPEND bad "${file}: ${line}")
      endif()
    else()
      list(APPEND bad "${file}: ${line}")
    endif()
  endforeach()
endforeach()
if(bad)
  list(JOIN bad "\n  " text)
  message(FATAL_ERROR "includes outside ${PREFIX}, GLM and the standard library:\n  ${text}")
endif()
file(TOUCH "${STAMP}")
