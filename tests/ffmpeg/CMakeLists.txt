# `capture -o -` read by ffmpeg (a tool nobody here wrote). 77 = skipped: no ffmpeg.
# Label third-party-tools: not in the asan test preset (CMakePresets.json says why).
add_test(NAME ffmpeg_raw_frames
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/raw_frames_test.sh $<TARGET_FILE:vkphong>
          ${CMAKE_SOURCE_DIR}/assets/scenes/robot_arm.json)
set_tests_properties(ffmpeg_raw_frames PROPERTIES
  ENVIRONMENT "${VKPHONG_TEST_ENV}" SKIP_RETURN_CODE 77 TIMEOUT 180 LABELS third-party-tools)
