softbench_add_test(dataset_test SOURCES dataset_test.cc LIBS softbench::dataset)
softbench_add_test(dataset_truth_checks_test SOURCES truth_checks_test.cc LIBS softbench::dataset ${OpenCV_LIBS})
softbench_add_test(dataset_image_file_test SOURCES image_file_test.cc LIBS softbench::dataset ${OpenCV_LIBS})
