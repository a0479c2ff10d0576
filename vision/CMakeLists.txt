# softbench_vision: segmentation, neural-gas tracking, baselines and metrics (issue 3).
# Depends on OpenCV, FFmpeg (video input) and Eigen (and the plain dataset types) only: never on sim/ or MuJoCo.
softbench_library(vision
  SOURCES
    chan_vese.cc
    color_segmentation.cc
    contour_tracker.cc
    dataset_evaluation.cc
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
    polygon.cc
    recording_import.cc
    track_recording.cc
    video_decoder.cc
  PUBLIC_LIBS softbench::common softbench::dataset Eigen3::Eigen ${OpenCV_LIBS} PkgConfig::LIBAV)
