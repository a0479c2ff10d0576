# A link graph breaking each rule of cmake/SoftbenchLayering.cmake once, for layering_links_self_test
# (tests/layering_link_test.sh): configuring it must fail and name every violation below.
cmake_minimum_required(VERSION 3.20)
project(layering_link_fixture LANGUAGES NONE)
include(${SOFTBENCH_SOURCE_DIR}/cmake/SoftbenchLayering.cmake)

foreach(name common dataset sim video_decode vision learning experiments report helper)
  add_library(softbench_${name} INTERFACE)
  add_library(softbench::${name} ALIAS softbench_${name})
endforeach()
add_library(mujoco::mujoco INTERFACE IMPORTED)

# Allowed: report may link sim; learning and vision link dataset and common.
target_link_libraries(softbench_report INTERFACE softbench::sim softbench::vision)
target_link_libraries(softbench_dataset INTERFACE softbench::common)
target_link_libraries(softbench_learning INTERFACE softbench::dataset)
# vision reaches sim through a helper, behind $<LINK_ONLY:...>.
target_link_libraries(softbench_helper INTERFACE $<LINK_ONLY:softbench::sim>)
target_link_libraries(softbench_vision INTERFACE softbench::dataset softbench::helper)
# learning links MuJoCo's library file, and vision.
target_link_libraries(softbench_learning INTERFACE /usr/lib/x86_64-linux-gnu/libmujoco.so.2.2.2 softbench::vision)
# dataset links learning; video_decode links MuJoCo's target; common links dataset (a cycle).
target_link_libraries(softbench_dataset INTERFACE $<$<BOOL:ON>:softbench::learning>)
target_link_libraries(softbench_video_decode INTERFACE mujoco::mujoco)
target_link_libraries(softbench_common INTERFACE softbench::dataset)
# learning links a layer above it.
target_link_libraries(softbench_learning INTERFACE softbench::experiments)

softbench_check_layering()
