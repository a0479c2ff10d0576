softbench_add_test(common_csv_test SOURCES csv_test.cc LIBS softbench::common)
softbench_add_test(common_atomic_output_test SOURCES atomic_output_test.cc LIBS softbench::common)
softbench_add_test(common_content_hash_test SOURCES content_hash_test.cc LIBS softbench::common)
softbench_add_test(common_seeded_random_test SOURCES seeded_random_test.cc LIBS softbench::common)
