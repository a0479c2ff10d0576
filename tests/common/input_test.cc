// The bounded reading layer: ReadFile (common/input_file.h), ParseJson (common/json_input.h), the field
// reader every JSON format uses (common/json_fields.h) and the output guard (common/output_guard.h).
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <string>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/json_fields.h"
#include "common/json_number.h"
#include "common/output_guard.h"
#include "tests/common/matchers.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;

class InputTest : public TempDirTest {};

std::string Nested(int depth) { return std::string(depth, '[') + std::string(depth, ']'); }

TEST_F(InputTest, ReadFileRefusesDevicesFifosAndFilesOverTheLimit) {
  EXPECT_THAT([] { ReadFile("/dev/zero"); }, ThrowsMessage<InputError>(HasSubstr("/dev/zero: not a regular file")));
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_THAT([&] { ReadFile(fifo); }, ThrowsMessage<InputError>(HasSubstr("fifo: not a regular file")));
  WriteFileAtomically(dir_ / "f.txt", std::string(2000, 'x'));
  EXPECT_EQ(ReadFile(dir_ / "f.txt", 2000).size(), 2000u);
  EXPECT_THAT([&] { ReadFile(dir_ / "f.txt", 1999); },
              ThrowsMessage<InputError>(HasSubstr("f.txt: larger than 1999 bytes, the limit for this kind of file")));
  EXPECT_THAT([&] { ReadFile(dir_); }, ThrowsMessage<InputError>(HasSubstr("is a folder, expected a file")));
  EXPECT_THAT([&] { ReadFile(dir_ / "none"); }, ThrowsMessage<InputError>(HasSubstr("cannot open (missing")));
}

TEST(JsonInputTest, RefusesNestingBeyondTheLimitBeforeBuildingTheValue) {
  EXPECT_NO_THROW(ParseJson(Nested(kMaxJsonDepth), "ok.json"));
  EXPECT_THAT([] { ParseJson(Nested(kMaxJsonDepth + 1), "f.json"); },
              ThrowsMessage<InputError>(HasSubstr("f.json: JSON nested deeper than 64 levels")));
  // The depth that overflowed the stack, inside an object as a field of the wrong type would be.
  EXPECT_THAT([] { ParseJson("{\"fps\": " + Nested(100000) + "}", "deep.json"); },
              ThrowsMessage<InputError>(HasSubstr("deep.json: JSON nested deeper than 64 levels")));
  // A syntax error (a file cut short) is an InputError naming the file, in every reader's words.
  EXPECT_THAT([] { ParseJson("{\"a\": [1, 2", "cut.json"); },
              ThrowsMessage<InputError>(StartsWith("cut.json: not valid JSON (")));
}

// One wording for every reader: FILE: NAME = VALUE, expected WHAT; NAME is missing; unknown field NAME.
TEST(JsonFieldsTest, NamesTheFileAndTheDottedFieldInEveryError) {
  const nlohmann::json j = ParseJson(R"({"a": {"n": 1.5, "list": [1, "x"], "big": 4294967298, "neg": -1, "extra": 0}, "s": 3})", "f.json");
  const JsonFields root(j, "f.json");
  const JsonFields a = root.Child("a");
  const auto error = [](auto&& read) {
    try {
      read();
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error([&] { a.Get<int>("n"); }), "f.json: a.n = 1.5, expected an integer");
  EXPECT_EQ(error([&] { a.Get<int>("big"); }), "f.json: a.big = 4294967298, expected an integer in [-2147483648, 2147483647]");
  EXPECT_EQ(error([&] { a.Get<uint64_t>("neg"); }), "f.json: a.neg = -1, expected an integer in [0, 18446744073709551615]");
  EXPECT_EQ(error([&] { a.Get<std::vector<double>>("list"); }), "f.json: a.list[1] = \"x\", expected a number");
  EXPECT_EQ(error([&] { a.Get<std::array<double, 3>>("list"); }), "f.json: a.list = [1,\"x\"], expected an array of 3 values");
  EXPECT_EQ(error([&] { a.Get<double>("gone"); }), "f.json: a.gone is missing");
  EXPECT_EQ(error([&] { a.Number("n", 2, 3); }), "f.json: a.n = 1.5, expected a number in [2, 3]");
  EXPECT_EQ(error([&] { root.Get<std::string>("s"); }), "f.json: s = 3, expected a string");
  EXPECT_EQ(error([&] { root.Child("s"); }), "f.json: s = 3, expected a JSON object");
  EXPECT_EQ(error([&] { JsonFields(nlohmann::json::array(), "g.json"); }), "g.json: the document = [], expected a JSON object");
  EXPECT_EQ(a.Get<double>("n"), 1.5);
  EXPECT_EQ(a.Get<int>("absent", 7), 7);
  int kept = 4;
  a.Read("absent", kept);
  EXPECT_EQ(kept, 4);
  // Only what was asked about is known.
  EXPECT_EQ(error([&] { a.RejectUnknown(); }), "f.json: unknown field a.extra, expected one of absent, big, gone, list, n, neg");
}

// NumberOrNull writes an unmeasured figure as null; NumberOrNaN reads it back as NaN.
TEST(JsonFieldsTest, NullAndNaNAreOneRule) {
  const nlohmann::json j = {{"measured", NumberOrNull(0.25)}, {"unmeasured", NumberOrNull(std::nan(""))}, {"text", "x"}};
  EXPECT_TRUE(j["unmeasured"].is_null());
  const JsonFields f(j, "r.json");
  EXPECT_EQ(f.NumberOrNaN("measured"), 0.25);
  EXPECT_TRUE(std::isnan(f.NumberOrNaN("unmeasured")));
  EXPECT_TRUE(std::isnan(f.NumberOrNaN("absent")));
  EXPECT_THAT([&] { f.NumberOrNaN("text"); }, ThrowsMessage<InputError>(HasSubstr("r.json: text = \"x\", expected a number or null")));
}

TEST(JsonInputTest, MessagesShowAShortValue) {
  EXPECT_EQ(JsonForMessage(nlohmann::json(5)), "5");
  const std::string shown = JsonForMessage(nlohmann::json(std::string(1000, 'a')));
  EXPECT_EQ(shown.size(), 60u);
  EXPECT_THAT(shown, ::testing::EndsWith("..."));
}

TEST_F(InputTest, OutputGuardRefusesAnOutputThatIsHoldsOrLiesInsideAnInput) {
  const fs::path ds = dir_ / "ds";
  fs::create_directories(ds / "frames");
  const std::vector<fs::path> inputs = {ds / "frames", ds / "sensors.csv"};
  EXPECT_THAT([&] { CheckOutputSparesInputs(ds / "frames", inputs, "--overlay"); },
              ThrowsMessage<InputError>(HasSubstr("is an input of this command")));
  EXPECT_THAT([&] { CheckOutputSparesInputs(ds, inputs, "--overlay"); },
              ThrowsMessage<InputError>(HasSubstr("holds the input")));
  EXPECT_THAT([&] { CheckOutputSparesInputs(ds / "frames" / "x.png", inputs, "--out"); },
              ThrowsMessage<InputError>(HasSubstr("lies inside the input")));
  // Another spelling of the same place: "..", a trailing slash, a symbolic link.
  EXPECT_THROW(CheckOutputSparesInputs(ds / "frames" / ".." / "sensors.csv", inputs, "--out"), InputError);
  EXPECT_THROW(CheckOutputSparesInputs(ds.string() + "/frames/", inputs, "--out"), InputError);
  fs::create_directory_symlink(ds, dir_ / "link");
  EXPECT_THROW(CheckOutputSparesInputs(dir_ / "link" / "frames", inputs, "--out"), InputError);
  // Beside the inputs is fine, also inside the dataset folder itself (not an input here).
  EXPECT_NO_THROW(CheckOutputSparesInputs(ds / "track.csv", inputs, "--out"));
  EXPECT_NO_THROW(CheckOutputSparesInputs(ds / "frames2", inputs, "--out"));
  EXPECT_NO_THROW(CheckOutputsSpareInputs({{"--json", ""}, {"--out", ds / "overlay"}}, inputs));
}

TEST(OutputGuardTest, SafePathComponents) {
  for (const char* ok : {"round_ball", "a.b-c_1", "X"}) EXPECT_TRUE(IsSafePathComponent(ok)) << ok;
  for (const char* bad : {"", ".", "..", "../x", "a/b", ".hidden", "a b", "a\\b", "x\n"}) {
    EXPECT_FALSE(IsSafePathComponent(bad)) << bad;
  }
  EXPECT_FALSE(IsSafePathComponent(std::string(101, 'a')));
}

}  // namespace
}  // namespace softbench
