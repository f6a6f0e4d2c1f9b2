# Benchmarks print figures; they are not tests (cmake --preset bench). Each runs
# build/vkphong as a user would.
function(vkphong_add_bench name)
  add_executable(${name} ${name}.cpp)
  target_compile_definitions(${name} PRIVATE
    VKPHONG_BINARY="$<TARGET_FILE:vkphong>"
    VKPHONG_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  target_link_libraries(${name} PRIVATE vkphong_test_support vkphong_warnings)
  add_dependencies(${name} vkphong)
endfunction()

vkphong_add_bench(capture_bench)
vkphong_add_bench(reload_bench)
# A 10000-frame run of the viewer with reloads and resizes, resident memory sampled.
vkphong_add_bench(soak_bench)
# Point and spot lights against directional ones: capture and viewer frame time.
vkphong_add_bench(light_bench)
target_link_libraries(light_bench PRIVATE nlohmann_json::nlohmann_json)
# vkphong against f3d on a large model: a script (it drives two tools, Xvfb and assimp),
# run on demand with `cmake --build --preset bench --target model_bench` or directly as
# bench/model_bench.py. Needs f3d: scripts/install-deps.sh --model-bench.
find_package(Python3 COMPONENTS Interpreter REQUIRED)
# A benchmark script, bench/NAME.py, run on demand (`cmake --build --preset bench --target
# NAME`) against the built vkphong; ARGS: more of its options, DEPENDS: the targets they name.
function(vkphong_script_bench name comment)
  cmake_parse_arguments(bench "" "" "ARGS;DEPENDS" ${ARGN})
  add_custom_target(${name}
    COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/${name}.py --binary $<TARGET_FILE:vkphong> ${bench_ARGS}
    DEPENDS vkphong ${bench_DEPENDS}
    USES_TERMINAL
    COMMENT "bench/${name}.py: ${comment}")
endfunction()
vkphong_script_bench(model_bench "vkphong capture against f3d")
# One process against one per frame for a 240-frame batch; memory at 240 and 2400 frames.
vkphong_script_bench(batch_bench "a batch in one process against one process per frame")
# The Python module against the CLI batch, VTK and moderngl (docs/python.md): Debian's
# /usr/bin/python3, where python3-vtk9 and python3-moderngl are (install-deps.sh --python-bench).
add_custom_target(python_bench
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/python_bench.py --binary $<TARGET_FILE:vkphong>
          --module-dir $<TARGET_FILE_DIR:vkphong_python>
  DEPENDS vkphong vkphong_python
  USES_TERMINAL
  COMMENT "bench/python_bench.py: the Python module against the CLI batch, VTK and moderngl")
# bench/scale_bench.py's OSMesa side: a scene file drawn by tests/glref's fixed-function GL.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
add_executable(scale_gl scale_gl.cpp ${CMAKE_SOURCE_DIR}/tests/glref/gl_reference.cpp)
target_include_directories(scale_gl PRIVATE ${CMAKE_SOURCE_DIR}/tests/glref)
target_link_libraries(scale_gl PRIVATE vkphong_scenefile vkphong_image PkgConfig::OSMESA vkphong_warnings)
# Generated grids, a chain and random trees: vkphong capture against scale_gl, the viewer, vkcube.
vkphong_script_bench(scale_bench "vkphong capture against OSMesa at scale"
  ARGS --gl $<TARGET_FILE:scale_gl> DEPENDS scale_gl)
# One capture's start-up (cold and warm caches) against the OSMesa program drawing the same scene.
vkphong_script_bench(startup_bench "a capture's start-up against OSMesa")
# The scene loader alone in a loop (bench/load_bench.py --loader): a file that builds against older trees too.
add_executable(load_loop load_loop.cpp)
target_link_libraries(load_loop PRIVATE vkphong_scenefile vkphong_warnings)
# Scene loading in ms per MB against another build (capture's load, traversal and setup
# phases of generated scenes, and load_loop's loader alone), or bench/load_bench.py --baseline OLD.
vkphong_script_bench(load_bench "scene loading, ms per MB"
  ARGS --loader $<TARGET_FILE:load_loop> DEPENDS load_loop)
# The viewer's frame against vkcube's at 1280 x 720 under Xvfb (issue 23, part 4); the torus needs assimp.
vkphong_script_bench(viewer_bench "the viewer's frame against vkcube's")
