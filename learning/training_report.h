#pragma once
// What `train` prints about a trained model: the samples and split, the resampling, the network and its
// epochs, the errors (normalised MSE and px RMS on both sets) and the repeatability floor of the data.
#include <cstdint>
#include <string>

#include "learning/contour_model.h"
#include "learning/training_data.h"

namespace softbench::learning {

// `split`, `seed` and `skip_cycles` are those the sets were made with.
std::string TrainingReport(const TrainTestSets& sets, const ContourModel& model, const std::string& split, uint64_t seed,
                           int skip_cycles);

}  // namespace softbench::learning
