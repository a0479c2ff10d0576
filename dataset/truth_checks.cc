#include "dataset/truth_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>
#include <numeric>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <utility>

#include "common/error.h"
#include "dataset/dataset.h"
#include "geometry/hausdorff.h"
#include "geometry/mask_boundary.h"

namespace softbench::dataset {
namespace fs = std::filesystem;

namespace {

constexpr double kContactForce_N = 0.05;  // a tip force above this counts as contact
constexpr size_t kMinLoadingFrames = 5;    // a closing with fewer frames to its peak gives no correlation
constexpr double kHueTolerance_deg = 20;  // shading changes value and saturation, hardly hue
constexpr double kOpenProximal_rad = 0.02;  // every proximal link below this: the hand is open

bool HandOpen(const StateSample& s) {
  return std::all_of(s.proximal_rad.begin(), s.proximal_rad.end(), [](double q) { return q < kOpenProximal_rad; });
}

// Reads one image of the dataset; every pixel loop below indexes frame, mask and silhouette alike, so
// an image of another size than dataset.json states is refused (it would be read out of bounds).
cv::Mat ReadImageOfSize(const fs::path& path, int imread_flags, cv::Size expected) {
  cv::Mat m = cv::imread(path.string(), imread_flags);
  if (m.empty()) throw InputError(path.string() + ": missing or unreadable image");
  if (m.size() != expected) {
    throw InputError(path.string() + ": " + std::to_string(m.cols) + "x" + std::to_string(m.rows) + ", expected " +
                     std::to_string(expected.width) + "x" + std::to_string(expected.height) + " as dataset.json states");
  }
  return m;
}

cv::Mat ReadMask(const fs::path& path, cv::Size expected) { return ReadImageOfSize(path, cv::IMREAD_GRAYSCALE, expected); }

cv::Point2d Centroid(const std::vector<cv::Point>& contour) {
  cv::Point2d c(0, 0);
  for (const cv::Point& p : contour) c += cv::Point2d(p);
  return c * (1.0 / std::max<size_t>(1, contour.size()));
}

// The contour turned by `deg` about its centroid and moved so that the centroid sits at `to`.
std::vector<cv::Point> Placed(const std::vector<cv::Point>& contour, cv::Point2d to, double deg) {
  const cv::Point2d c = Centroid(contour);
  const double cs = std::cos(deg * CV_PI / 180), sn = std::sin(deg * CV_PI / 180);
  std::vector<cv::Point> out;
  out.reserve(contour.size());
  for (const cv::Point& p : contour) {
    const cv::Point2d d = cv::Point2d(p) - c;
    out.emplace_back(cvRound(to.x + cs * d.x - sn * d.y), cvRound(to.y + sn * d.x + cs * d.y));
  }
  return out;
}

// Shape change without rigid motion: the Hausdorff distance to the rest contour once the contour's
// centroid is moved onto the rest's and it is turned by the angle that fits best (within ±30°), so
// that an object rolling, sliding or turning in the hand does not count as deformed. `rest_distance`
// is the distance map of the rest contour's pixels; the angle minimises the mean distance to it.
double RigidlyAlignedHausdorff(const std::vector<cv::Point>& contour, const std::vector<cv::Point>& rest,
                               const geometry::PixelDistanceMap& rest_distance) {
  if (contour.empty() || rest.empty()) return std::numeric_limits<double>::infinity();
  const cv::Point2d to = Centroid(rest);
  const cv::Size size = rest_distance.size();
  auto misfit = [&](double deg) {
    double sum = 0;
    for (const cv::Point& p : Placed(contour, to, deg)) {
      sum += rest_distance.Contains(p) ? rest_distance.At(p) : size.width + size.height;
    }
    return sum;
  };
  double best = 0, best_misfit = misfit(0);
  for (double step : {1.0, 0.1}) {  // whole degrees over ±30°, then tenths around the best
    const double centre = best, span = step == 1.0 ? 30 : 1;
    for (double deg = centre - span; deg <= centre + span + 1e-9; deg += step) {
      const double m = misfit(deg);
      if (m < best_misfit) best_misfit = m, best = deg;
    }
  }
  // Hausdorff distance (paper eq. 2) of the placed contour and the rest contour, as pixel point sets.
  const std::vector<cv::Point> placed = Placed(contour, to, best);
  return std::max(geometry::DirectedPointSetHausdorff(placed, rest_distance),
                  geometry::DirectedPointSetHausdorff(rest, geometry::PixelDistanceMap(placed, size)));
}

std::vector<double> Ranks(const std::vector<double>& v) {
  std::vector<size_t> order(v.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t i, size_t j) { return v[i] < v[j]; });
  std::vector<double> rank(v.size());
  for (size_t i = 0; i < order.size();) {
    size_t j = i;
    while (j + 1 < order.size() && v[order[j + 1]] == v[order[i]]) ++j;
    for (size_t k = i; k <= j; ++k) rank[order[k]] = 0.5 * (i + j);
    i = j + 1;
  }
  return rank;
}

double Spearman(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 3) return std::numeric_limits<double>::quiet_NaN();  // not measured
  const std::vector<double> rx = Ranks(x), ry = Ranks(y);
  const double mx = std::accumulate(rx.begin(), rx.end(), 0.0) / rx.size();
  const double my = std::accumulate(ry.begin(), ry.end(), 0.0) / ry.size();
  double sxy = 0, sxx = 0, syy = 0;
  for (size_t i = 0; i < rx.size(); ++i) {
    sxy += (rx[i] - mx) * (ry[i] - my);
    sxx += (rx[i] - mx) * (rx[i] - mx);
    syy += (ry[i] - my) * (ry[i] - my);
  }
  // A constant series has no ranks to correlate: undefined, not 0.
  return sxx > 0 && syy > 0 ? sxy / std::sqrt(sxx * syy) : std::numeric_limits<double>::quiet_NaN();
}

double HueDistance(double a, double b) {
  const double d = std::fabs(a - b);
  return std::min(d, 360 - d);
}

double Percentile(std::vector<double> v, double q) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(q * (v.size() - 1) + 0.5))];
}

// True when `p` lies inside triangle `t` or on its edges (never for a degenerate triangle).
bool InsideTriangle(const std::array<Point2, 3>& t, const Point2& p) {
  const auto cross = [](const Point2& a, const Point2& b, const Point2& c) {
    return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
  };
  if (cross(t[0], t[1], t[2]) == 0) return false;
  const double d[3] = {cross(t[0], t[1], p), cross(t[1], t[2], p), cross(t[2], t[0], p)};
  const bool negative = d[0] < 0 || d[1] < 0 || d[2] < 0, positive = d[0] > 0 || d[1] > 0 || d[2] > 0;
  return !(negative && positive);
}

// Widest angle between consecutive points around `centre`, degrees; 360 with fewer than two.
double WidestAngularGapDeg(const std::vector<Point2>& points, const Point2& centre) {
  if (points.size() < 2) return 360;
  std::vector<double> angles;
  for (const Point2& p : points) angles.push_back(std::atan2(p.y - centre.y, p.x - centre.x) * 180 / M_PI);
  std::sort(angles.begin(), angles.end());
  double widest = 360 - (angles.back() - angles.front());  // across the ±180° seam
  for (size_t i = 1; i < angles.size(); ++i) widest = std::max(widest, angles[i] - angles[i - 1]);
  return widest;
}

double TotalFingerForce(const StateSample& s) {
  return s.finger_object_force_N[0] + s.finger_object_force_N[1] + s.finger_object_force_N[2];
}

// Each closing as frames [first, end): a run of frames in which the hand is not open.
std::vector<std::pair<int, int>> HandClosings(const std::vector<StateSample>& state) {
  std::vector<std::pair<int, int>> closings;
  for (int i = 0; i < static_cast<int>(state.size());) {
    if (HandOpen(state[i])) {
      ++i;
      continue;
    }
    const int first = i;
    while (i < static_cast<int>(state.size()) && !HandOpen(state[i])) ++i;
    closings.push_back({first, i});
  }
  return closings;
}

// Centroid of a mask image's object pixels; throws when it has none.
Point2 MaskCentroid(const fs::path& path, cv::Size image_size) {
  const cv::Moments m = cv::moments(ReadMask(path, image_size), true);
  if (m.m00 <= 0) throw InputError(path.string() + ": the object is not in the frame");
  return {m.m10 / m.m00, m.m01 / m.m00};
}

// The squeeze geometry at each closing's peak of total finger force, and the palm's peak force.
void MeasureSqueezes(const DatasetPaths& paths, cv::Size image_size, const std::vector<StateSample>& state,
                     TruthReport* r) {
  r->grasp_contacts_measured = !state.empty() && state.front().has_object_contacts;
  if (!r->grasp_contacts_measured) return;
  for (const StateSample& s : state) r->palm_force_max_N = std::max(r->palm_force_max_N, s.palm_force_N);
  for (const auto& [first, end] : HandClosings(state)) {
    const auto peak_it = std::max_element(state.begin() + first, state.begin() + end, [](const auto& a, const auto& b) {
      return TotalFingerForce(a) < TotalFingerForce(b);
    });
    if (TotalFingerForce(*peak_it) <= kContactForce_N) continue;  // the closing never reached the object
    const int peak = static_cast<int>(peak_it - state.begin());
    const SqueezeGeometry g =
        MeasureSqueeze(peak_it->contact_px, peak_it->finger_object_force_N, MaskCentroid(paths.Silhouette(peak), image_size));
    ++r->squeeze_closings;
    if (g.centroid_inside) {
      ++r->squeeze_centroid_inside;
    } else if (r->squeeze_first_outside_frame < 0) {
      r->squeeze_first_outside_frame = peak;
    }
    if (g.max_gap_deg > r->squeeze_max_gap_deg) {
      r->squeeze_max_gap_deg = g.max_gap_deg;
      r->squeeze_max_gap_frame = peak;
    }
  }
}

// ToText's squeeze line; says so when the dataset has no contact columns rather than print zeros.
std::string SqueezeLine(const TruthReport& r) {
  constexpr const char* kLabel = "squeeze at peak force       ";
  if (!r.grasp_contacts_measured) return std::string(kLabel) + "not measured (truth/state.csv has no contact columns)\n";
  char b[512];
  if (r.squeeze_closings == 0) {
    std::snprintf(b, sizeof b, "%sno closing pressed the object; palm force max %.2f N\n", kLabel, r.palm_force_max_N);
    return b;
  }
  char outside[64] = "";
  if (r.squeeze_first_outside_frame >= 0) std::snprintf(outside, sizeof outside, " (first outside: peak frame %d)", r.squeeze_first_outside_frame);
  std::snprintf(b, sizeof b,
                "%scentroid inside the 3 contacts in %d of %d closings%s; widest gap %.1f deg (frame %d); "
                "palm force max %.2f N\n",
                kLabel, r.squeeze_centroid_inside, r.squeeze_closings, outside, r.squeeze_max_gap_deg, r.squeeze_max_gap_frame,
                r.palm_force_max_N);
  return b;
}

}  // namespace

SqueezeGeometry MeasureSqueeze(const std::array<Point2, 3>& contact_px, const std::array<double, 3>& force_N,
                               const Point2& centroid) {
  std::vector<Point2> pressing;
  for (int f = 0; f < 3; ++f) {
    if (force_N[f] > kContactForce_N) pressing.push_back(contact_px[f]);
  }
  SqueezeGeometry g;
  g.pressing = static_cast<int>(pressing.size());
  g.centroid_inside = g.pressing == 3 && InsideTriangle({pressing[0], pressing[1], pressing[2]}, centroid);
  g.max_gap_deg = WidestAngularGapDeg(pressing, centroid);
  return g;
}

double LoadingCorrelation(const std::vector<double>& force, const std::vector<double>& strain) {
  const size_t peak = std::max_element(force.begin(), force.end()) - force.begin();
  if (force.empty() || peak + 1 < kMinLoadingFrames) return std::numeric_limits<double>::quiet_NaN();
  return Spearman(std::vector<double>(force.begin(), force.begin() + peak + 1),
                  std::vector<double>(strain.begin(), strain.begin() + peak + 1));
}

namespace {

// Strain of finger f against its true tip force while it closes (its motor advancing) in contact:
// the hand's strain gauge must follow the squeeze, not the release, when the opening finger can drag
// the back of its fingertip over the object.
void CheckFingerStrain(int f, double noise, const std::vector<SensorSample>& sensors,
                       const std::vector<StateSample>& state, TruthReport* r) {
  std::vector<double> force, strain, coupled_force, coupled_strain;
  // One closing alone, up to its peak force: the pooled figure mixes closings of different force
  // levels and the plateau after the peak. A closing is a run of frames whose motor count rises, so
  // a stall of the count near breakaway splits it (runs under 5 frames to their peak are skipped).
  size_t run_begin = 0;  // the current closing's first entry in force / strain
  r->loading_correlation_min[f] = 1;
  auto end_run = [&] {
    const double rho = LoadingCorrelation(std::vector<double>(force.begin() + run_begin, force.end()),
                                          std::vector<double>(strain.begin() + run_begin, strain.end()));
    if (!std::isnan(rho)) {
      r->loading_correlation_min[f] = std::min(r->loading_correlation_min[f], rho);
      ++r->loadings[f];
    }
    run_begin = force.size();
  };
  for (int i = 1; i < r->frames; ++i) {
    const bool closing = sensors[i].finger_counts[f] > sensors[i - 1].finger_counts[f];
    if (!closing || state[i].contact_force_N[f] <= kContactForce_N) {
      end_run();
      continue;
    }
    force.push_back(state[i].contact_force_N[f]);
    strain.push_back(sensors[i].strain_counts[f]);
    if (!state[i].breakaway[f]) {
      coupled_force.push_back(state[i].contact_force_N[f]);
      coupled_strain.push_back(sensors[i].strain_counts[f]);
    }
    // A reversal: the tip force rose markedly (10 %) while the strain reading fell beyond noise.
    if (state[i - 1].contact_force_N[f] > kContactForce_N &&
        state[i].contact_force_N[f] > 1.1 * state[i - 1].contact_force_N[f] &&
        sensors[i].strain_counts[f] < sensors[i - 1].strain_counts[f] - 4 * noise) {
      ++r->strain_reversals[f];
    }
  }
  end_run();
  if (r->loadings[f] == 0) r->loading_correlation_min[f] = std::numeric_limits<double>::quiet_NaN();
  r->contact_frames[f] = static_cast<int>(force.size());
  r->strain_force_correlation[f] = Spearman(force, strain);
  r->coupled_contact_frames[f] = static_cast<int>(coupled_force.size());
  r->coupled_strain_force_correlation[f] = Spearman(coupled_force, coupled_strain);
}

// Encoders: on coupled frames the count is the proximal angle times its ratio. Broken away, the
// proximal link must hold the angle it had at the first broken-away frame (the last coupled frame
// lies up to a frame's travel before the breakaway itself) while the distal link gains.
void CheckEncoders(const DatasetInfo& info, const std::vector<SensorSample>& sensors,
                   const std::vector<StateSample>& state, TruthReport* r) {
  const double cpr = info.calibration.finger_counts_per_motor_rad;
  std::array<double, 3> proximal_at_break{}, distal_at_break{};
  for (int i = 0; i < r->frames; ++i) {
    for (int f = 0; f < 3; ++f) {
      if (!state[i].breakaway[f]) {
        const double expected = state[i].proximal_rad[f] * info.calibration.proximal_ratio * cpr;
        r->encoder_max_error_counts = std::max(r->encoder_max_error_counts, std::fabs(sensors[i].finger_counts[f] - expected));
        distal_at_break[f] = state[i].distal_rad[f];
      } else {
        if (i == 0 || !state[i - 1].breakaway[f]) proximal_at_break[f] = state[i].proximal_rad[f];
        ++r->breakaway_frames;
        r->breakaway_proximal_drift_rad = std::max(r->breakaway_proximal_drift_rad, std::fabs(state[i].proximal_rad[f] - proximal_at_break[f]));
        r->breakaway_distal_gain_rad = std::max(r->breakaway_distal_gain_rad, state[i].distal_rad[f] - distal_at_break[f]);
      }
    }
  }
}

// The shape every silhouette is compared with: frame 0's.
struct RestShape {
  std::vector<cv::Point> contour;       // outer boundary of silhouette 0, pixel chain
  geometry::PixelDistanceMap distance;  // distance map of `contour`'s pixels, image size
};

// Reads silhouette 0 and sets the rest width; throws when the object is not in the first frame.
RestShape ReadRestShape(const DatasetPaths& paths, cv::Size image_size, TruthReport* r) {
  const cv::Mat rest = ReadMask(paths.Silhouette(0), image_size);
  std::vector<cv::Point> contour = geometry::LargestContourChain(rest);
  geometry::PixelDistanceMap distance(contour, rest.size());
  const cv::Rect box = cv::boundingRect(rest);
  r->rest_width_px = std::min(box.width, box.height);
  if (r->rest_width_px <= 0) throw InputError(paths.Silhouette(0).string() + ": the object is not in the first frame");
  return {std::move(contour), std::move(distance)};
}

// What the image checks gather over the sampled frames before it becomes figures of the report.
struct ImageTally {
  double object_hue = -1;                // median hue under frame 0's mask, deg; −1 until measured
  long agree = 0;                        // mask pixels whose frame colour is the object's or grid ink
  long total = 0;                        // mask pixels seen
  std::vector<double> marker_distances;  // px, one per visible on-outline marker-frame
  bool squeezed = false;                 // the silhouette has deformed by over 5 % of the rest width
};

// Shape change: the silhouette's contour against the rest contour, rigid motion taken out; and the
// share of the silhouette the fingers hide from the mask.
void MeasureDeformationAndOcclusion(int i, const cv::Mat& silhouette, const cv::Mat& mask, const RestShape& rest,
                                    bool hand_open, ImageTally* tally, TruthReport* r) {
  const double deformation = RigidlyAlignedHausdorff(geometry::LargestContourChain(silhouette), rest.contour, rest.distance);
  r->max_deformation_px = std::max(r->max_deformation_px, deformation);
  if (deformation > 0.05 * r->rest_width_px) tally->squeezed = true;
  if (tally->squeezed && hand_open) r->final_deformation_frac = deformation / r->rest_width_px;
  const double sil_pixels = cv::countNonZero(silhouette);
  const double hidden = sil_pixels - cv::countNonZero(mask & silhouette);
  if (sil_pixels > 0 && hidden / sil_pixels > r->max_occlusion_frac) {
    r->max_occlusion_frac = hidden / sil_pixels;
    r->max_occlusion_frame = i;
  }
}

// Colour: hue of the frame under the mask against the object's hue (median of frame 0).
void TallyMaskColour(const cv::Mat& frame, const cv::Mat& mask, bool has_grid, ImageTally* tally) {
  cv::Mat hsv;
  cv::cvtColor(frame, hsv, cv::COLOR_BGR2HSV_FULL);
  if (tally->object_hue < 0) {
    std::vector<double> hues;
    for (int y = 0; y < mask.rows; ++y)
      for (int x = 0; x < mask.cols; ++x)
        if (mask.at<unsigned char>(y, x) && hsv.at<cv::Vec3b>(y, x)[1] > 60) hues.push_back(hsv.at<cv::Vec3b>(y, x)[0] * 360.0 / 256);
    tally->object_hue = Percentile(hues, 0.5);
  }
  for (int y = 0; y < mask.rows; ++y) {
    for (int x = 0; x < mask.cols; ++x) {
      if (!mask.at<unsigned char>(y, x)) continue;
      const cv::Vec3b p = hsv.at<cv::Vec3b>(y, x);
      const bool grid_ink = has_grid && p[2] < 70;
      const bool object_colour = p[1] > 40 && HueDistance(p[0] * 360.0 / 256, tally->object_hue) <= kHueTolerance_deg;
      tally->agree += (grid_ink || object_colour) ? 1 : 0;
      ++tally->total;
    }
  }
}

// Markers: distance of each one on the outline to the nearest boundary pixel centre of the mask;
// visible markers that left the outline are only counted.
void MeasureMarkers(const cv::Mat& mask, const std::vector<LabeledPoint>& markers, ImageTally* tally,
                    TruthReport* r) {
  cv::Mat eroded;
  cv::erode(mask, eroded, cv::Mat());
  std::vector<cv::Point> boundary;
  cv::findNonZero(mask & ~eroded, boundary);
  for (const LabeledPoint& m : markers) {
    if (!m.visible || boundary.empty()) continue;
    ++r->visible_marker_samples;
    if (!m.on_outline) continue;
    double best = std::numeric_limits<double>::infinity();
    for (const cv::Point& b : boundary) best = std::min(best, std::hypot(m.p.x - b.x, m.p.y - b.y));
    tally->marker_distances.push_back(best);
  }
}

// Images: deformation and occlusion from the silhouettes, colour and markers from frame and mask, on
// every `stride`-th frame.
void CheckImages(const DatasetPaths& paths, const DatasetInfo& info, int stride, const std::vector<StateSample>& state,
                 const std::vector<std::vector<LabeledPoint>>& markers, TruthReport* r) {
  const cv::Size image_size(info.width, info.height);
  const RestShape rest = ReadRestShape(paths, image_size, r);
  ImageTally tally;
  for (int i = 0; i < r->frames; i += stride) {
    const cv::Mat silhouette = ReadMask(paths.Silhouette(i), image_size);
    const cv::Mat mask = ReadMask(paths.Mask(i), image_size);
    MeasureDeformationAndOcclusion(i, silhouette, mask, rest, HandOpen(state[i]), &tally, r);
    const cv::Mat frame = ReadImageOfSize(paths.Frame(i), cv::IMREAD_COLOR, image_size);
    TallyMaskColour(frame, mask, info.has_grid, &tally);
    MeasureMarkers(mask, markers[i], &tally, r);
  }
  r->max_deformation_frac = r->max_deformation_px / r->rest_width_px;
  r->mask_color_agreement = tally.total ? double(tally.agree) / tally.total : 0;
  r->markers = markers.empty() ? 0 : static_cast<int>(markers[0].size());
  const std::vector<double>& distances = tally.marker_distances;
  r->on_outline_marker_samples = static_cast<int>(distances.size());
  if (!distances.empty()) {
    r->marker_boundary_mean_px = std::accumulate(distances.begin(), distances.end(), 0.0) / distances.size();
    r->marker_boundary_p95_px = Percentile(distances, 0.95);
    r->marker_boundary_max_px = Percentile(distances, 1.0);
  }
}

}  // namespace

TruthReport CheckTruth(const fs::path& root, int stride) {
  const DatasetPaths paths{root};
  const DatasetInfo info = ReadInfo(paths.Info());
  RequireTruth(info, root, "check");
  const std::vector<SensorSample> sensors = ReadSensors(paths.Sensors(), info.frame_count);
  const std::vector<StateSample> state = ReadState(paths.State(), info.frame_count);
  const auto markers = ReadLabeledPoints(paths.Markers(), info.frame_count);
  TruthReport r;
  r.frames = info.frame_count;
  stride = std::max(1, stride);

  const double noise = std::max(1.0, info.calibration.strain_noise_counts);
  for (int f = 0; f < 3; ++f) CheckFingerStrain(f, noise, sensors, state, &r);
  CheckEncoders(info, sensors, state, &r);
  CheckImages(paths, info, stride, state, markers, &r);
  MeasureSqueezes(paths, cv::Size(info.width, info.height), state, &r);
  return r;
}

std::string TruthReport::ToJson() const {
  nlohmann::json j = {
      {"frames", frames},
      {"rest_width_px", rest_width_px},
      {"max_deformation_px", max_deformation_px},
      {"max_deformation_frac", max_deformation_frac},
      {"final_deformation_frac", final_deformation_frac},
      {"max_occlusion_frac", max_occlusion_frac},
      {"max_occlusion_frame", max_occlusion_frame},
      {"strain_force_correlation", strain_force_correlation},
      {"coupled_strain_force_correlation", coupled_strain_force_correlation},
      {"coupled_contact_frames", coupled_contact_frames},
      {"strain_reversals", strain_reversals},
      {"contact_frames", contact_frames},
      {"loading_correlation_min", loading_correlation_min},
      {"loadings", loadings},
      {"encoder_max_error_counts", encoder_max_error_counts},
      {"breakaway_frames", breakaway_frames},
      {"breakaway_proximal_drift_rad", breakaway_proximal_drift_rad},
      {"breakaway_distal_gain_rad", breakaway_distal_gain_rad},
      {"mask_color_agreement", mask_color_agreement},
      {"markers", markers},
      {"visible_marker_samples", visible_marker_samples},
      {"on_outline_marker_samples", on_outline_marker_samples},
      {"marker_boundary_mean_px", marker_boundary_mean_px},
      {"marker_boundary_p95_px", marker_boundary_p95_px},
      {"marker_boundary_max_px", marker_boundary_max_px},
      {"grasp_contacts_measured", grasp_contacts_measured},
  };
  // Without contact columns the squeeze figures are null, not zeros that read as measured.
  const auto measured = [&](const auto& value) { return grasp_contacts_measured ? nlohmann::json(value) : nlohmann::json(); };
  j["squeeze_closings"] = measured(squeeze_closings);
  j["squeeze_centroid_inside_closings"] = measured(squeeze_centroid_inside);
  j["squeeze_centroid_inside_every_closing"] = measured(squeeze_closings > 0 && squeeze_centroid_inside == squeeze_closings);
  j["squeeze_first_outside_frame"] = measured(squeeze_first_outside_frame);
  j["squeeze_max_gap_deg"] = measured(squeeze_max_gap_deg);
  j["squeeze_max_gap_frame"] = measured(squeeze_max_gap_frame);
  j["palm_force_max_N"] = measured(palm_force_max_N);
  return j.dump(2) + "\n";
}

namespace {

// One finger's Spearman per column; "n/a" where it was not measured (fewer than 3 frames, or a
// closing of under 5) or is undefined (a constant series).
std::string Correlations(const std::array<double, 3>& rho) {
  std::string text;
  for (double r : rho) {
    char cell[16] = "n/a";
    if (std::isfinite(r)) std::snprintf(cell, sizeof cell, "%.3f", r);
    text += (text.empty() ? "" : " ") + std::string(cell);
  }
  return text;
}

}  // namespace

std::string TruthReport::ToText() const {
  char b[2048];
  std::snprintf(b, sizeof b,
                "frames                      %d\n"
                "deformation (silhouette)    max %.1f px = %.1f%% of rest width %.0f px; after release %.1f%%\n"
                "occlusion by the fingers    max %.1f%% of object pixels (frame %d)\n"
                "strain vs tip force         Spearman %s over %d %d %d closing contact frames; reversals %d %d %d\n"
                "  before breakaway          Spearman %s over %d %d %d contact frames\n"
                "  each closing to its peak  lowest Spearman %s over %d %d %d closings\n"
                "encoders (coupled frames)   max error %.1f counts\n"
                "TorqueSwitch                %d finger-frames broken away; proximal drift %.4f rad, distal gain %.3f rad\n"
                "mask vs frame colour        %.2f%% of mask pixels agree\n"
                "markers on mask boundary    %d markers; on the outline (%d of %d visible marker-frames): mean %.2f px, "
                "95%% %.2f px, max %.2f px\n",
                frames, max_deformation_px, 100 * max_deformation_frac, rest_width_px, 100 * final_deformation_frac,
                100 * max_occlusion_frac, max_occlusion_frame, Correlations(strain_force_correlation).c_str(),
                contact_frames[0], contact_frames[1], contact_frames[2], strain_reversals[0], strain_reversals[1],
                strain_reversals[2], Correlations(coupled_strain_force_correlation).c_str(), coupled_contact_frames[0],
                coupled_contact_frames[1], coupled_contact_frames[2], Correlations(loading_correlation_min).c_str(),
                loadings[0], loadings[1], loadings[2], encoder_max_error_counts,
                breakaway_frames,
                breakaway_proximal_drift_rad, breakaway_distal_gain_rad, 100 * mask_color_agreement, markers,
                on_outline_marker_samples, visible_marker_samples, marker_boundary_mean_px, marker_boundary_p95_px, marker_boundary_max_px);
  return b + SqueezeLine(*this);
}

}  // namespace softbench::dataset
