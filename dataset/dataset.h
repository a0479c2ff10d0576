#pragma once
// The softbench dataset format, version 1 (docs/dataset.md): plain data types and their readers and
// writers. Knows nothing of MuJoCo, so vision/, learning/ and apps/ read simulated and real recordings
// alike. Every reader validates and throws InputError naming the file, the line and the field.
#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "geometry/point.h"

namespace softbench::dataset {

inline constexpr const char* kFormatName = "softbench-dataset";
inline constexpr int kFormatVersion = 1;
inline constexpr int kMaxFrameCount = 10'000'000;  // frames in one dataset (~93 h at 30 fps)

// Pinhole intrinsics of the top camera, pixels (x right, y down, origin at the top-left pixel centre).
struct CameraIntrinsics {
  double fx = 0;  // focal length along x, px
  double fy = 0;  // focal length along y, px
  double cx = 0;  // principal point x, px
  double cy = 0;  // principal point y, px
};

// Camera pose in the world frame (z up, palm centre at the origin).
struct CameraPose {
  std::array<double, 3> position_m{0, 0, 0};  // optical centre, m
  std::array<double, 9> rotation{1, 0, 0, 0, 1, 0, 0, 0, 1};  // camera-to-world, row-major; camera
                                                              // axes x right, y down, z forward
};

// How the simulated (or real) hand's raw readings map to physical units.
struct SensorCalibration {
  std::string preset;                      // the hand's sensor model (bh8-262, bh8-280), "" if unknown
  double finger_counts_per_motor_rad = 0;  // encoder counts per radian of finger motor shaft
  double spread_counts_per_motor_rad = 0;  // encoder counts per radian of spread motor shaft
  double proximal_ratio = 0;               // motor rad per proximal-link rad (125)
  double distal_ratio = 0;                 // motor rad per distal-link rad relative to proximal (375)
  double spread_ratio = 0;                 // spread motor rad per spread rad (17.5)
  double strain_offset_counts = 0;         // strain reading at zero torque
  double strain_gain_counts_per_Nm = 0;    // strain counts per N·m about the distal joint
  double strain_noise_counts = 0;          // standard deviation of the additive reading noise
  double strain_max_counts = 0;            // ADC full scale; readings are clamped to [0, max]
};

// Contents of dataset.json.
struct DatasetInfo {
  std::string format = kFormatName;
  int version = kFormatVersion;
  std::string scene;           // scene name (or a free label for real recordings)
  std::string object;          // object name, e.g. round_ball
  uint64_t seed = 0;           // seed the dataset was generated from
  double fps = 0;              // camera frames per second, > 0
  int width = 0;               // frame width, px, > 0
  int height = 0;              // frame height, px, > 0
  int frame_count = 0;         // number of frames, 1..kMaxFrameCount
  bool has_grid = false;       // the object carries a printed grid (truth/grid.csv is non-empty)
  bool has_truth = true;       // false for a real recording (softbench import): no truth/ folder
  CameraIntrinsics intrinsics;
  CameraPose camera_pose;
  SensorCalibration calibration;
  std::string software_version;
  // The camera effects the frames carry (sim/camera_model.h), in words; "" = an ideal camera (the
  // field is then not written).
  std::string camera_model;

  // Throws InputError listing every problem, each naming `source` and the field.
  void Validate(const std::string& source) const;
};

// One row of sensors.csv: what the hand reports at a camera frame.
struct SensorSample {
  int frame = 0;
  double time_s = 0;
  std::array<double, 3> finger_counts{};  // p1..p3, finger motor encoder counts
  double spread_counts = 0;               // spread motor encoder counts
  std::array<double, 3> strain_counts{};  // f1..f3, raw strain-gauge counts
};

// A pixel position (x right, y down): geometry's point type.
using Point2 = geometry::Point2;

// A point with identity, as in truth/markers.csv and truth/grid.csv.
struct LabeledPoint {
  int id = 0;
  Point2 p;
  bool visible = true;     // not hidden by the hand
  bool on_outline = true;  // markers only: visible and still on the outline (its surface has not
                           // turned towards the camera since rest); = visible when a file has no such column
};

// One row of truth/state.csv: the simulator's exact state at a camera frame.
struct StateSample {
  int frame = 0;
  double time_s = 0;
  std::array<double, 3> proximal_rad{};  // true proximal joint angles
  std::array<double, 3> distal_rad{};    // true distal joint angles, relative to proximal
  double spread_rad = 0;                 // true spread angle of F1 (F2 mirrors it)
  std::array<double, 3> contact_force_N{};    // total contact force on each finger
  std::array<double, 3> distal_torque_Nm{};   // contact torque about each distal joint
  std::array<int, 3> breakaway{};             // 1 once the TorqueSwitch has released the proximal link
  bool motion = false;                        // anything moved since the previous frame

  // Each finger's contact with the object (columns added for issue 16; false and the defaults
  // below when read from an older state.csv without them).
  bool has_object_contacts = false;
  // Force-weighted mean position of the contacts between the finger's links (proximal and distal)
  // and the object; the fingertip site when the finger does not touch it. World, m.
  std::array<std::array<double, 3>, 3> contact_point_m{};
  std::array<Point2, 3> contact_px{};              // contact_point_m projected with the camera
  std::array<double, 3> finger_object_force_N{};   // magnitude of the finger's total force from the object
  double palm_force_N = 0;                         // magnitude of the palm's total force from the object
};

// Status of one frame of a tracking result (track.csv column `status`).
enum class TrackStatus : int {
  kFitted = 0,  // motion detected; nodes fitted to this frame's contour
  kHeld = 1,    // no motion detected; nodes kept from the previous frame (valid for this frame)
  kLost = 2,    // object or contour not found; x and y are NaN ("no node"), never made-up positions
};

// One frame of a tracking result: a fixed node set whose ids keep their identity over the sequence.
struct TrackFrame {
  TrackStatus status = TrackStatus::kFitted;
  std::vector<Point2> nodes;  // nodes[id]; empty when status is kLost
};

// A tracking result, as in track.csv (frame,node,x,y,status).
struct Track {
  int node_count = 0;
  std::vector<TrackFrame> frames;  // frames[frame], every frame of the sequence
};

// File layout of a dataset folder.
struct DatasetPaths {
  std::filesystem::path root;
  std::filesystem::path Info() const { return root / "dataset.json"; }
  std::filesystem::path Sensors() const { return root / "sensors.csv"; }
  std::filesystem::path Frame(int frame) const;        // frames/NNNNNN.png
  std::filesystem::path Mask(int frame) const;         // truth/mask/NNNNNN.png
  std::filesystem::path Silhouette(int frame) const;   // truth/silhouette/NNNNNN.png
  std::filesystem::path Contours() const { return root / "truth" / "contours.csv"; }
  std::filesystem::path Markers() const { return root / "truth" / "markers.csv"; }
  std::filesystem::path Grid() const { return root / "truth" / "grid.csv"; }
  std::filesystem::path State() const { return root / "truth" / "state.csv"; }
  // What a command reading the dataset must never overwrite (common/output_guard.h): its files and its
  // frames/ and truth/ folders. The root itself is not listed: new outputs may go inside it (track.csv).
  std::vector<std::filesystem::path> Contents() const {
    return {Info(), Sensors(), root / "frames", root / "truth"};
  }
};

// "000042.png"
std::string FrameFileName(int frame);

// Throws InputError "DIR is a recording without truth/: COMMAND needs the simulator's ground truth
// (docs/dataset.md)" when `info` (read from `root`) has no truth; `command` is e.g. "eval".
void RequireTruth(const DatasetInfo& info, const std::filesystem::path& root, const std::string& command);

// Each reader below takes a path; its Parse twin takes the file's text, with `source` naming it in
// errors (the path readers call them; fuzz targets and tests use them directly).

// dataset.json
DatasetInfo ReadInfo(const std::filesystem::path& path);
DatasetInfo ParseInfo(const std::string& json_text, const std::string& source);
std::string InfoToJson(const DatasetInfo& info);

// Largest magnitude of a sensor reading (encoder or strain counts): a 32-bit counter's range.
inline constexpr double kMaxSensorCounts = 2147483648.0;

// sensors.csv; `expected_frames` < 0 accepts any count, otherwise the row count must match.
std::vector<SensorSample> ReadSensors(const std::filesystem::path& path, int expected_frames = -1);
std::vector<SensorSample> ParseSensors(const std::string& csv_text, const std::string& source,
                                       int expected_frames = -1);
std::string SensorsToCsv(const std::vector<SensorSample>& samples);

// truth/contours.csv: one ordered polygon per frame (frames 0..frame_count-1; a frame may be empty).
std::vector<std::vector<Point2>> ReadContours(const std::filesystem::path& path, int frame_count);
std::vector<std::vector<Point2>> ParseContours(const std::string& csv_text, const std::string& source,
                                               int frame_count);
std::string ContoursToCsv(const std::vector<std::vector<Point2>>& contours);

// truth/markers.csv and truth/grid.csv: points with identity per frame. Markers also carry
// `on_outline` (a column older files lack: then it reads as `visible`).
std::vector<std::vector<LabeledPoint>> ReadLabeledPoints(const std::filesystem::path& path,
                                                         int frame_count);
std::vector<std::vector<LabeledPoint>> ParseLabeledPoints(const std::string& csv_text,
                                                          const std::string& source, int frame_count);
std::string LabeledPointsToCsv(const std::vector<std::vector<LabeledPoint>>& points, bool with_on_outline = false);

// truth/state.csv
std::vector<StateSample> ReadState(const std::filesystem::path& path, int expected_frames = -1);
std::vector<StateSample> ParseState(const std::string& csv_text, const std::string& source,
                                    int expected_frames = -1);
std::string StateToCsv(const std::vector<StateSample>& samples);

// The frame size pixel coordinates refer to.
struct ImageSize {
  int width = 0;   // px, > 0
  int height = 0;  // px, > 0
};
// Pixel coordinates read from files (track nodes; truth contours and points) may lie off the image (a
// contour partly out of view), but no farther than this many image sizes from the origin; without a
// known image size, no farther than kMaxPixelCoordinate_px. Absurd values (1e30) would make the
// float->int conversions of the metrics undefined.
inline constexpr double kPixelCoordinateImageSizes = 10;
inline constexpr double kMaxPixelCoordinate_px = 1e6;

// track.csv. Every frame 0..n-1 must be present with the same node ids 0..node_count-1; x,y may be
// NaN only on kLost frames and lie within the bounds above. `expected_frames` < 0 accepts any count.
Track ReadTrack(const std::filesystem::path& path, int expected_frames = -1,
                std::optional<ImageSize> image = std::nullopt);
// The same, the count and image size taken from a dataset: a track of another length is an error
// naming both files ("track.csv: 23 frames, expected 24 as ds/dataset.json states").
Track ReadTrackOfDataset(const std::filesystem::path& path, const DatasetInfo& info,
                         const std::filesystem::path& info_path);
Track ParseTrack(const std::string& csv_text, const std::string& source, int expected_frames = -1,
                 std::optional<ImageSize> image = std::nullopt);
std::string TrackToCsv(const Track& track);
// The same text in pieces, for writing a track as it is made: the header line, then each frame's rows.
std::string TrackCsvHeader();
std::string TrackFrameToCsv(int frame, const TrackFrame& track_frame, int node_count);

}  // namespace softbench::dataset
