#include "dataset/dataset.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <type_traits>
#include <nlohmann/json.hpp>
#include <sstream>

#include "common/atomic_output.h"
#include "common/csv.h"
#include "common/error.h"
#include "common/json_fields.h"

namespace softbench::dataset {
namespace fs = std::filesystem;
using nlohmann::json;

std::string FrameFileName(int frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06d.png", frame);
  return name;
}

fs::path DatasetPaths::Frame(int frame) const { return root / "frames" / FrameFileName(frame); }
fs::path DatasetPaths::Mask(int frame) const { return root / "truth" / "mask" / FrameFileName(frame); }
fs::path DatasetPaths::Silhouette(int frame) const {
  return root / "truth" / "silhouette" / FrameFileName(frame);
}

void RequireTruth(const DatasetInfo& info, const fs::path& root, const std::string& command) {
  if (info.has_truth) return;
  throw InputError(root.string() + " is a recording without truth/: " + command +
                   " needs the simulator's ground truth (docs/dataset.md)");
}

void DatasetInfo::Validate(const std::string& source) const {
  std::vector<std::string> problems;
  auto check = [&](bool ok, const std::string& what) {
    if (!ok) problems.push_back(what);
  };
  check(format == kFormatName, "format = '" + format + "', expected '" + kFormatName + "'");
  check(version == kFormatVersion,
        "version = " + std::to_string(version) + ", expected " + std::to_string(kFormatVersion));
  check(std::isfinite(fps) && fps > 0, "fps = " + std::to_string(fps) + ", expected > 0");
  check(width > 0 && width <= 8192, "width = " + std::to_string(width) + ", expected 1..8192");
  check(height > 0 && height <= 8192, "height = " + std::to_string(height) + ", expected 1..8192");
  check(frame_count > 0 && frame_count <= kMaxFrameCount,
        "frame_count = " + std::to_string(frame_count) + ", expected 1.." + std::to_string(kMaxFrameCount));
  check(!object.empty(), "object is empty");
  if (problems.empty()) return;
  std::string message = source + ":";
  for (size_t i = 0; i < problems.size(); ++i) message += (i ? "; " : " ") + problems[i];
  throw InputError(message);
}

namespace {

// Checks a column of integral frame numbers runs 0..n-1 in order, and n is `expected_frames`
// (any n when that is negative).
void CheckFrameSequence(const std::vector<int>& frames, int expected_frames, const std::string& source) {
  if (expected_frames >= 0 && static_cast<int>(frames.size()) != expected_frames) {
    throw InputError(source + ": expected " + std::to_string(expected_frames) + " rows, got " +
                     std::to_string(frames.size()));
  }
  for (size_t i = 0; i < frames.size(); ++i) {
    if (frames[i] != static_cast<int>(i)) {
      throw InputError(source + ": row " + std::to_string(i + 1) + " has frame " +
                       std::to_string(frames[i]) + ", expected " + std::to_string(i));
    }
  }
}

// Largest frame number or id a file may hold (the int they are read into must hold it exactly).
constexpr double kMaxIndex = 1e9;

int FrameOf(double value, int frame_count, const std::string& source, size_t row) {
  const double end = frame_count >= 0 ? frame_count : kMaxIndex + 1;
  if (value != std::floor(value) || value < 0 || value >= end) {
    throw InputError(source + " row " + std::to_string(row + 1) + ": frame = " +
                     FormatCsvNumber(value) + ", expected an integer in 0.." + FormatCsvNumber(end - 1));
  }
  return static_cast<int>(value);
}

// An id column (point id, node id): an integer in 0..kMaxIndex.
int IdOf(double value, const char* column, const std::string& where) {
  if (value != std::floor(value) || value < 0 || value > kMaxIndex) {
    throw InputError(where + ": " + column + " = " + FormatCsvNumber(value) + ", expected an integer in 0.." +
                     FormatCsvNumber(kMaxIndex));
  }
  return static_cast<int>(value);
}

std::string Join(const std::vector<double>& values) {
  std::string line;
  for (size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    line += FormatCsvNumber(values[i]);
  }
  line += '\n';
  return line;
}

// One pixel coordinate (track node, contour point, marker) against the bounds of dataset.h; `extent`
// is the image's width or height along that axis, when known.
void CheckPixelCoordinate(double v, const char* axis, std::optional<int> extent, const std::string& where) {
  const double limit = extent ? kPixelCoordinateImageSizes * *extent : kMaxPixelCoordinate_px;
  if (std::fabs(v) <= limit) return;
  const std::string why = extent ? " (" + FormatCsvNumber(kPixelCoordinateImageSizes) + " x the image's " +
                                       (axis[0] == 'x' ? "width " : "height ") + std::to_string(*extent) + " px)"
                                 : "";
  throw InputError(where + ": " + axis + " = " + FormatCsvNumber(v) + ", expected within +-" + FormatCsvNumber(limit) +
                   " px" + why);
}

}  // namespace

DatasetInfo ReadInfo(const fs::path& path) { return ParseInfo(ReadFile(path, kMaxJsonFileBytes), path.string()); }

DatasetInfo ParseInfo(const std::string& text, const std::string& source) {
  const json j = ParseJson(text, source);
  const JsonFields f(j, source);
  DatasetInfo info;
  info.format = f.Get<std::string>("format");
  info.version = f.Get<int>("version");
  // Another kind of file or another version: say only that (its other fields mean something else).
  if (info.format != kFormatName) f.Fail("format", f.At("format"), std::string("\"") + kFormatName + "\"");
  if (info.version != kFormatVersion) f.Fail("version", f.At("version"), std::to_string(kFormatVersion));
  info.scene = f.Get<std::string>("scene", "");
  info.object = f.Get<std::string>("object");
  info.seed = f.Get<uint64_t>("seed", 0);
  info.fps = f.Get<double>("fps");
  info.width = f.Get<int>("width");
  info.height = f.Get<int>("height");
  info.frame_count = f.Get<int>("frame_count");
  info.has_grid = f.Get<bool>("has_grid", false);
  info.has_truth = f.Get<bool>("has_truth", true);  // datasets before it were all simulated
  info.software_version = f.Get<std::string>("software_version", "");
  info.camera_model = f.Get<std::string>("camera_model", "");
  if (f.Has("camera")) {
    const JsonFields cam = f.Child("camera");
    info.intrinsics = {cam.Get<double>("fx"), cam.Get<double>("fy"), cam.Get<double>("cx"), cam.Get<double>("cy")};
    cam.Read("position_m", info.camera_pose.position_m);
    cam.Read("rotation", info.camera_pose.rotation);
  }
  if (f.Has("calibration")) {
    const JsonFields c = f.Child("calibration");
    SensorCalibration& k = info.calibration;
    c.Read("preset", k.preset);
    c.Read("finger_counts_per_motor_rad", k.finger_counts_per_motor_rad);
    c.Read("spread_counts_per_motor_rad", k.spread_counts_per_motor_rad);
    c.Read("proximal_ratio", k.proximal_ratio);
    c.Read("distal_ratio", k.distal_ratio);
    c.Read("spread_ratio", k.spread_ratio);
    c.Read("strain_offset_counts", k.strain_offset_counts);
    c.Read("strain_gain_counts_per_Nm", k.strain_gain_counts_per_Nm);
    c.Read("strain_noise_counts", k.strain_noise_counts);
    c.Read("strain_max_counts", k.strain_max_counts);
  }
  info.Validate(source);
  return info;
}

std::string InfoToJson(const DatasetInfo& info) {
  const SensorCalibration& k = info.calibration;
  json j = {
      {"format", info.format},
      {"version", info.version},
      {"scene", info.scene},
      {"object", info.object},
      {"seed", info.seed},
      {"fps", info.fps},
      {"width", info.width},
      {"height", info.height},
      {"frame_count", info.frame_count},
      {"has_grid", info.has_grid},
      {"has_truth", info.has_truth},
      {"camera",
       {{"fx", info.intrinsics.fx},
        {"fy", info.intrinsics.fy},
        {"cx", info.intrinsics.cx},
        {"cy", info.intrinsics.cy},
        {"position_m", info.camera_pose.position_m},
        {"rotation", info.camera_pose.rotation}}},
      {"calibration",
       {{"preset", k.preset},
        {"finger_counts_per_motor_rad", k.finger_counts_per_motor_rad},
        {"spread_counts_per_motor_rad", k.spread_counts_per_motor_rad},
        {"proximal_ratio", k.proximal_ratio},
        {"distal_ratio", k.distal_ratio},
        {"spread_ratio", k.spread_ratio},
        {"strain_offset_counts", k.strain_offset_counts},
        {"strain_gain_counts_per_Nm", k.strain_gain_counts_per_Nm},
        {"strain_noise_counts", k.strain_noise_counts},
        {"strain_max_counts", k.strain_max_counts}}},
      {"software_version", info.software_version},
  };
  if (!info.camera_model.empty()) j["camera_model"] = info.camera_model;
  return j.dump(2) + "\n";
}

std::vector<SensorSample> ReadSensors(const fs::path& path, int expected_frames) {
  return ParseSensors(ReadFile(path), path.string(), expected_frames);
}

namespace {

// A hand reports its encoders and gauges as 32-bit counts at most; a value beyond that is a damaged
// file, and would train a model whose normalisation squeezes every real reading to one value.
void CheckSensorCounts(double v, const std::string& column, const std::string& source, size_t row) {
  if (std::fabs(v) <= kMaxSensorCounts) return;
  throw InputError(source + " line " + std::to_string(row + 2) + ": column " + column + " = " + FormatCsvNumber(v) +
                   ", expected within +-" + FormatCsvNumber(kMaxSensorCounts) + " counts");
}

}  // namespace

std::vector<SensorSample> ParseSensors(const std::string& text, const std::string& source, int expected_frames) {
  const CsvTable t =
      ParseCsv(text, source, {"frame", "time_s", "p1", "p2", "p3", "spread", "f1", "f2", "f3"});
  const int c_frame = t.Column("frame", source), c_time = t.Column("time_s", source);
  const int c_p[3] = {t.Column("p1", source), t.Column("p2", source), t.Column("p3", source)};
  const int c_f[3] = {t.Column("f1", source), t.Column("f2", source), t.Column("f3", source)};
  const int c_spread = t.Column("spread", source);
  std::vector<SensorSample> samples;
  std::vector<int> frames;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    SensorSample s;
    s.frame = FrameOf(row[c_frame], -1, source, r);
    s.time_s = row[c_time];
    for (int c : {c_p[0], c_p[1], c_p[2], c_spread, c_f[0], c_f[1], c_f[2]}) {
      CheckSensorCounts(row[c], t.columns[c], source, r);
    }
    for (int i = 0; i < 3; ++i) {
      s.finger_counts[i] = row[c_p[i]];
      s.strain_counts[i] = row[c_f[i]];
    }
    s.spread_counts = row[c_spread];
    frames.push_back(s.frame);
    samples.push_back(s);
  }
  CheckFrameSequence(frames, expected_frames, source);
  return samples;
}

std::string SensorsToCsv(const std::vector<SensorSample>& samples) {
  std::string out = "frame,time_s,p1,p2,p3,spread,f1,f2,f3\n";
  for (const SensorSample& s : samples) {
    out += Join({double(s.frame), s.time_s, s.finger_counts[0], s.finger_counts[1], s.finger_counts[2],
                 s.spread_counts, s.strain_counts[0], s.strain_counts[1], s.strain_counts[2]});
  }
  return out;
}

std::vector<std::vector<Point2>> ReadContours(const fs::path& path, int frame_count) {
  return ParseContours(ReadFile(path), path.string(), frame_count);
}

std::vector<std::vector<Point2>> ParseContours(const std::string& text, const std::string& source,
                                               int frame_count) {
  const CsvTable t = ParseCsv(text, source, {"frame", "x", "y"});
  const int c_frame = t.Column("frame", source), c_x = t.Column("x", source), c_y = t.Column("y", source);
  std::vector<std::vector<Point2>> contours(frame_count);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const int frame = FrameOf(t.rows[r][c_frame], frame_count, source, r);
    CheckPixelCoordinate(t.rows[r][c_x], "x", std::nullopt, source + " row " + std::to_string(r + 1));
    CheckPixelCoordinate(t.rows[r][c_y], "y", std::nullopt, source + " row " + std::to_string(r + 1));
    contours[frame].push_back({t.rows[r][c_x], t.rows[r][c_y]});
  }
  return contours;
}

std::string ContoursToCsv(const std::vector<std::vector<Point2>>& contours) {
  std::string out = "frame,x,y\n";
  for (size_t f = 0; f < contours.size(); ++f) {
    for (const Point2& p : contours[f]) out += Join({double(f), p.x, p.y});
  }
  return out;
}

std::vector<std::vector<LabeledPoint>> ReadLabeledPoints(const fs::path& path, int frame_count) {
  return ParseLabeledPoints(ReadFile(path), path.string(), frame_count);
}

std::vector<std::vector<LabeledPoint>> ParseLabeledPoints(const std::string& text, const std::string& source,
                                                          int frame_count) {
  const CsvTable t = ParseCsv(text, source, {"frame", "id", "x", "y", "visible"});
  const int c_frame = t.Column("frame", source), c_id = t.Column("id", source);
  const int c_x = t.Column("x", source), c_y = t.Column("y", source), c_v = t.Column("visible", source);
  const bool has_outline = std::find(t.columns.begin(), t.columns.end(), "on_outline") != t.columns.end();
  const int c_o = has_outline ? t.Column("on_outline", source) : -1;
  std::vector<std::vector<LabeledPoint>> points(frame_count);
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const int frame = FrameOf(row[c_frame], frame_count, source, r);
    const int id = IdOf(row[c_id], "id", source + " row " + std::to_string(r + 1));
    const bool visible = row[c_v] != 0;
    const bool on_outline = has_outline ? row[c_o] != 0 : visible;
    if (on_outline && !visible) {
      throw InputError(source + " row " + std::to_string(r + 1) + ": on_outline = 1 for a marker that is not visible");
    }
    CheckPixelCoordinate(row[c_x], "x", std::nullopt, source + " row " + std::to_string(r + 1));
    CheckPixelCoordinate(row[c_y], "y", std::nullopt, source + " row " + std::to_string(r + 1));
    points[frame].push_back({id, {row[c_x], row[c_y]}, visible, on_outline});
  }
  return points;
}

std::string LabeledPointsToCsv(const std::vector<std::vector<LabeledPoint>>& points, bool with_on_outline) {
  std::string out = with_on_outline ? "frame,id,x,y,visible,on_outline\n" : "frame,id,x,y,visible\n";
  for (size_t f = 0; f < points.size(); ++f) {
    for (const LabeledPoint& p : points[f]) {
      std::vector<double> row = {double(f), double(p.id), p.p.x, p.p.y, p.visible ? 1.0 : 0.0};
      if (with_on_outline) row.push_back(p.on_outline ? 1.0 : 0.0);
      out += Join(row);
    }
  }
  return out;
}

namespace {
const std::vector<std::string> kStateColumns = {
    "frame", "time_s", "q_prox1", "q_prox2", "q_prox3", "q_dist1", "q_dist2", "q_dist3", "q_spread",
    "force1_N", "force2_N", "force3_N", "torque1_Nm", "torque2_Nm", "torque3_Nm",
    "breakaway1", "breakaway2", "breakaway3", "motion"};

// Columns appended for issue 16: per finger f its object contact (world m, then pixels) and its
// force from the object, then the palm's. An older file has none of them.
constexpr int kContactColumnsPerFinger = 6;
const std::vector<std::string> kStateContactColumns = [] {
  std::vector<std::string> names;
  for (int f = 1; f <= 3; ++f) {
    const std::string contact = "contact" + std::to_string(f);
    for (const char* axis : {"_x_m", "_y_m", "_z_m", "_u_px", "_v_px"}) names.push_back(contact + axis);
    names.push_back("finger" + std::to_string(f) + "_object_force_N");
  }
  names.push_back("palm_force_N");
  return names;
}();

bool HasAnyColumn(const CsvTable& t, const std::vector<std::string>& names) {
  return std::any_of(names.begin(), names.end(), [&](const std::string& name) {
    return std::find(t.columns.begin(), t.columns.end(), name) != t.columns.end();
  });
}

// A force magnitude: finite (ParseCsv checked) and not negative.
double MagnitudeOf(double value, const std::string& column, const std::string& source, size_t row) {
  if (value < 0) {
    throw InputError(source + " line " + std::to_string(row + 2) + ": column " + column + " = " +
                     FormatCsvNumber(value) + ", expected >= 0");
  }
  return value;
}

// Reads the contact columns of one row; `col` holds their indices in kStateContactColumns' order.
void ReadObjectContacts(const std::vector<double>& row, const std::vector<int>& col, const std::string& source,
                        size_t r, StateSample* s) {
  s->has_object_contacts = true;
  for (int f = 0; f < 3; ++f) {
    const int* c = &col[kContactColumnsPerFinger * f];
    s->contact_point_m[f] = {row[c[0]], row[c[1]], row[c[2]]};
    s->contact_px[f] = {row[c[3]], row[c[4]]};
    s->finger_object_force_N[f] = MagnitudeOf(row[c[5]], kStateContactColumns[kContactColumnsPerFinger * f + 5], source, r);
  }
  s->palm_force_N = MagnitudeOf(row[col.back()], kStateContactColumns.back(), source, r);
}

std::vector<double> ObjectContactValues(const StateSample& s) {
  std::vector<double> values;
  for (int f = 0; f < 3; ++f) {
    const auto& p = s.contact_point_m[f];
    values.insert(values.end(), {p[0], p[1], p[2], s.contact_px[f].x, s.contact_px[f].y, s.finger_object_force_N[f]});
  }
  values.push_back(s.palm_force_N);
  return values;
}
}  // namespace

std::vector<StateSample> ReadState(const fs::path& path, int expected_frames) {
  return ParseState(ReadFile(path), path.string(), expected_frames);
}

std::vector<StateSample> ParseState(const std::string& text, const std::string& source, int expected_frames) {
  const CsvTable t = ParseCsv(text, source, kStateColumns);
  std::vector<int> col;
  for (const std::string& name : kStateColumns) col.push_back(t.Column(name, source));
  // The contact columns come all together or not at all (a file from before them).
  std::vector<int> contact_col;
  if (HasAnyColumn(t, kStateContactColumns)) {
    for (const std::string& name : kStateContactColumns) contact_col.push_back(t.Column(name, source));
  }
  std::vector<StateSample> samples;
  std::vector<int> frames;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    StateSample s;
    s.frame = FrameOf(row[col[0]], -1, source, r);
    s.time_s = row[col[1]];
    for (int i = 0; i < 3; ++i) {
      s.proximal_rad[i] = row[col[2 + i]];
      s.distal_rad[i] = row[col[5 + i]];
      s.contact_force_N[i] = row[col[9 + i]];
      s.distal_torque_Nm[i] = row[col[12 + i]];
      s.breakaway[i] = row[col[15 + i]] != 0;
    }
    s.spread_rad = row[col[8]];
    s.motion = row[col[18]] != 0;
    if (!contact_col.empty()) ReadObjectContacts(row, contact_col, source, r, &s);
    frames.push_back(s.frame);
    samples.push_back(s);
  }
  CheckFrameSequence(frames, expected_frames, source);
  return samples;
}

std::string StateToCsv(const std::vector<StateSample>& samples) {
  // The contact columns only when every sample has them: zeros would read back as measured.
  const bool with_contacts = std::all_of(samples.begin(), samples.end(), [](const StateSample& s) {
    return s.has_object_contacts;
  });
  std::string out;
  for (size_t i = 0; i < kStateColumns.size(); ++i) out += (i ? "," : "") + kStateColumns[i];
  if (with_contacts) {
    for (const std::string& name : kStateContactColumns) out += "," + name;
  }
  out += '\n';
  for (const StateSample& s : samples) {
    std::vector<double> values = {double(s.frame), s.time_s, s.proximal_rad[0], s.proximal_rad[1], s.proximal_rad[2],
                                  s.distal_rad[0], s.distal_rad[1], s.distal_rad[2], s.spread_rad,
                                  s.contact_force_N[0], s.contact_force_N[1], s.contact_force_N[2],
                                  s.distal_torque_Nm[0], s.distal_torque_Nm[1], s.distal_torque_Nm[2],
                                  double(s.breakaway[0]), double(s.breakaway[1]), double(s.breakaway[2]),
                                  s.motion ? 1.0 : 0.0};
    if (with_contacts) {
      const std::vector<double> contacts = ObjectContactValues(s);
      values.insert(values.end(), contacts.begin(), contacts.end());
    }
    out += Join(values);
  }
  return out;
}

Track ReadTrack(const fs::path& path, int expected_frames, std::optional<ImageSize> image) {
  return ParseTrack(ReadFile(path), path.string(), expected_frames, image);
}

Track ReadTrackOfDataset(const fs::path& path, const DatasetInfo& info, const fs::path& info_path) {
  Track track = ReadTrack(path, -1, ImageSize{info.width, info.height});
  // Frame f of the track is frame f of the dataset: never cut or pad one to fit the other.
  if (static_cast<int>(track.frames.size()) != info.frame_count) {
    throw InputError(path.string() + ": " + std::to_string(track.frames.size()) + " frames, expected " +
                     std::to_string(info.frame_count) + " as " + info_path.string() + " states");
  }
  return track;
}

Track ParseTrack(const std::string& text, const std::string& source, int expected_frames,
                 std::optional<ImageSize> image) {
  const CsvTable t = ParseCsv(text, source, {"frame", "node", "x", "y"}, /*allow_non_finite=*/true);
  const int c_frame = t.Column("frame", source), c_node = t.Column("node", source);
  const int c_x = t.Column("x", source), c_y = t.Column("y", source);
  int c_status = -1;
  for (size_t i = 0; i < t.columns.size(); ++i) {
    if (t.columns[i] == "status") c_status = static_cast<int>(i);
  }
  Track track;
  for (size_t r = 0; r < t.rows.size(); ++r) {
    const auto& row = t.rows[r];
    const std::string where = source + " line " + std::to_string(r + 2);
    if (!std::isfinite(row[c_frame]) || !std::isfinite(row[c_node])) {
      throw InputError(where + ": frame and node must be finite numbers");
    }
    const int frame = FrameOf(row[c_frame], -1, source, r);
    const int node = IdOf(row[c_node], "node", where);
    int status = 0;
    if (c_status >= 0) {
      const double s = row[c_status];
      if (s != 0 && s != 1 && s != 2) {
        throw InputError(where + ": status = " + FormatCsvNumber(s) + ", expected 0, 1 or 2");
      }
      status = static_cast<int>(s);
    }
    if (frame == static_cast<int>(track.frames.size())) {
      if (frame > 0 && static_cast<int>(track.frames.back().nodes.size()) != track.node_count &&
          track.frames.back().status != TrackStatus::kLost) {
        throw InputError(source + ": frame " + std::to_string(frame - 1) + " has " +
                         std::to_string(track.frames.back().nodes.size()) + " nodes, expected " +
                         std::to_string(track.node_count));
      }
      track.frames.push_back({static_cast<TrackStatus>(status), {}});
    } else if (frame != static_cast<int>(track.frames.size()) - 1) {
      throw InputError(where + ": frame " + std::to_string(frame) + " out of order, expected " +
                       std::to_string(track.frames.size() - 1) + " or " + std::to_string(track.frames.size()));
    }
    TrackFrame& tf = track.frames.back();
    if (static_cast<int>(tf.status) != status) {
      throw InputError(where + ": status changes within frame " + std::to_string(frame));
    }
    if (tf.status == TrackStatus::kLost) continue;
    if (!std::isfinite(row[c_x]) || !std::isfinite(row[c_y])) {
      throw InputError(where + ": x, y must be finite unless status is 2 (lost)");
    }
    CheckPixelCoordinate(row[c_x], "x", image ? std::optional<int>(image->width) : std::nullopt, where);
    CheckPixelCoordinate(row[c_y], "y", image ? std::optional<int>(image->height) : std::nullopt, where);
    if (node != static_cast<int>(tf.nodes.size())) {
      throw InputError(where + ": node " + std::to_string(node) + ", expected " + std::to_string(tf.nodes.size()));
    }
    tf.nodes.push_back({row[c_x], row[c_y]});
    if (frame == 0) track.node_count = static_cast<int>(tf.nodes.size());
  }
  if (track.frames.empty()) throw InputError(source + ": no rows");
  for (size_t f = 0; f < track.frames.size(); ++f) {
    const TrackFrame& tf = track.frames[f];
    if (tf.status != TrackStatus::kLost && static_cast<int>(tf.nodes.size()) != track.node_count) {
      throw InputError(source + ": frame " + std::to_string(f) + " has " + std::to_string(tf.nodes.size()) +
                       " nodes, expected " + std::to_string(track.node_count));
    }
  }
  if (expected_frames >= 0 && static_cast<int>(track.frames.size()) != expected_frames) {
    throw InputError(source + ": expected " + std::to_string(expected_frames) + " frames, got " +
                     std::to_string(track.frames.size()));
  }
  return track;
}

std::string TrackCsvHeader() { return "frame,node,x,y,status\n"; }

std::string TrackFrameToCsv(int frame, const TrackFrame& track_frame, int node_count) {
  std::string out;
  const double status = static_cast<double>(track_frame.status);
  if (track_frame.status == TrackStatus::kLost) {
    for (int n = 0; n < node_count; ++n) out += Join({double(frame), double(n), NAN, NAN, status});
    return out;
  }
  for (size_t n = 0; n < track_frame.nodes.size(); ++n) {
    out += Join({double(frame), double(n), track_frame.nodes[n].x, track_frame.nodes[n].y, status});
  }
  return out;
}

std::string TrackToCsv(const Track& track) {
  std::string out = TrackCsvHeader();
  for (size_t f = 0; f < track.frames.size(); ++f) {
    out += TrackFrameToCsv(static_cast<int>(f), track.frames[f], track.node_count);
  }
  return out;
}

}  // namespace softbench::dataset
