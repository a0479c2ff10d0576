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
  struct Mistake {
    const char* cli11_says;
    const char* command;
    const char* explained;
  };
  const Mistake mistakes[] = {
      {"--json: At Most 1 required but received 2", "eval",
       "eval: --json is given 2 times; give it once (see softbench eval --help)"},
      {"Could not convert: --frames = abc", "generate",
       "generate: --frames = 'abc': not a number (see softbench generate --help)"},
      {"The following argument was not expected: --bogus", "eval",
       "eval: unknown option --bogus (see softbench eval --help)"},
      {"The following arguments were not expected: a b", "track",
       "track: unexpected arguments a, b (see softbench track --help)"},
      {"The following arguments were not expected: 3 --frams", "generate",
       "generate: unknown option --frams (see softbench generate --help)"},
      {"input is required", "track", "track: missing INPUT (see softbench track --help)"},
      // What CLI11 already says well stays as it is.
      {"--scene excludes --sweep", "generate", "generate: --scene excludes --sweep (see softbench generate --help)"},
  };
  for (const Mistake& m : mistakes) {
    EXPECT_EQ(ExplainParseError(m.cli11_says, m.command, kCommands, {}), m.explained) << m.cli11_says;
  }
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
