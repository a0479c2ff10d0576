# Tests of vision/.
softbench_add_test(vision_growing_neural_gas_test SOURCES growing_neural_gas_test.cc LIBS softbench::vision)
softbench_add_test(vision_neural_gas_test SOURCES neural_gas_test.cc LIBS softbench::vision)
softbench_add_test(vision_color_segmentation_test SOURCES color_segmentation_test.cc LIBS softbench::vision)
softbench_add_test(vision_chan_vese_test SOURCES chan_vese_test.cc LIBS softbench::vision)
softbench_add_test(vision_metrics_test SOURCES metrics_test.cc LIBS softbench::vision)
softbench_add_test(vision_contour_tracker_test SOURCES contour_tracker_test.cc LIBS softbench::vision)
softbench_add_test(vision_frame_source_test SOURCES frame_source_test.cc LIBS softbench::vision)
softbench_add_test(vision_node_order_test SOURCES node_order_test.cc LIBS softbench::vision)
