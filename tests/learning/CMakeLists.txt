# Tests of learning/.
softbench_add_test(learning_mlp_test SOURCES mlp_test.cc LIBS softbench::learning)
softbench_add_test(learning_scg_trainer_test SOURCES scg_trainer_test.cc LIBS softbench::learning)
softbench_add_test(learning_normalization_test SOURCES normalization_test.cc LIBS softbench::learning)
softbench_add_test(learning_samples_test SOURCES samples_test.cc LIBS softbench::learning)
softbench_add_test(learning_contour_model_test SOURCES contour_model_test.cc LIBS softbench::learning)
softbench_add_test(learning_model_store_test SOURCES model_store_test.cc
  LIBS softbench::learning nlohmann_json::nlohmann_json)
softbench_add_test(learning_contour_metrics_test SOURCES contour_metrics_test.cc LIBS softbench::learning)
softbench_add_test(learning_baselines_test SOURCES baselines_test.cc LIBS softbench::learning)
softbench_add_test(learning_comparison_test SOURCES comparison_test.cc
  LIBS softbench::learning nlohmann_json::nlohmann_json)
softbench_add_test(learning_training_data_test SOURCES training_data_test.cc LIBS softbench::learning)
softbench_add_test(learning_contour_resampling_test SOURCES contour_resampling_test.cc
  LIBS softbench::learning)
