# FFmpeg's decoding alone (vision/video_decoder.h), for the decoder program and its tests.
softbench_library(video_decode
  SOURCES video_decoder.cc
  PUBLIC_LIBS opencv_core PkgConfig::LIBAV)  # headers only of common/ and dataset/
add_executable(softbench-video-decoder video_decoder_main.cc)
target_compile_options(softbench-video-decoder PRIVATE ${SOFTBENCH_WARNINGS})
target_link_libraries(softbench-video-decoder PRIVATE softbench::video_decode)
softbench_sanitizer_defaults(softbench-video-decoder)
set_target_properties(softbench-video-decoder PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/apps)

# softbench_vision: segmentation, neural-gas tracking, baselines and metrics (issue 3).
# Depends on OpenCV, FFmpeg (video input) and Eigen (and the plain dataset types) only: never on sim/ or MuJoCo.
softbench_library(vision
  SOURCES
    chan_vese.cc
    color_segmentation.cc
    contour_tracker.cc
    dataset_evaluation.cc
    evaluation_report.cc
    frame_source.cc
    growing_neural_gas.cc
    hsv_color.cc
    hsv_threshold.cc
    metrics.cc
    neural_gas.cc
    node_order.cc
    node_projection.cc
    outline_match.cc
    overlay.cc
    recording_export.cc
    recording_import.cc
    track_recording.cc
    tracker_settings.cc
    video_decoder_process.cc
  PUBLIC_LIBS softbench::common softbench::geometry softbench::dataset softbench::video_decode Eigen3::Eigen
    nlohmann_json::nlohmann_json ${OpenCV_LIBS})
# Videos are decoded by a program of their own, run as a child process (vision/video_decoder_process.h
# says why). It sits beside softbench in the build tree; test programs elsewhere find it by this path.
add_dependencies(softbench_vision softbench-video-decoder)
target_compile_definitions(softbench_vision PRIVATE
  SOFTBENCH_VIDEO_DECODER_BUILD_PATH="$<TARGET_FILE:softbench-video-decoder>")
