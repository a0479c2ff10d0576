# softbench_geometry: points, closed polygons, point-to-polyline distance, the Hausdorff distance
# (paper eqs. 2-3) and the outer boundaries of a mask with the one rule for "largest". Below dataset/,
# so the truth checks, sim, vision and learning all measure with it. Depends on OpenCV core and
# imgproc only (learning/ sees no OpenCV through geometry/point.h and geometry/point_sets.h).
softbench_library(geometry
  SOURCES hausdorff.cc mask_boundary.cc point_sets.cc polygon.cc
  PUBLIC_LIBS softbench::common opencv_core
  PRIVATE_LIBS opencv_imgproc)
