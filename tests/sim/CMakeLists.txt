softbench_add_test(sim_scene_test SOURCES scene_test.cc LIBS softbench::sim)
softbench_add_test(sim_interaction_script_test SOURCES interaction_script_test.cc LIBS softbench::sim)
softbench_add_test(sim_barrett_hand_test SOURCES barrett_hand_test.cc LIBS softbench::sim Eigen3::Eigen)
softbench_add_test(sim_sweep_test SOURCES sweep_test.cc LIBS softbench::sim)
softbench_add_test(sim_ground_truth_test SOURCES ground_truth_test.cc LIBS softbench::sim)
softbench_add_test(sim_offscreen_renderer_test SOURCES offscreen_renderer_test.cc LIBS softbench::sim)
softbench_add_test(sim_simulator_test SOURCES simulator_test.cc LIBS softbench::sim LABELS sim)
softbench_add_test(sim_dataset_writer_test SOURCES dataset_writer_test.cc LIBS softbench::sim LABELS sim)

# The hand model loads in Debian's own MuJoCo tools without a warning (issue 2).
find_program(MUJOCO_COMPILE mujoco-compile)
find_program(MUJOCO_TESTSPEED mujoco-testspeed)
if(MUJOCO_COMPILE AND MUJOCO_TESTSPEED)
  add_test(NAME sim_hand_loads_in_mujoco_tools
    COMMAND sh -c "out=$(${MUJOCO_COMPILE} ${SOFTBENCH_SOURCE_DIR}/models/barrett_bh8.xml ${CMAKE_BINARY_DIR}/barrett_bh8.mjb 2>&1; ${MUJOCO_TESTSPEED} ${SOFTBENCH_SOURCE_DIR}/models/barrett_bh8.xml 200 2>&1); echo \"$out\"; echo \"$out\" | grep -qi -e warning -e error && exit 1; echo \"$out\" | grep -q 'Steps per second'"
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(sim_hand_loads_in_mujoco_tools PROPERTIES LABELS sim)
endif()
softbench_add_test(sim_material_compression_test SOURCES material_compression_test.cc LIBS softbench::sim LABELS sim)
softbench_add_test(sim_camera_model_test SOURCES camera_model_test.cc LIBS softbench::sim)
softbench_add_test(sim_clutter_test SOURCES clutter_test.cc LIBS softbench::sim)
