#include "common/gnuplot_plot.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>

#include "common/atomic_output.h"
#include "common/error.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;
using ::testing::HasSubstr;

// Per-process folder: other build trees run the same test at the same time.
fs::path Scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("softbench_gnuplot_test_" + std::to_string(getpid())) / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

Plot Ramp(const std::string& title) {
  Plot plot;
  plot.title = title;
  plot.x_label = "time (s)";
  plot.y_label = "counts";
  plot.width_px = 400;
  plot.height_px = 200;
  PlotSeries s;
  s.title = "ramp";
  for (int i = 0; i < 10; ++i) {
    s.x.push_back(i);
    s.y.push_back(i == 5 ? std::nan("") : i * i);
  }
  plot.series.push_back(s);
  plot.bands.push_back({2, 4});
  plot.markers.push_back({6, "breakaway"});
  return plot;
}

// Width and height from a PNG's IHDR chunk (bytes 16..23, big-endian), after checking the signature.
std::pair<uint32_t, uint32_t> PngSize(const fs::path& png) {
  const std::string bytes = ReadFile(png);
  EXPECT_GE(bytes.size(), 24u);
  EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  EXPECT_EQ(bytes.substr(12, 4), "IHDR");
  auto be32 = [&](size_t at) {
    uint32_t v = 0;
    for (size_t i = 0; i < 4; ++i) v = (v << 8) | static_cast<unsigned char>(bytes[at + i]);
    return v;
  };
  return {be32(16), be32(20)};
}

TEST(GnuplotPlotTest, WritesAPngOfTheAskedSize) {
  const fs::path dir = Scratch("size");
  Plot tall = Ramp("tall");
  tall.width_px = 300;
  tall.height_px = 500;
  RenderPlots({{Ramp("wide"), dir / "wide.png"}, {tall, dir / "tall.png"}});
  EXPECT_EQ(PngSize(dir / "wide.png"), std::make_pair(400u, 200u));
  EXPECT_EQ(PngSize(dir / "tall.png"), std::make_pair(300u, 500u));
}

TEST(GnuplotPlotTest, ImageCoordinatesAndSecondAxisAndBreaksDraw) {
  const fs::path dir = Scratch("image");
  Plot plot = Ramp("paths");
  plot.image_coordinates = true;
  plot.x_min = 0, plot.x_max = 320, plot.y_min = 0, plot.y_max = 240;
  plot.series[0].breaks = {3, 7};
  plot.series[0].color = "#123abc";
  PlotSeries right = plot.series[0];
  right.second_axis = true;
  right.style = "points";
  plot.series.push_back(right);
  RenderPlots({{plot, dir / "p.png"}});
  EXPECT_EQ(PngSize(dir / "p.png"), std::make_pair(400u, 200u));
  const std::string script = GnuplotScript({{plot, dir / "p.png"}});
  EXPECT_THAT(script, HasSubstr("set yrange [240:0]"));  // y down
  EXPECT_THAT(script, HasSubstr("axes x1y2"));
  EXPECT_THAT(script, HasSubstr("2 4\n\n3 9\n"));  // lifted before index 3
  EXPECT_THAT(script, HasSubstr("6 36\n\n7 49\n"));  // and before 7
}

TEST(GnuplotPlotTest, TitlesReachGnuplotQuotedNeverRun) {
  const fs::path dir = Scratch("quote");
  const fs::path witness = dir / "ran";
  // Backquotes would be command substitution outside single quotes; a quote would end the string.
  const std::string hostile = "it's `touch " + witness.string() + "` @macro\nnext";
  EXPECT_EQ(GnuplotQuote("it's"), "'it''s'");
  EXPECT_EQ(GnuplotQuote("a\nb"), "'a b'");
  RenderPlots({{Ramp(hostile), dir / "q.png"}});
  EXPECT_TRUE(fs::exists(dir / "q.png"));
  EXPECT_FALSE(fs::exists(witness));
}

TEST(GnuplotPlotTest, MissingGnuplotIsAnErrorNamingIt) {
  const fs::path dir = Scratch("missing");
  try {
    RenderPlots({{Ramp("r"), dir / "r.png"}}, {"/nonexistent/gnuplot"});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot: cannot run '/nonexistent/gnuplot': No such file or directory"));
    EXPECT_THAT(e.what(), HasSubstr("gnuplot-nox"));
  }
}

TEST(GnuplotPlotTest, GnuplotExitingNonZeroIsAnErrorAndLeavesNoImage) {
  const fs::path dir = Scratch("fails");
  // An unwritable output: gnuplot stops with an error on `set output`.
  try {
    RenderPlots({{Ramp("first"), dir / "a.png"}, {Ramp("second"), dir / "no" / "such" / "b.png"}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("gnuplot failed (exit 1) drawing 'second'"));
  }
  EXPECT_FALSE(fs::exists(dir / "a.png"));
  // A program that is not gnuplot at all and fails.
  EXPECT_THROW(RenderPlots({{Ramp("r"), dir / "r.png"}}, {"false"}), InputError);
}

TEST(GnuplotPlotTest, BadPlotsAreRefusedBeforeGnuplotRuns) {
  Plot plot = Ramp("bad");
  plot.series[0].y.pop_back();
  plot.series[0].color = "red";
  plot.width_px = 10;
  try {
    GnuplotScript({{plot, "x.png"}});
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("plot 'bad': width_px = 10, expected 64..4096"));
    EXPECT_THAT(e.what(), HasSubstr("10 x values and 9 y values"));
    EXPECT_THAT(e.what(), HasSubstr("color = 'red', expected #rrggbb"));
  }
  Plot empty = Ramp("empty");
  empty.series.clear();
  EXPECT_THROW(GnuplotScript({{empty, "x.png"}}), InputError);
}

}  // namespace
}  // namespace softbench
