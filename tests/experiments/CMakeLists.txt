# Tests of experiments/ (the pieces of the protocols; the whole runs are the apps CLI tests).
softbench_add_test(experiments_unseen_force_comparison_test SOURCES unseen_force_comparison_test.cc
  LIBS softbench::experiments)
softbench_add_test(experiments_regress_run_test SOURCES regress_run_test.cc LIBS softbench::experiments)
softbench_add_test(experiments_stress_sweep_test SOURCES stress_sweep_test.cc LIBS softbench::experiments)
