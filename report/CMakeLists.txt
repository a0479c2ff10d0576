# The pieces of `softbench report`: plots of a dataset's files, overlays, the HTML page. No sim/.
softbench_library(report
  SOURCES dataset_report.cc html_page.cc overlay_image.cc report_plots.cc
  PUBLIC_LIBS softbench::common softbench::dataset softbench::learning opencv_core
  PRIVATE_LIBS nlohmann_json::nlohmann_json opencv_imgproc opencv_imgcodecs)
