# softbench_sim: MuJoCo scenes, off-screen rendering, sensors and ground truth (issue 2).
# The only library that knows MuJoCo.
find_package(mujoco REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# Debian's MuJoCo CMake package lists /usr/include/libqhull_r, absent without libqhull-dev.
if(NOT EXISTS /usr/include/libqhull_r)
  set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES /usr/include)
endif()

softbench_library(sim
  SOURCES
    barrett_hand.cc
    camera_model.cc
    ground_truth.cc
    hand_sensors.cc
    interaction_script.cc
    material_compression.cc
    mjcf_builder.cc
    model_loader.cc
    mujoco_errors.cc
    offscreen_renderer.cc
    physics_profile.cc
    scene.cc
    simulator.cc
    dataset_writer.cc
    sweep.cc
  PUBLIC_LIBS softbench::common softbench::geometry softbench::dataset mujoco::mujoco opencv_core opencv_imgproc
  PRIVATE_LIBS PkgConfig::OSMESA opencv_imgcodecs nlohmann_json::nlohmann_json)
target_compile_definitions(softbench_sim PRIVATE SOFTBENCH_SOURCE_DIR="${SOFTBENCH_SOURCE_DIR}")
