#include "learning/model_store.h"

#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>

#include <nlohmann/json.hpp>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "common/atomic_output.h"
#include "common/error.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"
#include "tests/learning/synthetic_contours.h"

namespace softbench::learning {
namespace {
namespace fs = std::filesystem;

ContourModel SmallModel(int nodes = 6) {
  const SampleSet all = testing::MakeUniformSamples(80, nodes);
  const Split split = SplitRandom(all.size(), 0.25, 2);
  TrainOptions options;
  options.hidden = 12;
  options.scg.max_epochs = 50;
  ContourModel m = TrainContourModel(all.Subset(split.train), all.Subset(split.test), options).model;
  m.object = "round_ball";
  m.training.dataset = "/data/round_ball_320x240";
  m.training.track = "/data/round_ball_320x240/track.csv";
  return m;
}

// A per-process folder (other build trees may run the same tests at the same time), removed at exit.
const fs::path& TestRoot() {
  static const ProcessTempDir root("softbench_model_store_test_");
  return root.path();
}

fs::path TempDir(const std::string& name) {
  const fs::path d = TestRoot() / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

// The InputError message of ModelFromJson(text, "m.json", expected_node_count), or "" when it reads.
std::string ModelErrorOf(const std::string& text, int expected_node_count = -1) {
  try {
    ModelFromJson(text, "m.json", expected_node_count);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string ReplaceOnce(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(ModelStoreTest, SaveLoadPredictIsBitExact) {
  const ContourModel model = SmallModel();
  const fs::path file = TempDir("exact") / "ball.json";
  SaveModel(file, model);
  const ContourModel back = LoadModel(file);
  EXPECT_EQ(back.network.parameters(), model.network.parameters());  // exact equality
  EXPECT_EQ(back.input_normalization.lower, model.input_normalization.lower);
  EXPECT_EQ(back.output_normalization.span, model.output_normalization.span);
  const SampleSet queries = testing::MakeUniformSamples(17, 6, 99);
  const Eigen::MatrixXd a = model.Predict(queries.inputs), b = back.Predict(queries.inputs);
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), sizeof(double) * a.size()));
  EXPECT_EQ(back.object, "round_ball");
  EXPECT_EQ(back.node_count, 6);
  EXPECT_EQ(back.training.dataset, "/data/round_ball_320x240");
  EXPECT_EQ(back.training.epochs, model.training.epochs);
  EXPECT_DOUBLE_EQ(back.training.train_mse, model.training.train_mse);
  EXPECT_EQ(back.software_version, model.software_version);
}

TEST(ModelStoreTest, RejectsATruncatedFileNamingIt) {
  const std::string text = ModelToJson(SmallModel());
  const fs::path file = TempDir("truncated") / "cut.json";
  WriteFileAtomically(file, text.substr(0, text.size() / 2));
  EXPECT_THAT([&] { LoadModel(file); },
              ThrowsMessage<InputError>(StartsWith(file.string() + ": not valid JSON (")));
}

TEST(ModelStoreTest, RejectsAnotherVersion) {
  const std::string text = ReplaceOnce(ModelToJson(SmallModel()), "\"version\": 1", "\"version\": 2");
  EXPECT_THAT(ModelErrorOf(text), HasSubstr("m.json: version = 2, expected 1"));
}

TEST(ModelStoreTest, RejectsAnotherFormat) {
  const std::string text = ReplaceOnce(ModelToJson(SmallModel()), "softbench-contour-model", "softbench-dataset");
  EXPECT_THAT(ModelErrorOf(text),
              HasSubstr("m.json: format = \"softbench-dataset\", expected \"softbench-contour-model\""));
}

TEST(ModelStoreTest, RejectsAModelForAnotherNodeCount) {
  const std::string text = ModelToJson(SmallModel());
  EXPECT_THAT(ModelErrorOf(text, 55), HasSubstr("m.json: node_count = 6, expected 55"));
  // A header whose node count disagrees with the network's outputs.
  EXPECT_THAT(ModelErrorOf(ReplaceOnce(text, "\"node_count\": 6", "\"node_count\": 7")),
              HasSubstr("m.json: network.outputs = 12, expected 14 (2 × node_count)"));
}

TEST(ModelStoreTest, RejectsAWeightArrayOfTheWrongLengthOrAValueThatIsNotHexFloat) {
  ContourModel m = SmallModel();
  nlohmann::json j = nlohmann::json::parse(ModelToJson(m));
  j["network"]["w2"].erase(0);
  EXPECT_THAT(ModelErrorOf(j.dump()),
              HasSubstr("m.json: network.w2 has 143 values, expected 144 (outputs 12 × hidden 12)"));
  j = nlohmann::json::parse(ModelToJson(m));
  j["network"]["b1"][3] = "0x1.zzp+0";
  EXPECT_THAT(ModelErrorOf(j.dump()),
              HasSubstr("m.json: network.b1[3] = \"0x1.zzp+0\", expected a hex-float number"));
  j = nlohmann::json::parse(ModelToJson(m));
  j.erase("normalization");
  EXPECT_THAT(ModelErrorOf(j.dump()), HasSubstr("m.json: normalization is missing"));
}

TEST(ModelStoreTest, ListsAFolderOneLinePerModelIncludingInvalidOnes) {
  const fs::path dir = TempDir("database");
  SaveModel(dir / "b_ball.json", SmallModel());
  WriteFileAtomically(dir / "a_broken.json", "{\"format\": \"softbench-contour-model\"");
  WriteFileAtomically(dir / "notes.txt", "not a model");
  WriteFileAtomically(dir / "dataset.json", "{\"format\": \"softbench-dataset\", \"version\": 1}");
  const std::vector<ModelListing> list = ListModels(dir);
  ASSERT_EQ(list.size(), 2u);
  EXPECT_FALSE(list[0].valid);
  EXPECT_THAT(FormatListing(list[0]), StartsWith("a_broken.json  INVALID: "));
  EXPECT_TRUE(list[1].valid);
  EXPECT_THAT(FormatListing(list[1]), StartsWith("b_ball.json  object=round_ball nodes=6 hidden=12 epochs="));
  EXPECT_THAT(FormatListing(list[1]), HasSubstr("dataset=/data/round_ball_320x240"));
  EXPECT_THAT([&] { ListModels(dir / "missing"); }, ThrowsMessage<InputError>(HasSubstr("missing: not a folder")));
}

TEST(ModelStoreTest, KeepsSkippedCyclesAndReadsOlderFilesWithoutThemAsZero) {
  ContourModel model = SmallModel();
  model.training.skip_cycles = 2;
  const fs::path dir = TempDir("skip");
  SaveModel(dir / "m.json", model);
  EXPECT_EQ(LoadModel(dir / "m.json").training.skip_cycles, 2);
  std::ifstream in(dir / "m.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  {
    std::ofstream(dir / "old.json") << ReplaceOnce(text, "\"skip_cycles\": 2,", "");
  }
  EXPECT_EQ(LoadModel(dir / "old.json").training.skip_cycles, 0);
  {
    std::ofstream(dir / "bad.json") << ReplaceOnce(text, "\"skip_cycles\": 2", "\"skip_cycles\": -1");
  }
  EXPECT_THAT([&] { LoadModel(dir / "bad.json"); },
              ThrowsMessage<InputError>(HasSubstr("training.skip_cycles = -1, expected >= 0")));
}

}  // namespace
}  // namespace softbench::learning
