# softbench_experiments: the protocols that combine the simulator, the tracker and the learning
# (issue 18): what `softbench compare` and `softbench regress` run. Options struct -> report value type -> ToJson, tested
# directly; apps/ only parses flags and prints.
softbench_library(experiments
  SOURCES regress_run.cc regress_suite.cc learning_curve.cc stress_sweep.cc unseen_force_comparison.cc unseen_force_table.cc
  PUBLIC_LIBS softbench::sim softbench::vision softbench::learning softbench::dataset softbench::common
    nlohmann_json::nlohmann_json ${OpenCV_LIBS})
