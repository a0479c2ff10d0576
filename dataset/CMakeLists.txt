softbench_library(dataset
  SOURCES dataset.cc image_file.cc truth_checks.cc
  PUBLIC_LIBS softbench::common
  PRIVATE_LIBS nlohmann_json::nlohmann_json opencv_core opencv_imgproc opencv_imgcodecs)
