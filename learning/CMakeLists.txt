# softbench_learning: contour network, scaled conjugate gradient, model database (issue 4).
# Depends on Eigen (and the dataset types) only: never on sim/, vision/, MuJoCo or OpenCV.
softbench_library(learning
  SOURCES
    baselines.cc
    comparison.cc
    contour_metrics.cc
    contour_model.cc
    contour_resampling.cc
    mlp.cc
    model_store.cc
    normalization.cc
    prediction_io.cc
    samples.cc
    scg_trainer.cc
    training_data.cc
    training_report.cc
  PUBLIC_LIBS Eigen3::Eigen softbench::common softbench::dataset
  PRIVATE_LIBS softbench::geometry nlohmann_json::nlohmann_json)
