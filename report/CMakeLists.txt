# The pieces of `softbench report`: plots of a dataset's files, overlays, the HTML page. No sim/.
softbench_library(report
  SOURCES html_page.cc overlay_image.cc report_plots.cc
  PUBLIC_LIBS softbench::common softbench::dataset opencv_core
  PRIVATE_LIBS opencv_imgproc)
