# The scene core: matrix stack, traversal, light placement, the pose and its clamp, animation,
# camera fit and projection. Scenes are written as scene text (the scenefile reader); the
# orthographic test also drives the viewer's orbit camera.
vkphong_add_unit_test(scene_tests
  SOURCES matrix_stack_test.cpp mesh_test.cpp traverse_test.cpp light_placement_test.cpp
          animation_test.cpp camera_fit_test.cpp orthographic_test.cpp pose_test.cpp draw_names_test.cpp
          traversal_trace_test.cpp transform_op_test.cpp
  LIBS vkphong_scenefile vkphong_viewer_controls nlohmann_json::nlohmann_json)
