// Every row of docs/bad-input.md, run through the real program: the test reads the table from the
// doc, makes the row's bad input (its `case` names a fixture below), runs the command and checks the
// exit code and the last line of stderr. The doc and the test cannot drift: a row without a fixture,
// a fixture without a row, or a message that differs fails the test.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <functional>
#include <map>
#include <regex>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "common/atomic_output.h"
#include "dataset/dataset.h"
#include "learning/model_store.h"
#include "tests/apps/dataset_fixtures.h"
#include "tests/common/process_temp_dir.h"

namespace softbench {
namespace {
namespace fs = std::filesystem;

// One row of the table.
struct Row {
  int number = 0;
  std::string id;        // fixture name
  std::string command;   // arguments of softbench, with $T and $DS
  int exit_code = 0;
  std::string error;     // the last stderr line; a trailing "…" means "starts with"
};

std::string Unquote(std::string cell) {
  cell = std::regex_replace(cell, std::regex("^\\s+|\\s+$"), "");
  if (cell.size() >= 2 && cell.front() == '`' && cell.back() == '`') cell = cell.substr(1, cell.size() - 2);
  return cell;
}

// Rows of the doc's table: "| N | `case` | what | `command` | exit | `error` |".
std::vector<Row> ReadTable(const fs::path& doc) {
  std::vector<Row> rows;
  std::istringstream in(ReadFile(doc));
  std::string line;
  while (std::getline(in, line)) {
    if (!std::regex_search(line, std::regex("^\\| *[0-9]+ *\\|"))) continue;
    std::vector<std::string> cells;
    size_t start = 1;
    for (size_t bar; (bar = line.find(" | ", start)) != std::string::npos; start = bar + 3) {
      cells.push_back(line.substr(start, bar - start));
    }
    cells.push_back(line.substr(start, line.rfind('|') - start));
    if (cells.size() != 6) {
      ADD_FAILURE() << doc << ": row with " << cells.size() << " cells, expected 6: " << line;
      continue;
    }
    rows.push_back({std::stoi(Unquote(cells[0])), Unquote(cells[1]), Unquote(cells[3]),
                    std::stoi(Unquote(cells[4])), Unquote(cells[5])});
  }
  return rows;
}

// A file name of 300 letters: longer than the 255 bytes a name may have, so the system refuses to
// look it up (ENAMETOOLONG) instead of saying it is not there.
const std::string kLongName(300, 'a');

// $DS: the valid dataset; $T: the row's folder; $NODES, $OUTPUTS: the valid model's node count and
// network outputs (2 per node), which depend on the scene's markers; $LONG: kLongName.
std::string Expand(std::string s, const fs::path& t, const fs::path& ds) {
  static const int nodes = learning::LoadModel(ds / "model.json").node_count;
  s = std::regex_replace(s, std::regex("\\$LONG"), kLongName);
  s = std::regex_replace(s, std::regex("\\$DS"), ds.string());
  s = std::regex_replace(s, std::regex("\\$NODES"), std::to_string(nodes));
  s = std::regex_replace(s, std::regex("\\$OUTPUTS"), std::to_string(2 * nodes));
  return std::regex_replace(s, std::regex("\\$T"), t.string());
}

struct ProgramRun {
  int exit_code;
  std::string stderr_text;
};

ProgramRun Softbench(const std::string& args, const fs::path& dir) {
  const std::string cmd = std::string(SOFTBENCH_BINARY_DIR) + "/apps/softbench " + args + " > " +
                          (dir / "stdout.txt").string() + " 2> " + (dir / "stderr.txt").string();
  const int status = std::system(cmd.c_str());
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, ReadFile(dir / "stderr.txt")};
}

std::string LastLine(const std::string& text) {
  std::string s = text;
  while (!s.empty() && s.back() == '\n') s.pop_back();
  const size_t nl = s.rfind('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

// Per-process folder: other build trees run the same test at the same time.
fs::path Root() { return ProcessFolder("softbench_bad_input_"); }

void Write(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  WriteFileAtomically(p, text);
}

// A copy of the valid dataset at $T/ds.
fs::path CopyDataset(const fs::path& ds, const fs::path& t) {
  fs::copy(ds, t / "ds", fs::copy_options::recursive);
  return t / "ds";
}

// Replaces the first occurrence of `from` in a file.
void Edit(const fs::path& p, const std::string& from, const std::string& to) {
  std::string text = ReadFile(p);
  const size_t at = text.find(from);
  ASSERT_NE(at, std::string::npos) << p << " has no '" << from << "'";
  WriteFileAtomically(p, text.replace(at, from.size(), to));
}

// Rewrites each data line of a CSV file.
void EditRows(const fs::path& p, const std::function<std::string(int row, const std::string& line)>& edit) {
  std::istringstream in(ReadFile(p));
  std::string line, out;
  std::getline(in, line);
  out = line + "\n";
  for (int r = 0; std::getline(in, line); ++r) {
    const std::string edited = edit(r, line);
    if (!edited.empty()) out += edited + "\n";
  }
  WriteFileAtomically(p, out);
}

std::string ReplaceLastCell(const std::string& line, const std::string& value) {
  return line.substr(0, line.rfind(',') + 1) + value;
}

std::string FirstFrame(const fs::path& ds) { return ReadFile(dataset::DatasetPaths{ds}.Frame(0)); }

using Fixture = std::function<void(const fs::path& t, const fs::path& ds)>;

// A JSON array nested 100 000 deep: the depth that overflowed the stack while a message dumped it.
std::string DeeplyNested() { return std::string(100000, '[') + std::string(100000, ']'); }

// Replaces the first row's x (or y) of a track.csv copied to $T.
void EditFirstTrackRow(const fs::path& t, const fs::path& ds, const std::string& pattern, const std::string& to) {
  fs::copy(ds / "track.csv", t / "track.csv");
  EditRows(t / "track.csv", [&](int r, const std::string& line) {
    return r == 0 ? std::regex_replace(line, std::regex(pattern), to) : line;
  });
}

// Issue 17's bad inputs (hostile sizes and nesting, devices, absurd numbers, outputs over inputs).
std::map<std::string, Fixture> HardeningFixtures() {
  const std::string scene_prefix = R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "script": {"cycles": [{}]}, )";
  return {
      {"scene-is-a-device", {}}, {"model-is-a-device", {}}, {"video-is-a-device", {}}, {"fps-too-low", {}}, {"camera-model-unknown", {}}, {"camera-blur-nan", {}},
      {"learn-curve-too-many-cycles", {}},
      {"fps-nan", {}}, {"negative-lighting-drift", {}}, {"negative-frames", {}}, {"node-spacing-nan", {}},
      {"realign-inf", {}}, {"negative-max-nodes", {}}, {"compare-negative-frames", {}}, {"predict-negative-nodes", {}},
      {"deep-nesting-scene",
       [=](const fs::path& t, const fs::path&) { Write(t / "scene.json", scene_prefix + "\"render\": {\"fps\": " + DeeplyNested() + "}}"); }},
      {"deep-nesting-dataset",
       [](const fs::path& t, const fs::path& ds) {
         Edit(CopyDataset(ds, t) / "dataset.json", "\"scene\": \"round_ball\"", "\"scene\": " + DeeplyNested());
       }},
      {"deep-nesting-model",
       [](const fs::path& t, const fs::path&) { Write(t / "model.json", "{\"format\": " + DeeplyNested() + "}"); }},
      {"deep-nesting-suite",
       [](const fs::path& t, const fs::path&) { Write(t / "suite.json", "{\"name\": \"x\", \"frames\": " + DeeplyNested() + "}"); }},
      {"deep-nesting-baseline",
       [](const fs::path& t, const fs::path&) {
         fs::copy_file(fs::path(SOFTBENCH_SOURCE_DIR) / "suites" / "ci.json", t / "suite.json");
         Write(t / "suite.baseline.json", "{\"suite\": " + DeeplyNested() + "}");
       }},
      {"deep-nesting-sweep",
       [](const fs::path& t, const fs::path&) { Write(t / "sweep.json", "{\"scenes\": [\"round_ball\"], \"seeds\": " + DeeplyNested() + "}"); }},
      {"scene-too-large",
       [](const fs::path& t, const fs::path&) {
         Write(t / "scene.json", "{}");
         fs::resize_file(t / "scene.json", std::uintmax_t{65} << 20);  // sparse: no disk space used
       }},
      {"scene-is-a-fifo", [](const fs::path& t, const fs::path&) { ASSERT_EQ(mkfifo((t / "scene.json").c_str(), 0600), 0); }},
      {"frame-smaller-than-mask",
       [](const fs::path& t, const fs::path& ds) {
         cv::imwrite(dataset::DatasetPaths{CopyDataset(ds, t)}.Frame(0).string(), cv::Mat(60, 80, CV_8UC3, cv::Scalar::all(90)));
       }},
      {"mask-wrong-size",
       [](const fs::path& t, const fs::path& ds) {
         cv::imwrite(dataset::DatasetPaths{CopyDataset(ds, t)}.Mask(0).string(), cv::Mat(60, 80, CV_8UC1, cv::Scalar::all(255)));
       }},
      {"huge-track-coordinate",
       [](const fs::path& t, const fs::path& ds) { EditFirstTrackRow(t, ds, "^0,0,[^,]*", "0,0,1e30"); }},
      {"huge-track-coordinate-train",
       [](const fs::path& t, const fs::path& ds) { EditFirstTrackRow(t, ds, "^0,0,([^,]*),[^,]*", "0,0,$1,-1e9"); }},
      {"huge-contour-coordinate",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(CopyDataset(ds, t) / "truth" / "contours.csv", [](int r, const std::string& line) {
           return r == 0 ? std::regex_replace(line, std::regex("^0,[^,]*"), "0,1e30") : line;
         });
       }},
      {"huge-sensor",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(CopyDataset(ds, t) / "sensors.csv",
                  [](int r, const std::string& line) { return r == 0 ? ReplaceLastCell(line, "1e30") : line; });
       }},
      {"predict-csv-huge-frame",
       [](const fs::path& t, const fs::path&) { Write(t / "s.csv", "frame,p1,p2,p3,f1,f2,f3\n1e30,1200,1300,1250,204,160,171\n"); }},
      {"overlay-is-dataset", [](const fs::path& t, const fs::path& ds) { CopyDataset(ds, t); }},
      {"overlay-is-frames", [](const fs::path& t, const fs::path& ds) { CopyDataset(ds, t); }},
      {"compare-out-holds-model",
       [](const fs::path& t, const fs::path& ds) {
         fs::create_directories(t / "m");
         fs::copy_file(ds / "model.json", t / "m" / "model.json");
       }},
      {"json-over-track", [](const fs::path& t, const fs::path& ds) { fs::copy(ds / "track.csv", t / "track.csv"); }},
      {"track-out-in-frames", [](const fs::path& t, const fs::path& ds) { CopyDataset(ds, t); }},
      {"train-out-is-sensors", [](const fs::path& t, const fs::path& ds) { CopyDataset(ds, t); }},
      {"force-foreign-folder", [](const fs::path& t, const fs::path&) { Write(t / "out" / "precious.txt", "keep me"); }},
      {"scene-name-traversal",
       [=](const fs::path& t, const fs::path&) { Write(t / "scene.json", scene_prefix + "\"name\": \"../../escape\"}"); }},
      {"scene-name-slash",
       [=](const fs::path& t, const fs::path&) { Write(t / "scene.json", scene_prefix + "\"name\": \"a/b\"}"); }},
      {"dataset-object-traversal",
       [](const fs::path& t, const fs::path& ds) {
         Edit(CopyDataset(ds, t) / "dataset.json", "\"object\": \"round_ball\"", "\"object\": \"../x\"");
       }},
  };
}

// Issue 17 part 5: what fuzzing the readers again found, and the classes those inputs stand for
// (names the system refuses; a run file's scene errors naming the file; integers that do not fit;
// lists whose product is too large; sensor counts an import wrote that its readers then refused).
std::map<std::string, Fixture> FuzzFixtures() {
  const auto ci_suite = [](const fs::path& t, const fs::path&) {
    fs::copy_file(fs::path(SOFTBENCH_SOURCE_DIR) / "suites" / "ci.json", t / "suite.json");
  };
  return {
      {"scene-name-too-long", {}}, {"scene-path-too-long", {}}, {"eval-track-name-too-long", {}},
      {"train-track-name-too-long", {}}, {"compare-model-name-too-long", {}}, {"suite-name-too-long", {}},
      {"baseline-name-too-long", ci_suite},
      {"compare-model-dataset-too-long",
       [](const fs::path& t, const fs::path& ds) {
         learning::ContourModel model = learning::LoadModel(ds / "model.json");
         model.training.dataset = (t / kLongName).string();
         Write(t / "model.json", learning::ModelToJson(model));
       }},
      {"sweep-unknown-scene",
       [](const fs::path& t, const fs::path&) { Write(t / "sweep.json", R"({"scenes": ["square_ball"], "seeds": [1]})"); }},
      {"sweep-scene-name-too-long",
       [](const fs::path& t, const fs::path&) {
         Write(t / "sweep.json", "{\"scenes\": [\"" + kLongName + "\"], \"seeds\": [1]}");
       }},
      {"sweep-frames-overflow",
       [](const fs::path& t, const fs::path&) {
         Write(t / "sweep.json", R"({"scenes": ["round_ball"], "seeds": [1], "frames": 4294967298})");
       }},
      {"model-mistyped-grid",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "model.json", t / "model.json");
         Edit(t / "model.json", "\"grid\": \"\"", "\"grid\": 7");
       }},
      {"resume-mistyped-checkpoint",
       [](const fs::path& t, const fs::path&) {
         // The staging folder of an interrupted `generate --out $T/out`, its checkpoint edited.
         Write(t / ".out.partial" / "resume.json",
               R"({"run": {"scene": 5}, "frames_done": 1, "bytes": {"sensors.csv": 0, "truth/contours.csv": 0, )"
               R"("truth/markers.csv": 0, "truth/grid.csv": 0, "manifest.sha256": 0}})");
       }},
      {"suite-too-many-cases",
       [](const fs::path& t, const fs::path&) {
         // 1000 seeds x 1000 lengths x 100 sizes, 13 kB of JSON.
         std::string seeds, frames, sizes;
         for (int i = 0; i < 1000; ++i) seeds += (i ? "," : "") + std::to_string(i);
         for (int i = 0; i < 1000; ++i) frames += (i ? "," : "") + std::to_string(i + 2);
         for (int i = 0; i < 100; ++i) sizes += std::string(i ? "," : "") + "\"" + std::to_string(16 + i) + "x16\"";
         Write(t / "suite.json", "{\"name\": \"x\", \"scenes\": \"round_ball\", \"seeds\": [" + seeds + "], \"frames\": [" +
                                     frames + "], \"sizes\": [" + sizes + "], \"methods\": \"hsv\", " +
                                     "\"tolerances\": {\"E\": {\"abs\": 0.01, \"why\": \"w\"}}}");
       }},
  };
}

// Makes each row's bad input under $T (the row's own folder); $DS is the valid dataset.
const std::map<std::string, Fixture>& Fixtures() {
  static const std::map<std::string, Fixture> fixtures = [] {
    std::map<std::string, Fixture> all = {
      // Flags and names only: nothing to make.
      {"unknown-scene", {}}, {"size-not-wxh", {}}, {"size-overflow", {}}, {"size-too-big", {}},
      {"zero-frames", {}}, {"unknown-flag", {}}, {"no-subcommand", {}}, {"repeated-flag", {}}, {"mistyped-command", {}},
      {"not-a-number", {}}, {"missing-positional", {}}, {"check-json-folder-missing", {}}, {"eval-json-is-folder", {}}, {"missing-scene-file", {}},
      {"report-missing-folder", {}},
      {"report-malformed-per-frame",
       [](const fs::path& t, const fs::path&) { Write(t / "pf.csv", "frame,hausdorff_ng_px\n0,1.5\n1,abc\n"); }},
      {"missing-input", {}}, {"bad-tolerance", {}}, {"unknown-method", {}}, {"hsv-without-rect", {}},
      {"missing-track", {}}, {"hidden-zero", {}}, {"one-cycle-split", {}}, {"p-two-values", {}},
      {"p-not-a-number", {}}, {"f-missing", {}}, {"other-node-count", {}}, {"stride-zero", {}},
      {"tiles-zero", {}}, {"missing-model", {}}, {"compare-missing-model", {}}, {"no-dataset-json", {}}, {"unknown-scene-mjcf", {}},
      {"malformed-scene", [](const fs::path& t, const fs::path&) { Write(t / "scene.json", "{\"object\": [1, 2"); }},
      {"unknown-scene-field",
       [](const fs::path& t, const fs::path&) { Write(t / "scene.json", R"({"objekt": {"name": "x"}})"); }},
      {"mistyped-scene-field",
       [](const fs::path& t, const fs::path&) {
         Write(t / "scene.json", R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "render": {"fps": "fast"}})");
       }},
      {"impossible-scene-value",
       [](const fs::path& t, const fs::path&) {
         Write(t / "scene.json", R"({"object": {"name": "x", "size_m": [-0.04, 0.04, 0.04]}, "script": {"cycles": [{}]}})");
       }},
      {"pedestal-height-negative",
       [](const fs::path& t, const fs::path&) {
         Write(t / "scene.json", R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "pedestal": {"height_m": -0.05, "radius_m": 0.03}, "script": {"cycles": [{}]}})");
       }},
      {"pedestal-wider-than-object",
       [](const fs::path& t, const fs::path&) {
         Write(t / "scene.json", R"({"object": {"name": "x", "size_m": [0.04, 0.04, 0.04]}, "pedestal": {"height_m": 0.05, "radius_m": 0.5}, "script": {"cycles": [{}]}})");
       }},
      {"non-empty-output", [](const fs::path& t, const fs::path&) { Write(t / "out" / "precious.txt", "keep me"); }},
      {"output-under-a-file", [](const fs::path& t, const fs::path&) { Write(t / "file", "x"); }},
      {"empty-folder", [](const fs::path& t, const fs::path&) { fs::create_directories(t / "empty"); }},
      {"not-a-video", [](const fs::path& t, const fs::path&) { Write(t / "clip.avi", "not a video"); }},
      {"sweep-number-overflow",
       [](const fs::path& t, const fs::path&) { Write(t / "sweep.json", R"({"scenes": ["round_ball"], "seeds": [1e999]})"); }},
      {"suite-number-overflow",
       [](const fs::path& t, const fs::path&) { Write(t / "suite.json", R"({"name": "x", "frames": 1e999})"); }},
      {"missing-frame",
       [](const fs::path& t, const fs::path& ds) { fs::remove(dataset::DatasetPaths{CopyDataset(ds, t)}.Frame(3)); }},
      {"garbage-frame",
       [](const fs::path& t, const fs::path& ds) { Write(dataset::DatasetPaths{CopyDataset(ds, t)}.Frame(2), "garbage"); }},
      {"truncated-frame",
       [](const fs::path& t, const fs::path& ds) {
         const std::string png = FirstFrame(ds);
         Write(dataset::DatasetPaths{CopyDataset(ds, t)}.Frame(2), png.substr(0, png.size() / 2));
       }},
      {"frame-not-dataset-size",
       [](const fs::path& t, const fs::path& ds) {
         const fs::path copy = CopyDataset(ds, t);
         Edit(copy / "dataset.json", "\"width\": 160", "\"width\": 170");
       }},
      {"no-object",
       [](const fs::path& t, const fs::path&) {
         // Frames of one flat colour: nothing stands out of the background.
         fs::create_directories(t / "black");
         for (int i = 0; i < 3; ++i) {
           cv::imwrite((t / "black" / dataset::FrameFileName(i)).string(), cv::Mat(120, 160, CV_8UC3, cv::Scalar::all(0)));
         }
       }},
      {"dataset-other-version",
       [](const fs::path& t, const fs::path& ds) { Edit(CopyDataset(ds, t) / "dataset.json", "\"version\": 1", "\"version\": 2"); }},
      {"dataset-mistyped-field",
       [](const fs::path& t, const fs::path& ds) {
         Edit(CopyDataset(ds, t) / "dataset.json", "\"scene\": \"round_ball\"", "\"scene\": 5");
       }},
      {"dataset-not-json",
       [](const fs::path& t, const fs::path& ds) { Write(CopyDataset(ds, t) / "dataset.json", "{\"format\": \"softbench-dataset\","); }},
      {"unwritable-track",
       [](const fs::path& t, const fs::path&) { Write(t / "file", "x"); }},
      {"eval-image-folder",
       [](const fs::path& t, const fs::path& ds) { Write(t / "frames" / "000000.png", FirstFrame(ds)); }},
      {"short-track",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "track.csv", t / "track.csv");
         EditRows(t / "track.csv", [](int, const std::string& line) { return line.rfind("23,", 0) == 0 ? "" : line; });
       }},
      {"short-track-train",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "track.csv", t / "track.csv");
         EditRows(t / "track.csv", [](int, const std::string& line) { return line.rfind("23,", 0) == 0 ? "" : line; });
       }},
      {"nan-in-fitted-track",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "track.csv", t / "track.csv");
         EditRows(t / "track.csv", [](int r, const std::string& line) {
           return r == 0 ? std::regex_replace(line, std::regex("^0,0,[^,]*"), "0,0,nan") : line;
         });
       }},
      {"track-status-out-of-range",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "track.csv", t / "track.csv");
         EditRows(t / "track.csv", [](int r, const std::string& line) { return r == 0 ? ReplaceLastCell(line, "7") : line; });
       }},
      {"sensors-short-row",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(CopyDataset(ds, t) / "sensors.csv",
                  [](int r, const std::string& line) { return r == 1 ? line.substr(0, line.rfind(',')) : line; });
       }},
      {"nan-sensor",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(CopyDataset(ds, t) / "sensors.csv",
                  [](int r, const std::string& line) { return r == 0 ? ReplaceLastCell(line, "nan") : line; });
       }},
      {"constant-sensor",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(CopyDataset(ds, t) / "sensors.csv",
                  [](int, const std::string& line) { return ReplaceLastCell(line, "171"); });
       }},
      {"negative-palm-force",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(dataset::DatasetPaths{CopyDataset(ds, t)}.State(),
                  [](int r, const std::string& line) { return r == 0 ? ReplaceLastCell(line, "-1") : line; });
       }},
      {"nan-palm-force",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(dataset::DatasetPaths{CopyDataset(ds, t)}.State(),
                  [](int r, const std::string& line) { return r == 0 ? ReplaceLastCell(line, "nan") : line; });
       }},
      {"sensors-missing-column",
       [](const fs::path& t, const fs::path& ds) { Edit(CopyDataset(ds, t) / "sensors.csv", ",f3\n", ",f4\n"); }},
      {"unwritable-model",
       [](const fs::path& t, const fs::path&) { Write(t / "file", "x"); }},
      {"truncated-model",
       [](const fs::path& t, const fs::path& ds) {
         const std::string text = ReadFile(ds / "model.json");
         Write(t / "cut.json", text.substr(0, text.size() / 2));
       }},
      {"model-other-version",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "model.json", t / "model.json");
         Edit(t / "model.json", "\"version\": 1", "\"version\": 9");
       }},
      {"model-edited-node-count",
       [](const fs::path& t, const fs::path& ds) {
         fs::copy(ds / "model.json", t / "model.json");
         Edit(t / "model.json", "\"node_count\": " + Expand("$NODES", t, ds), "\"node_count\": 1");
       }},
      {"model-not-json", [](const fs::path& t, const fs::path& ds) { Write(t / "model.json", FirstFrame(ds)); }},
      {"models-not-a-folder", [](const fs::path& t, const fs::path&) { Write(t / "file", "x"); }},
      {"contour-frame-out-of-range",
       [](const fs::path& t, const fs::path& ds) {
         EditRows(CopyDataset(ds, t) / "truth" / "contours.csv", [](int r, const std::string& line) {
           return r == 0 ? std::regex_replace(line, std::regex("^0,"), "99,") : line;
         });
       }},
    };
    all.merge(HardeningFixtures());
    all.merge(FuzzFixtures());
    return all;
  }();
  return fixtures;
}

// The valid dataset every row starts from: a short simulated recording, a track.csv made from its
// exact markers (a perfect tracker), a tiny model trained on it, and a flat black frame.
fs::path MakeValidDataset() {
  const fs::path ds = Root() / "valid";
  const fs::path log = Root() / "setup";
  fs::create_directories(log);
  const ProgramRun gen = Softbench("generate --scene round_ball --frames 24 --size 160x120 --quiet --out " + ds.string(), log);
  EXPECT_EQ(gen.exit_code, 0) << gen.stderr_text;
  WriteFileAtomically(ds / "track.csv", dataset::TrackToCsv(TrackOfMarkers(ds, 24)));
  const ProgramRun train = Softbench("train " + ds.string() + " --hidden 2 --epochs 3 --out " + (ds / "model.json").string(), log);
  EXPECT_EQ(train.exit_code, 0) << train.stderr_text;
  return ds;
}

// The rows of the doc's second table, "Recordings and integrity" (import, verify, truth-needing
// commands on a recording, frame counts that disagree), kept apart from the first table's.

// $T/frames (the valid dataset's frames) and $T/s.csv (its sensor rows as a hand logs them).
void WriteRecordingInputs(const fs::path& t, const fs::path& ds, int rows = 24) {
  fs::create_directories(t / "frames");
  for (int f = 0; f < 24; ++f) fs::copy_file(dataset::DatasetPaths{ds}.Frame(f), t / "frames" / ("f" + std::to_string(f) + ".png"));
  std::istringstream in(ReadFile(ds / "sensors.csv"));
  std::string line, csv;
  std::getline(in, line);
  csv = line + "\n";
  for (int r = 0; r < rows && std::getline(in, line); ++r) csv += line + "\n";
  Write(t / "s.csv", csv);
}

// $T/rec: the valid dataset imported as a recording (no truth/).
void MakeRecording(const fs::path& t, const fs::path& ds) {
  WriteRecordingInputs(t, ds);
  const ProgramRun r = Softbench("import " + (t / "frames").string() + " --sensors " + (t / "s.csv").string() +
                                     " --fps 30 --out " + (t / "rec").string(), t);
  EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
}

// An MJPEG AVI of the valid dataset's frames, cut to 2/3 of its bytes (it lost its last frames).
void WriteCutVideo(const fs::path& t, const fs::path& ds) {
  const fs::path clip = t / "cut.avi";
  cv::VideoWriter writer(clip.string(), cv::CAP_FFMPEG, cv::VideoWriter::fourcc('M', 'J', 'P', 'G'), 30, {160, 120});
  for (int f = 0; f < 24; ++f) writer.write(cv::imread(dataset::DatasetPaths{ds}.Frame(f).string()));
  writer.release();
  fs::resize_file(clip, fs::file_size(clip) * 2 / 3);
}

const std::map<std::string, Fixture>& RecordingFixtures() {
  static const std::map<std::string, Fixture> fixtures = {
      {"import-missing-sensor-column",
       [](const fs::path& t, const fs::path& ds) {
         WriteRecordingInputs(t, ds);
         Edit(t / "s.csv", ",f3\n", ",f4\n");
       }},
      {"import-nan-sensor",
       [](const fs::path& t, const fs::path& ds) {
         WriteRecordingInputs(t, ds);
         EditRows(t / "s.csv", [](int r, const std::string& line) { return r == 1 ? ReplaceLastCell(line, "nan") : line; });
       }},
      {"import-huge-sensor",
       [](const fs::path& t, const fs::path& ds) {
         WriteRecordingInputs(t, ds);
         EditRows(t / "s.csv", [](int r, const std::string& line) { return r == 0 ? ReplaceLastCell(line, "1e30") : line; });
       }},
      {"import-frame-column-gap",
       [](const fs::path& t, const fs::path& ds) {
         WriteRecordingInputs(t, ds);
         EditRows(t / "s.csv", [](int r, const std::string& line) {
           return r == 2 ? std::regex_replace(line, std::regex("^2,"), "5,") : line;
         });
       }},
      {"import-row-count", [](const fs::path& t, const fs::path& ds) { WriteRecordingInputs(t, ds, 23); }},
      {"import-fps-zero", [](const fs::path& t, const fs::path& ds) { WriteRecordingInputs(t, ds); }},
      {"import-a-dataset", [](const fs::path& t, const fs::path& ds) { WriteRecordingInputs(t, ds); }},
      {"import-cut-video",
       [](const fs::path& t, const fs::path& ds) {
         WriteRecordingInputs(t, ds);
         WriteCutVideo(t, ds);
       }},
      {"import-ffmpeg-heap-corruption",
       [](const fs::path& t, const fs::path& ds) {
         WriteRecordingInputs(t, ds);
         // Under ASan the decoder does not crash on it but loses the same frames: the message's
         // start is the same, its end names the decoder's signal in a release build only.
         fs::copy_file(fs::path(SOFTBENCH_SOURCE_DIR) / "tests/fuzz/third_party/ffmpeg-5.1-mpeg4-heap-corruption.mp4",
                       t / "heap.mp4");
       }},
      {"track-cut-video", [](const fs::path& t, const fs::path& ds) { WriteCutVideo(t, ds); }},
      {"eval-recording", MakeRecording},
      {"check-recording", MakeRecording},
      {"sheet-recording", MakeRecording},
      {"compare-recording-model",
       [](const fs::path& t, const fs::path& ds) {
         MakeRecording(t, ds);
         const ProgramRun r = Softbench("train " + (t / "rec").string() + " --track " + (ds / "track.csv").string() +
                                            " --hidden 2 --epochs 1 --out " + (t / "m.json").string(), t);
         EXPECT_EQ(r.exit_code, 0) << r.stderr_text;
       }},
      {"long-track",
       [](const fs::path& t, const fs::path& ds) {
         std::string text = ReadFile(ds / "track.csv");
         std::istringstream in(text);
         std::string line;
         while (std::getline(in, line)) {
           if (line.rfind("23,", 0) == 0) text += "24" + line.substr(2) + "\n";
         }
         Write(t / "track.csv", text);
       }},
      {"frames-beyond-frame-count",
       [](const fs::path& t, const fs::path& ds) {
         Write(CopyDataset(ds, t) / "frames" / "000024.png", FirstFrame(ds));
       }},
      {"verify-no-manifest", [](const fs::path& t, const fs::path& ds) { fs::remove(CopyDataset(ds, t) / "manifest.sha256"); }},
      {"verify-malformed-manifest",
       [](const fs::path& t, const fs::path& ds) { Write(CopyDataset(ds, t) / "manifest.sha256", "00  frames/000000.png\n"); }},
      {"verify-damaged-frame",
       [](const fs::path& t, const fs::path& ds) {
         const fs::path frame = dataset::DatasetPaths{CopyDataset(ds, t)}.Frame(5);
         std::string bytes = ReadFile(frame);
         bytes[bytes.size() / 2] ^= 0x5a;
         Write(frame, bytes);
       }},
      {"verify-missing-frame", [](const fs::path& t, const fs::path& ds) { fs::remove(dataset::DatasetPaths{CopyDataset(ds, t)}.Frame(3)); }},
  };
  return fixtures;
}

// A row's fixture from either table; nullptr when there is none.
const Fixture* FindFixture(const std::string& id) {
  for (const auto* table : {&Fixtures(), &RecordingFixtures()}) {
    const auto it = table->find(id);
    if (it != table->end()) return &it->second;
  }
  return nullptr;
}

TEST(BadInputCliTest, EveryRowOfTheDocGetsItsError) {
  const fs::path doc = fs::path(SOFTBENCH_SOURCE_DIR) / "docs" / "bad-input.md";
  const std::vector<Row> rows = ReadTable(doc);
  EXPECT_GE(rows.size(), 25u);
  EmptyFolder(Root());
  const fs::path ds = MakeValidDataset();
  ASSERT_FALSE(::testing::Test::HasFailure());

  std::set<std::string> seen;
  for (const Row& row : rows) {
    SCOPED_TRACE("docs/bad-input.md row " + std::to_string(row.number) + " (" + row.id + ")");
    EXPECT_TRUE(seen.insert(row.id).second) << "case used twice";
    const Fixture* fixture = FindFixture(row.id);
    if (fixture == nullptr) {
      ADD_FAILURE() << "no fixture for case " << row.id;
      continue;
    }
    const fs::path t = Root() / row.id;
    fs::create_directories(t);
    if (*fixture) (*fixture)(t, ds);
    const fs::path logs = Root() / "logs" / row.id;
    fs::create_directories(logs);
    std::string args = Expand(row.command, t, ds);
    if (args.rfind("softbench", 0) == 0) args.erase(0, std::string("softbench").size());
    const ProgramRun r = Softbench(args, logs);
    EXPECT_EQ(r.exit_code, row.exit_code) << r.stderr_text;
    const std::string expected = Expand(row.error, t, ds);
    const std::string last = LastLine(r.stderr_text);
    const std::string ellipsis = "…";
    if (expected.size() >= ellipsis.size() &&
        expected.compare(expected.size() - ellipsis.size(), ellipsis.size(), ellipsis) == 0) {
      EXPECT_THAT(last, ::testing::StartsWith(expected.substr(0, expected.size() - ellipsis.size())));
    } else {
      EXPECT_EQ(last, expected);
    }
    // One error line of softbench's own (libpng's "libpng error: …" lines start otherwise).
    int error_lines = 0;
    std::istringstream lines(r.stderr_text);
    for (std::string line; std::getline(lines, line);) error_lines += line.rfind("error: ", 0) == 0;
    EXPECT_EQ(error_lines, 1) << r.stderr_text;
  }
  for (const auto* table : {&Fixtures(), &RecordingFixtures()}) {
    for (const auto& [id, fixture] : *table) EXPECT_TRUE(seen.count(id)) << "fixture " << id << " has no row";
  }
  if (!::testing::Test::HasFailure()) fs::remove_all(Root());
}

}  // namespace
}  // namespace softbench
