#include "common/gnuplot_plot.h"

#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <set>
#include <sstream>
#include <system_error>

#include "common/atomic_output.h"
#include "common/error.h"
#include "common/temporary_folder.h"

extern char** environ;

namespace softbench {
namespace fs = std::filesystem;

namespace {

bool IsColor(const std::string& c) {
  if (c.size() != 7 || c[0] != '#') return false;
  for (size_t i = 1; i < 7; ++i) {
    if (!std::isxdigit(static_cast<unsigned char>(c[i]))) return false;
  }
  return true;
}

std::string Number(double v) {
  if (std::isnan(v)) return "NaN";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.9g", v);
  return buffer;
}

// The first line gnuplot printed that names a problem, for the one-line error.
std::string FirstErrorLine(const std::string& log) {
  std::istringstream in(log);
  std::string line, first;
  while (std::getline(in, line)) {
    if (line.find_first_not_of(" \t^") == std::string::npos) continue;  // the caret under the bad token
    if (first.empty()) first = line;
    if (line.find("line ") != std::string::npos || line.find("rror") != std::string::npos) return line;
  }
  return first.empty() ? "no message" : first;
}

// The job whose output gnuplot was drawing when it stopped: the last "set output" it reached is not
// known, so name the first PNG missing.
const PlotJob* FirstMissing(const std::vector<PlotJob>& jobs) {
  for (const auto& job : jobs) {
    std::error_code ec;
    if (!fs::exists(job.png, ec) || fs::file_size(job.png, ec) == 0) return &job;
  }
  return nullptr;
}

}  // namespace

std::string GnuplotQuote(const std::string& text) {
  std::string out = "'";
  for (const char c : text) {
    if (c == '\'') {
      out += "''";
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += ' ';
    } else {
      out += c;
    }
  }
  return out + "'";
}

void Plot::Validate() const {
  static const std::set<std::string> styles = {"lines", "points", "linespoints", "steps"};
  std::vector<std::string> problems;
  if (width_px < 64 || width_px > 4096) problems.push_back("width_px = " + std::to_string(width_px) + ", expected 64..4096");
  if (height_px < 64 || height_px > 4096) problems.push_back("height_px = " + std::to_string(height_px) + ", expected 64..4096");
  if (series.empty()) problems.push_back("no series, expected at least one");
  for (size_t i = 0; i < series.size(); ++i) {
    const PlotSeries& s = series[i];
    const std::string name = "series " + std::to_string(i) + (s.title.empty() ? "" : " ('" + s.title + "')");
    if (s.x.size() != s.y.size()) {
      problems.push_back(name + ": " + std::to_string(s.x.size()) + " x values and " + std::to_string(s.y.size()) +
                         " y values, expected as many");
    }
    for (size_t k = 0; k < s.x.size() && k < s.y.size(); ++k) {
      if (std::isinf(s.x[k]) || std::isinf(s.y[k])) {
        problems.push_back(name + ": point " + std::to_string(k) + " is infinite, expected a number or NaN (a gap)");
        break;
      }
    }
    if (!styles.count(s.style)) problems.push_back(name + ": style = '" + s.style + "', expected lines, points, linespoints or steps");
    if (!s.color.empty() && !IsColor(s.color)) problems.push_back(name + ": color = '" + s.color + "', expected #rrggbb");
    if (!(s.line_width > 0 && s.line_width <= 20)) problems.push_back(name + ": line_width = " + Number(s.line_width) + ", expected 0..20");
  }
  for (const auto& b : bands) {
    if (!IsColor(b.color)) problems.push_back("band color = '" + b.color + "', expected #rrggbb");
    if (!std::isfinite(b.x_from) || !std::isfinite(b.x_to)) problems.push_back("band limits must be finite");
  }
  for (const auto& m : markers) {
    if (!IsColor(m.color)) problems.push_back("marker color = '" + m.color + "', expected #rrggbb");
    if (!std::isfinite(m.x)) problems.push_back("marker x must be finite");
  }
  if (problems.empty()) return;
  std::string message = "plot '" + title + "':";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

std::string GnuplotScript(const std::vector<PlotJob>& jobs) {
  std::ostringstream s;
  // Gnuplot's enhanced text would read '_' in names (round_ball, hausdorff_ng_px) as subscripts.
  s << "set encoding utf8\n";
  for (size_t j = 0; j < jobs.size(); ++j) {
    const Plot& p = jobs[j].plot;
    p.Validate();
    // Data first: a block per series, lifted lines as blank lines.
    for (size_t i = 0; i < p.series.size(); ++i) {
      const PlotSeries& series = p.series[i];
      s << "$D" << j << "_" << i << " << EOD\n";
      size_t next_break = 0;
      for (size_t k = 0; k < series.x.size(); ++k) {
        while (next_break < series.breaks.size() && series.breaks[next_break] < k) ++next_break;
        if (next_break < series.breaks.size() && series.breaks[next_break] == k && k > 0) s << "\n";
        s << Number(series.x[k]) << ' ' << Number(series.y[k]) << '\n';
      }
      if (series.x.empty()) s << "NaN NaN\n";  // an empty block is an error in gnuplot
      s << "EOD\n";
    }
    s << "reset\n";
    s << "set terminal pngcairo size " << p.width_px << "," << p.height_px << " noenhanced font 'DejaVu Sans,10'\n";
    s << "set output " << GnuplotQuote(jobs[j].png.string()) << "\n";
    s << "set title " << GnuplotQuote(p.title) << "\n";
    s << "set xlabel " << GnuplotQuote(p.x_label) << "\n";
    s << "set ylabel " << GnuplotQuote(p.y_label) << "\n";
    s << "set grid lc rgb '#dddddd'\n";
    s << "set key outside right top\n";
    s << "set datafile missing 'NaN'\n";
    bool uses_y2 = false;
    for (const auto& series : p.series) uses_y2 = uses_y2 || series.second_axis;
    if (uses_y2) s << "set y2label " << GnuplotQuote(p.y2_label) << "\nset y2tics\nset ytics nomirror\n";
    if (p.x_min < p.x_max) s << "set xrange [" << Number(p.x_min) << ":" << Number(p.x_max) << "]\n";
    // Image coordinates: y grows downwards (gnuplot ignores "reverse" on a fixed range: swap the limits).
    if (p.y_min < p.y_max) {
      s << "set yrange [" << Number(p.image_coordinates ? p.y_max : p.y_min) << ":"
        << Number(p.image_coordinates ? p.y_min : p.y_max) << "]\n";
    } else if (p.image_coordinates) {
      s << "set yrange [*:*] reverse\n";
    }
    if (p.image_coordinates) s << "set size ratio -1\n";
    int object = 1;
    for (const auto& b : p.bands) {
      s << "set object " << object++ << " rect from " << Number(b.x_from) << ", graph 0 to " << Number(b.x_to)
        << ", graph 1 behind fc rgb " << GnuplotQuote(b.color) << " fs transparent solid 0.25 noborder\n";
    }
    for (const auto& m : p.markers) {
      s << "set arrow from " << Number(m.x) << ", graph 0 to " << Number(m.x) << ", graph 1 nohead lw 1.5 dt 2 lc rgb "
        << GnuplotQuote(m.color) << "\n";
      if (!m.label.empty()) {
        s << "set label " << GnuplotQuote(m.label) << " at " << Number(m.x) << ", graph 1.03 center tc rgb "
          << GnuplotQuote(m.color) << "\n";
      }
    }
    s << "plot ";
    for (size_t i = 0; i < p.series.size(); ++i) {
      const PlotSeries& series = p.series[i];
      s << (i ? ", \\\n     " : "") << "$D" << j << "_" << i << " using 1:2"
        << (series.second_axis ? " axes x1y2" : "") << " with " << series.style;
      if (series.style == "points" || series.style == "linespoints") s << " pt 7 ps 0.5";
      s << " lw " << Number(series.line_width);
      if (!series.color.empty()) s << " lc rgb " << GnuplotQuote(series.color);
      s << (series.title.empty() ? " notitle" : " title " + GnuplotQuote(series.title));
    }
    s << "\nunset output\n";
  }
  return s.str();
}

void RenderPlots(const std::vector<PlotJob>& jobs, const GnuplotOptions& options) {
  if (jobs.empty()) return;
  const std::string script = GnuplotScript(jobs);  // validates every plot before anything runs
  const TemporaryFolder scratch("softbench-gnuplot");
  const fs::path script_path = scratch.path() / "plots.gp";
  const fs::path log_path = scratch.path() / "gnuplot.log";
  WriteFileAtomically(script_path, script);

  // posix_spawnp with an argument vector: no shell ever sees a path or a title.
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  std::string program = options.program;
  std::string script_arg = script_path.string();
  char* argv[] = {program.data(), script_arg.data(), nullptr};
  pid_t pid = 0;
  const int spawn_error = posix_spawnp(&pid, program.c_str(), &actions, nullptr, argv, environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawn_error != 0) {
    throw InputError("gnuplot: cannot run '" + options.program + "': " + std::strerror(spawn_error) +
                     " (install Debian's gnuplot-nox: scripts/install-deps)");
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) throw InputError(std::string("gnuplot: waitpid failed: ") + std::strerror(errno));
  }
  std::string log;
  try {
    log = ReadFile(log_path);
  } catch (const InputError&) {
  }
  const PlotJob* missing = FirstMissing(jobs);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    const std::string how = WIFEXITED(status) ? "exit " + std::to_string(WEXITSTATUS(status))
                                              : "signal " + std::to_string(WTERMSIG(status));
    // Nothing half-drawn is left: the PNG being drawn when gnuplot stopped may be partial.
    for (const auto& job : jobs) {
      std::error_code ignored;
      fs::remove(job.png, ignored);
    }
    const std::string which = missing ? " drawing '" + missing->plot.title + "'" : "";
    throw InputError("gnuplot failed (" + how + ")" + which + ": " + FirstErrorLine(log));
  }
  if (missing) throw InputError(missing->png.string() + ": gnuplot wrote no image (" + FirstErrorLine(log) + ")");
}

}  // namespace softbench
