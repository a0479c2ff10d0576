#pragma once
// Line plots as PNG files, drawn by gnuplot (Debian's gnuplot-nox, pngcairo terminal) run as a
// subprocess: softbench hands it data series and labels, gnuplot draws the axes, ticks and legend.
// gnuplot is started with a script file (no shell), every string reaches it single-quoted, and the
// data go inline in the script as `$D0 << EOD` blocks.
#include <filesystem>
#include <string>
#include <vector>

namespace softbench {

// One curve of a plot.
struct PlotSeries {
  std::string title;                 // legend entry; "" = not in the legend
  std::vector<double> x;             // abscissae; NaN in x or y leaves a gap
  std::vector<double> y;             // ordinates, as many as x
  std::vector<size_t> breaks;        // indices before which the line is lifted (separate paths in one series)
  std::string style = "lines";       // gnuplot style: "lines", "points", "linespoints", "steps"
  std::string color;                 // "#rrggbb"; "" = gnuplot's next colour
  double line_width = 1.5;           // in gnuplot's units (1 = 1 px at pngcairo's default)
  bool second_axis = false;          // plotted against the right-hand axis (y2)
};

// A shaded interval along x (a contact), behind the curves.
struct PlotBand {
  double x_from = 0;
  double x_to = 0;
  std::string color = "#88cc88";     // "#rrggbb", drawn 25 % opaque
};

// A vertical line at x (an event such as a breakaway), with an optional label at its top.
struct PlotMarker {
  double x = 0;
  std::string label;
  std::string color = "#cc0000";
};

struct Plot {
  std::string title;
  std::string x_label;
  std::string y_label;
  std::string y2_label;              // shown when a series uses the second axis
  int width_px = 960;                // PNG size, 64..4096
  int height_px = 320;
  std::vector<PlotSeries> series;    // at least one
  std::vector<PlotBand> bands;
  std::vector<PlotMarker> markers;
  bool image_coordinates = false;    // y grows downwards and one px on x is one px on y (pixel plots)
  double x_min = 0, x_max = 0;       // fixed x range when x_min < x_max; else gnuplot's autoscale
  double y_min = 0, y_max = 0;       // the same for y

  // Throws InputError naming the plot and listing every problem (sizes, mismatched x/y, colours).
  void Validate() const;
};

// A plot and the PNG it becomes.
struct PlotJob {
  Plot plot;
  std::filesystem::path png;
};

// Where gnuplot is: a program name looked up on PATH, or a path.
struct GnuplotOptions {
  std::string program = "gnuplot";
};

// Draws every job in one gnuplot run (one process start for a whole report). Throws InputError
// "gnuplot: not found (...)" when the program cannot be started, "gnuplot failed (exit N) drawing
// 'TITLE': FIRST ERROR LINE" when it exits non-zero, and names the PNG when one was not written.
// On failure the jobs' PNGs are removed (the one being drawn may be partial).
void RenderPlots(const std::vector<PlotJob>& jobs, const GnuplotOptions& options = {});

// The gnuplot script RenderPlots runs (for tests and for reading what was asked).
std::string GnuplotScript(const std::vector<PlotJob>& jobs);

// A string as a single-quoted gnuplot string literal: quotes doubled, control characters replaced
// by spaces (inside single quotes gnuplot expands neither backquotes nor macros).
std::string GnuplotQuote(const std::string& text);

}  // namespace softbench
