#include "apps/parse_errors.h"

#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

namespace softbench::apps {
namespace {

using ::testing::HasSubstr;

const std::vector<std::string> kCommands = {"generate", "track", "eval", "train"};

TEST(ParseErrorsTest, CommonMistakesAreSaidInWordsWithTheHelpPageToRead) {
  EXPECT_EQ(ExplainParseError("--json: At Most 1 required but received 2", "eval", kCommands, {}),
            "eval: --json is given 2 times; give it once (see softbench eval --help)");
  EXPECT_EQ(ExplainParseError("Could not convert: --frames = abc", "generate", kCommands, {}),
            "generate: --frames = 'abc': not a number (see softbench generate --help)");
  EXPECT_EQ(ExplainParseError("The following argument was not expected: --bogus", "eval", kCommands, {}),
            "eval: unknown option --bogus (see softbench eval --help)");
  EXPECT_EQ(ExplainParseError("The following arguments were not expected: a b", "track", kCommands, {}),
            "track: unexpected arguments a, b (see softbench track --help)");
  EXPECT_EQ(ExplainParseError("The following arguments were not expected: 3 --frams", "generate", kCommands, {}),
            "generate: unknown option --frams (see softbench generate --help)");
  EXPECT_EQ(ExplainParseError("input is required", "track", kCommands, {}),
            "track: missing INPUT (see softbench track --help)");
  // What CLI11 already says well stays as it is.
  EXPECT_EQ(ExplainParseError("--scene excludes --sweep", "generate", kCommands, {}),
            "generate: --scene excludes --sweep (see softbench generate --help)");
}

TEST(ParseErrorsTest, AMistypedCommandIsNamedWithTheClosestOne) {
  EXPECT_EQ(ExplainParseError("A subcommand is required", "", kCommands, {"evl", "ds"}),
            "unknown command 'evl'; did you mean 'eval'? (commands: generate, track, eval, train) "
            "(see softbench --help)");
  EXPECT_THAT(ExplainParseError("A subcommand is required", "", kCommands, {"xyzzy"}),
              HasSubstr("unknown command 'xyzzy' (commands:"));
  EXPECT_THAT(ExplainParseError("A subcommand is required", "", kCommands, {}),
              HasSubstr("no command given; one of: generate, track, eval, train"));
}

TEST(ParseErrorsTest, NamesTheSubcommandThatWasBeingParsed) {
  CLI::App app;
  app.require_subcommand(1);
  std::string out;
  CLI::App* eval = app.add_subcommand("eval");
  eval->add_option("--json", out);
  app.add_subcommand("track");
  const char* argv[] = {"softbench", "eval", "--json", "a", "--json", "b"};
  try {
    app.parse(6, argv);
    FAIL() << "a repeated --json must not parse";
  } catch (const CLI::ParseError& e) {
    EXPECT_EQ(ExplainParseError(app, e, 6, argv),
              "eval: --json is given 2 times; give it once (see softbench eval --help)");
  }
  CLI::App fresh;
  fresh.require_subcommand(1);
  fresh.add_subcommand("eval");
  fresh.add_subcommand("track");
  const char* typo[] = {"softbench", "trak", "x"};
  try {
    fresh.parse(3, typo);
    FAIL() << "an unknown command must not parse";
  } catch (const CLI::ParseError& e) {
    EXPECT_THAT(ExplainParseError(fresh, e, 3, typo), HasSubstr("unknown command 'trak'; did you mean 'track'?"));
  }
}

}  // namespace
}  // namespace softbench::apps
