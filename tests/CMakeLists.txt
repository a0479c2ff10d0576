add_subdirectory(common)
add_subdirectory(geometry)
add_subdirectory(dataset)
if(SOFTBENCH_BUILD_SIM)
  add_subdirectory(sim)
  add_subdirectory(experiments)
endif()
add_subdirectory(vision)
add_subdirectory(learning)
add_subdirectory(report)
add_subdirectory(apps)

# The layering (docs/architecture.md, "Layers"): no #include of a layer above or beside (sim/ and
# MuJoCo below the simulator, vision <-> learning, dataset and common above themselves), each rule
# shown to fire on planted violations, and the configure-time link check (cmake/SoftbenchLayering.cmake)
# shown to fire on a fixture graph. Each well under a second.
add_test(NAME layering_includes COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh ${SOFTBENCH_SOURCE_DIR})
add_test(NAME layering_includes_self_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_test.sh --self-test)
add_test(NAME layering_links_self_test
  COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/layering_link_test.sh ${CMAKE_COMMAND} ${SOFTBENCH_SOURCE_DIR})
set_tests_properties(layering_includes layering_includes_self_test layering_links_self_test
  PROPERTIES LABELS unit TIMEOUT 30)
