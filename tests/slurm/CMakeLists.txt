# issue 11's real Slurm test: a private munged, slurmctld and slurmd on this machine
# (cluster.sh), ports chosen at run time. 77 = skipped, with the reason: the daemons cannot
# run here (never reported as passed). RUN_SERIAL: its waits have timeouts, and four
# array tasks on two cores are slow enough without other tests beside them. Label
# third-party-tools: not in the asan test preset (CMakePresets.json says why).

# The cluster alone (a trivial array job): tells a cluster problem from a vkphong one.
add_test(NAME slurm_cluster_smoke COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_smoke_test.sh)
set_tests_properties(slurm_cluster_smoke PROPERTIES
  SKIP_RETURN_CODE 77 TIMEOUT 180 RUN_SERIAL TRUE LABELS "slurm;third-party-tools")

# The 4-task sweep of the robot arm against a single-process run (needs build/vkphong).
add_test(NAME slurm_array_sweep
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/slurm_array_test.sh $<TARGET_FILE:vkphong>
          ${CMAKE_SOURCE_DIR}/assets/scenes/robot_arm.json)
set_tests_properties(slurm_array_sweep PROPERTIES
  ENVIRONMENT "${VKPHONG_TEST_ENV}"
  SKIP_RETURN_CODE 77 TIMEOUT 300 RUN_SERIAL TRUE LABELS "slurm;third-party-tools")
