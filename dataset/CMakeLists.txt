softbench_library(dataset
  SOURCES dataset.cc manifest.cc recorded_sensors.cc truth_checks.cc
  PUBLIC_LIBS softbench::common
  PRIVATE_LIBS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
