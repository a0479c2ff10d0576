softbench_library(dataset
  SOURCES dataset.cc image_file.cc manifest.cc png_writer.cc recorded_sensors.cc truth_checks.cc
  PUBLIC_LIBS softbench::common softbench::geometry opencv_core
  PRIVATE_LIBS nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
