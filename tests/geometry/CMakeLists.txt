# Tests of geometry/.
softbench_add_test(geometry_polygon_test SOURCES polygon_test.cc LIBS softbench::geometry)
softbench_add_test(geometry_hausdorff_test SOURCES hausdorff_test.cc LIBS softbench::geometry)
softbench_add_test(geometry_mask_boundary_test SOURCES mask_boundary_test.cc LIBS softbench::geometry opencv_imgproc)
