#include "vision/color_segmentation.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numeric>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "geometry/mask_boundary.h"
#include "vision/polygon.h"

namespace softbench::vision {
namespace {

using Clock = std::chrono::steady_clock;
// Arc-length step of the boundary contour points, px.
constexpr double kBoundaryStepPx = 0.5;
double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

void CheckFrame(const cv::Mat& bgr, const char* what) {
  if (bgr.empty() || bgr.type() != CV_8UC3) {
    throw InputError(std::string(what) + ": expected a non-empty 8-bit 3-channel colour image, got " +
                     std::to_string(bgr.cols) + "x" + std::to_string(bgr.rows) + " of type " +
                     std::to_string(bgr.type()));
  }
}

// Best two-class split of 1-D values (least within-class sum of squares; Otsu 1979 on the values).
// Returns the threshold t: class "high" is values > t. Values must hold at least two distinct numbers
// for a meaningful split; otherwise everything is "low".
struct Split {
  double threshold = 0;
  double mean_low = 0, mean_high = 0;
  bool valid = false;
};
Split TwoMeans(const std::vector<double>& values) {
  std::vector<double> v = values;
  std::sort(v.begin(), v.end());
  const int n = static_cast<int>(v.size());
  Split best;
  double best_cost = 1e300;
  std::vector<double> prefix(n + 1, 0), prefix2(n + 1, 0);
  for (int i = 0; i < n; ++i) {
    prefix[i + 1] = prefix[i] + v[i];
    prefix2[i + 1] = prefix2[i] + v[i] * v[i];
  }
  for (int k = 1; k < n; ++k) {  // low = v[0..k), high = v[k..n)
    if (v[k] == v[k - 1]) continue;
    const double sl = prefix[k], sh = prefix[n] - prefix[k];
    const double cost = (prefix2[k] - sl * sl / k) + (prefix2[n] - prefix2[k] - sh * sh / (n - k));
    if (cost < best_cost) {
      best_cost = cost;
      best.threshold = 0.5 * (v[k - 1] + v[k]);
      best.mean_low = sl / k;
      best.mean_high = sh / (n - k);
      best.valid = true;
    }
  }
  return best;
}

// The region of interest of the first frame (the whole frame when none is set). Throws InputError
// when it is not inside the frame.
cv::Rect FirstFrameRoi(const cv::Mat& bgr, const ColorSegmentationParams& params) {
  cv::Rect roi = params.roi.area() > 0 ? params.roi : cv::Rect(0, 0, bgr.cols, bgr.rows);
  if ((roi & cv::Rect(0, 0, bgr.cols, bgr.rows)) != roi) {
    std::ostringstream m;
    m << "region of interest " << roi.x << "," << roi.y << " " << roi.width << "x" << roi.height
      << " is not inside the " << bgr.cols << "x" << bgr.rows << " frame";
    throw InputError(m.str());
  }
  return roi;
}

// Feature vectors [H, S, V, X, Y] of every pixel of `hsv`, row by row: hue as an angle scaled by S,
// colour weighted by cw to dominate, position by pw.
PointMatrix ColorFeatures(const cv::Mat& hsv, float cw, float pw) {
  const int w = hsv.cols, h = hsv.rows, n = w * h;
  PointMatrix samples(n, 5);
  float cos_lut[256], sin_lut[256];
  for (int i = 0; i < 256; ++i) {
    cos_lut[i] = static_cast<float>(std::cos(2 * M_PI * i / 256.0));
    sin_lut[i] = static_cast<float>(std::sin(2 * M_PI * i / 256.0));
  }
  for (int y = 0, i = 0; y < h; ++y) {
    const cv::Vec3b* row = hsv.ptr<cv::Vec3b>(y);
    for (int x = 0; x < w; ++x, ++i) {
      const float s = row[x][1] / 255.0f;
      float* f = samples.row(i).data();
      f[0] = cw * s * cos_lut[row[x][0]];
      f[1] = cw * s * sin_lut[row[x][0]];
      f[2] = cw * row[x][2] / 255.0f;
      f[3] = pw * (x + 0.5f) / w;
      f[4] = pw * (y + 0.5f) / h;
    }
  }
  return samples;
}

// Each node's HSV colour and (pw > 0) frame position, back from its feature vector.
void DescribeNodes(const PointMatrix& nodes, float cw, float pw, const cv::Rect& roi, ObjectColorModel* model) {
  const int r = static_cast<int>(nodes.rows());
  model->node_colors.resize(r);
  model->node_positions.resize(r);
  for (int j = 0; j < r; ++j) {
    const float* m = nodes.row(j).data();
    HsvColor c;
    c.s = std::min(1.0, static_cast<double>(std::hypot(m[0], m[1]) / cw));
    c.v = std::clamp(m[2] / cw, 0.0f, 1.0f);
    const double a = std::atan2(m[1], m[0]) / (2 * M_PI);
    c.h = a < 0 ? a + 1 : a;
    if (c.h >= 1) c.h = 0;
    model->node_colors[j] = c;
    if (pw > 0) {
      model->node_positions[j] = cv::Point2f(roi.x + m[3] / pw * roi.width - 0.5f,
                                             roi.y + m[4] / pw * roi.height - 0.5f);
    }
  }
}

// Pixels won by each node (the weight of each colour cluster).
std::vector<int> NodePixels(const PointMatrix& samples, const PointMatrix& nodes) {
  const int n = static_cast<int>(samples.rows());
  const int r = static_cast<int>(nodes.rows());
  std::vector<int> pixels(r, 0);
  for (int i = 0; i < n; ++i) {
    const float* x = samples.row(i).data();
    int best = 0;
    float best_d = 1e30f;
    for (int j = 0; j < r; ++j) {
      const float* m = nodes.row(j).data();
      float d = 0;
      for (int k = 0; k < 5; ++k) d += (x[k] - m[k]) * (x[k] - m[k]);
      if (d < best_d) best_d = d, best = j;
    }
    ++pixels[best];
  }
  return pixels;
}

// Multi-colour scenes: of the saturated nodes (chroma above the threshold), the object is those of
// the dominant hue (by pixels won), refined four times round the group's mean hue.
void KeepDominantHue(const std::vector<double>& chroma, double threshold, double hue_group_width,
                     ObjectColorModel* model) {
  const int r = static_cast<int>(chroma.size());
  int seed = -1;
  for (int j = 0; j < r; ++j) {
    if (chroma[j] > threshold && (seed < 0 || model->node_pixels[j] > model->node_pixels[seed])) seed = j;
  }
  double hue = model->node_colors[seed].h;
  for (int iter = 0; iter < 4; ++iter) {
    std::vector<HsvColor> group;
    for (int j = 0; j < r; ++j) {
      model->is_object[j] = chroma[j] > threshold && HueDistance(model->node_colors[j].h, hue) <= hue_group_width;
      if (model->is_object[j]) group.push_back(model->node_colors[j]);
    }
    hue = MeanHsv(group).h;
  }
}

// Split the nodes into object C_f and background C_b. Background is darker or neutral: the object is
// the high-chroma class; if no class is saturated enough, fall back on the brighter class. Throws
// InputError when neither split separates the nodes.
void SplitObjectNodes(const ColorSegmentationParams& params, ObjectColorModel* model) {
  const int r = static_cast<int>(model->node_colors.size());
  std::vector<double> chroma(r), value(r);
  for (int j = 0; j < r; ++j) {
    chroma[j] = model->node_colors[j].s * model->node_colors[j].v;
    value[j] = model->node_colors[j].v;
  }
  model->is_object.assign(r, false);
  const Split cs = TwoMeans(chroma);
  if (cs.valid && cs.mean_high >= params.min_object_chroma && cs.mean_high - cs.mean_low >= params.min_split_gap) {
    model->rule = SplitRule::kChroma;
    KeepDominantHue(chroma, cs.threshold, params.hue_group_width, model);
    return;
  }
  const Split vs = TwoMeans(value);
  if (!vs.valid || vs.mean_high - vs.mean_low < params.min_split_gap) {
    std::ostringstream m;
    const auto [cmin, cmax] = std::minmax_element(chroma.begin(), chroma.end());
    const auto [vmin, vmax] = std::minmax_element(value.begin(), value.end());
    m.precision(3);
    m << "first frame: no object colour found: the " << r << " colour clusters span chroma (S*V) " << *cmin
      << ".." << *cmax << " and value " << *vmin << ".." << *vmax
      << "; expected a saturated or bright object on a darker or neutral background";
    throw InputError(m.str());
  }
  model->rule = SplitRule::kValue;
  for (int j = 0; j < r; ++j) model->is_object[j] = value[j] > vs.threshold;
}

// The segmenter's per-channel tables (bit 1: the tolerance box; bit 2: the shaded-face box) and
// whether the shaded-face box is in use.
struct ColorTables {
  const uchar* h;
  const uchar* s;
  const uchar* v;
  bool shade;
};

// Threshold at O_c within the tolerance (255 = object colour) inside roi; raw is 0 elsewhere. The
// frame's HSV is computed inside roi only.
void ThresholdAtColor(const cv::Mat& bgr, const cv::Rect& roi, const cv::Rect& full, const ColorTables& lut,
                      FrameSegmentation* out) {
  out->hsv.create(bgr.size(), CV_8UC3);
  out->raw.create(bgr.size(), CV_8UC1);
  if (roi != full) out->raw.setTo(0);
  if (roi.area() > 0) {
    cv::Mat hsv_view = out->hsv(roi);
    cv::cvtColor(bgr(roi), hsv_view, cv::COLOR_BGR2HSV_FULL);
  }
  for (int y = roi.y; y < roi.y + roi.height; ++y) {
    const cv::Vec3b* p = out->hsv.ptr<cv::Vec3b>(y);
    uchar* o = out->raw.ptr<uchar>(y);
    for (int x = roi.x; x < roi.x + roi.width; ++x) o[x] = (lut.h[p[x][0]] & lut.s[p[x][1]] & lut.v[p[x][2]]) ? 255 : 0;
  }
}

// After the closing of the raw mask (window win; `closed` is of the window's size): only pixels of
// the object's hue and saturation floor (rendered grid lines darken the object's colour and keep its
// hue and saturation) or black ones (darker than the shaded-face floor: ink) join; the neutral table
// between the top face and a separate strip of dark side face does not.
void UncloseNonObjectPixels(const FrameSegmentation& seg, const cv::Rect& win, const ColorTables& lut,
                            double shade_min_value, cv::Mat* closed) {
  const int black = static_cast<int>(std::lround(shade_min_value * 255));
  for (int y = win.y; y < win.y + win.height; ++y) {
    const cv::Vec3b* p = seg.hsv.ptr<cv::Vec3b>(y);
    const uchar* r = seg.raw.ptr<uchar>(y);
    uchar* c = closed->ptr<uchar>(y - win.y);
    for (int x = win.x; x < win.x + win.width; ++x)
      if (c[x - win.x] && !r[x] && p[x][2] >= black && !(lut.h[p[x][0]] & lut.s[p[x][1]] & 2)) c[x - win.x] = 0;
  }
}

// Median filter against isolated patches (within the window: the rest is background anyway). For
// gridded objects a closing first bridges the black grid lines, before the median would erase the
// thin slivers of object colour between the outermost lines and the rim.
void FilterMask(const cv::Mat& bgr, const cv::Rect& win, const cv::Rect& full, const ColorSegmentationParams& params,
                const ColorTables& lut, FrameSegmentation* out) {
  out->filtered.create(bgr.size(), CV_8UC1);
  if (win != full) out->filtered.setTo(0);
  cv::Mat filtered_view = out->filtered(win);
  cv::Mat median_input = out->raw(win);
  cv::Mat closed;
  if (params.close_ksize > 1) {
    cv::morphologyEx(median_input, closed, cv::MORPH_CLOSE,
                     cv::getStructuringElement(cv::MORPH_ELLIPSE, {params.close_ksize, params.close_ksize}));
    if (lut.shade) UncloseNonObjectPixels(*out, win, lut, params.shade_min_value, &closed);
    median_input = closed;
  }
  if (params.median_ksize > 1) {
    cv::medianBlur(median_input, filtered_view, params.median_ksize);
    // A k x k median rounds a right-angled corner off (the corner pixel and its two neighbours along
    // the edges have fewer than half their window inside): a 5 x 5 median cuts a box's corner by
    // 1.4 px. Thresholded pixels touching the filtered mask come back, restore_px rings of them; a
    // patch that the median removed and that lies farther from the object stays removed.
    cv::Mat grown;
    for (int i = 0; i < params.restore_px; ++i) {
      cv::dilate(filtered_view, grown, cv::Mat());
      cv::bitwise_and(grown, median_input, grown);
      cv::bitwise_or(filtered_view, grown, filtered_view);
    }
  } else {
    median_input.copyTo(filtered_view);
  }
}

// Merge the object's areas into out->mask: the largest external region of the filtered window and
// every sizeable one, each with its holes filled (or the filtered window as is, without
// merge_regions). Returns the indices into *contours of the object's parts, largest first (empty
// without merge_regions).
std::vector<int> MergeRegions(const cv::Mat& bgr, const cv::Rect& win, const ColorSegmentationParams& params,
                              FrameSegmentation* out, std::vector<std::vector<cv::Point>>* contours) {
  cv::Mat src = out->filtered(win);
  out->mask.create(bgr.size(), CV_8UC1);
  out->mask.setTo(0);
  std::vector<int> parts;
  if (!params.merge_regions) {
    cv::Mat mask_view = out->mask(win);
    src.copyTo(mask_view);
    out->regions = 1;
    return parts;
  }
  cv::findContours(src, *contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, win.tl());
  // The largest region by geometry's one rule (RegionSize: area + chain points, which counts thin
  // regions too; here of the simplified chain, as traced).
  const std::vector<int> by_size = geometry::LargestFirst(*contours);
  const int best = by_size.empty() ? -1 : by_size.front();
  const double best_area = best >= 0 ? geometry::RegionSize((*contours)[best]) : -1;
  // Keep every sizeable region, each with its holes filled: a finger lying across the object splits
  // what the camera sees into parts, all of them object, each with its own boundary.
  for (int i = 0; i < static_cast<int>(contours->size()); ++i) {
    // Smaller regions (>= min_area_px: e.g. a strip of a shaded side face cut off by a finger)
    // are object in the mask but give no contour part (too small to hold nodes).
    if (i == best || geometry::RegionSize((*contours)[i]) >= params.min_area_px)
      cv::drawContours(out->mask, *contours, i, cv::Scalar(255), cv::FILLED);
  }
  for (int i : by_size) {
    const double a = geometry::RegionSize((*contours)[i]);
    if (i == best || (a >= params.min_area_px && a >= kMinPartFraction * best_area)) parts.push_back(i);
  }
  out->regions = static_cast<int>(parts.size());
  return parts;
}

// The mask's bounding box, whether it reaches the search window's edge, and its area.
void MeasureObject(const cv::Rect& win, const cv::Rect& full, bool windowed, FrameSegmentation* out) {
  cv::Rect box = cv::boundingRect(out->mask(win));
  box.x += win.x;
  box.y += win.y;
  out->box = box;
  out->touches_window = windowed && box.area() > 0 &&
                        (box.x <= win.x + 1 || box.y <= win.y + 1 || box.br().x >= win.br().x - 1 ||
                         box.br().y >= win.br().y - 1) &&
                        win != full;
  out->area_px = box.area() > 0 ? cv::countNonZero(out->mask(box)) : 0;
}

// Sobel edges of the object mask, inside its bounding box (plus a margin for the kernel), into
// out->edges; every edge pixel is a contour point (row by row).
void SobelContourPoints(const cv::Rect& box, const cv::Rect& full, FrameSegmentation* out) {
  const cv::Rect region = cv::Rect(box.x - 2, box.y - 2, box.width + 4, box.height + 4) & full;
  cv::Mat gx, gy;
  cv::Sobel(out->mask(region), gx, CV_16S, 1, 0, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Sobel(out->mask(region), gy, CV_16S, 0, 1, 3, 1, 0, cv::BORDER_REPLICATE);
  cv::Mat edges = out->edges(region);
  int edge_count = 0;
  for (int y = 0; y < region.height; ++y) {
    const short* a = gx.ptr<short>(y);
    const short* b = gy.ptr<short>(y);
    uchar* e = edges.ptr<uchar>(y);
    for (int x = 0; x < region.width; ++x) {
      if (a[x] != 0 || b[x] != 0) {
        e[x] = 255;
        ++edge_count;
      }
    }
  }
  out->contour_points.resize(edge_count, 2);
  int k = 0;
  for (int y = 0; y < region.height; ++y) {
    const uchar* e = edges.ptr<uchar>(y);
    for (int x = 0; x < region.width; ++x) {
      if (!e[x]) continue;
      out->contour_points(k, 0) = static_cast<float>(region.x + x);
      out->contour_points(k, 1) = static_cast<float>(region.y + y);
      ++k;
    }
  }
}

// One traced boundary chain resampled every kBoundaryStepPx of arc length and moved half a pixel
// outwards (from the boundary pixels' centres onto the edge between object and background pixels),
// appended to *points.
void AppendBoundaryChain(const std::vector<cv::Point>& chain, std::vector<cv::Point2f>* points) {
  Polygon poly;
  for (const cv::Point& p : chain) poly.emplace_back(p.x, p.y);
  const Polygon dense = Densify(poly, kBoundaryStepPx);
  double area2 = 0;
  for (size_t i = 0; i < poly.size(); ++i) {
    const cv::Point2d& a = poly[i];
    const cv::Point2d& b = poly[(i + 1) % poly.size()];
    area2 += a.x * b.y - b.x * a.y;
  }
  const double sign = area2 >= 0 ? 1.0 : -1.0;
  const int n = static_cast<int>(dense.size());
  for (int i = 0; i < n; ++i) {
    const cv::Point2d t = dense[(i + 2) % n] - dense[(i + n - 2) % n];
    const double len = std::hypot(t.x, t.y);
    cv::Point2d q = dense[i];
    if (len > 0 && n > 4) q += (0.5 * sign / len) * cv::Point2d(t.y, -t.x);
    points->emplace_back(static_cast<float>(q.x), static_cast<float>(q.y));
  }
}

// The object's boundary as contour points of uniform density whatever the edge's direction, one
// chain per part (a finger across the object splits it); the parts are traced inside box when
// merging gave none.
void BoundaryContourPoints(const cv::Rect& box, std::vector<int> parts,
                           std::vector<std::vector<cv::Point>>* contours, FrameSegmentation* out) {
  if (parts.empty()) {
    cv::Mat view = out->mask(box);
    cv::findContours(view, *contours, cv::RETR_EXTERNAL, cv::CHAIN_APPROX_SIMPLE, box.tl());
    parts = geometry::LargestFirst(*contours);
  }
  std::vector<cv::Point2f> points;
  for (int part : parts) {
    out->part_starts.push_back(static_cast<int>(points.size()));
    AppendBoundaryChain((*contours)[part], &points);
  }
  out->contour_points.resize(static_cast<int>(points.size()), 2);
  for (int i = 0; i < static_cast<int>(points.size()); ++i) {
    out->contour_points(i, 0) = points[i].x;
    out->contour_points(i, 1) = points[i].y;
  }
}

// Grid points: black within tolerance, inside the object (box), away from its edge.
void DetectGridPoints(const cv::Rect& box, const ColorSegmentationParams& params, FrameSegmentation* out) {
  cv::Mat inner;
  if (params.grid_margin_px > 0) {
    const int k = 2 * params.grid_margin_px + 1;
    cv::erode(out->mask(box), inner, cv::getStructuringElement(cv::MORPH_ELLIPSE, {k, k}), {-1, -1}, 1,
              cv::BORDER_CONSTANT, cv::Scalar(0));
  } else {
    inner = out->mask(box);
  }
  // Ink is dark against the paper around it. A grey-level closing fills lines thinner than its
  // window with the paper's value but keeps steps, so a face turned away from the light (dark,
  // but no darker than itself) is not taken for printed lines, nor is its edge with a lit face,
  // while the lines printed on it are (a black top-hat).
  cv::Mat value, object_value, paper;
  cv::extractChannel(out->hsv(box), value, 2);
  value.copyTo(object_value, out->mask(box));
  const int w = 2 * params.grid_window_px + 1;
  cv::morphologyEx(object_value, paper, cv::MORPH_CLOSE, cv::getStructuringElement(cv::MORPH_RECT, {w, w}));
  std::vector<cv::Point> pts;
  for (int y = 0; y < box.height; ++y) {
    const uchar* m = inner.ptr<uchar>(y);
    const uchar* v = value.ptr<uchar>(y);
    const uchar* bright = paper.ptr<uchar>(y);
    for (int x = 0; x < box.width; ++x)
      if (m[x] && v[x] <= params.grid_value_ratio * bright[x]) pts.emplace_back(box.x + x, box.y + y);
  }
  out->grid_points.resize(static_cast<int>(pts.size()), 2);
  for (int i = 0; i < static_cast<int>(pts.size()); ++i) {
    out->grid_points(i, 0) = static_cast<float>(pts[i].x);
    out->grid_points(i, 1) = static_cast<float>(pts[i].y);
  }
}

}  // namespace

GrowingNeuralGasParams ColorSegmentationParams::DefaultColorGng() {
  GrowingNeuralGasParams p;
  p.max_nodes = 30;
  p.lambda = 60;
  p.epsilon_b = 0.1;
  p.epsilon_n = 0.005;
  p.max_edge_age = 60;
  p.alpha = 0.5;
  p.beta = 0.001;
  p.settle_steps = 1000;
  p.seed = 1;
  return p;
}

void ColorSegmentationParams::Validate() const {
  std::ostringstream p;
  if (roi.width < 0 || roi.height < 0)
    p << "\n  roi = " << roi.width << "x" << roi.height << ", expected a non-negative size";
  if (!(downsample > 0 && downsample <= 1)) p << "\n  downsample = " << downsample << ", expected in (0, 1]";
  if (!(color_weight > 0)) p << "\n  color_weight = " << color_weight << ", expected > 0";
  if (!(position_weight >= 0)) p << "\n  position_weight = " << position_weight << ", expected >= 0";
  if (!(min_object_chroma > 0 && min_object_chroma < 1))
    p << "\n  min_object_chroma = " << min_object_chroma << ", expected in (0, 1)";
  if (!(shade_min_value >= 0 && shade_min_value < 1))
    p << "\n  shade_min_value = " << shade_min_value << ", expected in [0, 1)";
  if (!(shade_saturation_tolerance >= 0 && shade_saturation_tolerance <= 1))
    p << "\n  shade_saturation_tolerance = " << shade_saturation_tolerance << ", expected in [0, 1]";
  if (!(min_split_gap > 0 && min_split_gap < 1))
    p << "\n  min_split_gap = " << min_split_gap << ", expected in (0, 1)";
  if (!(hue_group_width > 0 && hue_group_width <= 0.5))
    p << "\n  hue_group_width = " << hue_group_width << ", expected in (0, 0.5]";
  if (median_ksize < 1 || median_ksize % 2 == 0)
    p << "\n  median_ksize = " << median_ksize << ", expected an odd number >= 1";
  if (restore_px < 0) p << "\n  restore_px = " << restore_px << ", expected >= 0";
  if (close_ksize < 0) p << "\n  close_ksize = " << close_ksize << ", expected >= 0";
  if (min_area_px < 1) p << "\n  min_area_px = " << min_area_px << ", expected >= 1";
  if (!(grid_value_ratio > 0 && grid_value_ratio < 1))
    p << "\n  grid_value_ratio = " << grid_value_ratio << ", expected in (0, 1)";
  if (grid_window_px < 1) p << "\n  grid_window_px = " << grid_window_px << ", expected >= 1";
  if (grid_margin_px < 0) p << "\n  grid_margin_px = " << grid_margin_px << ", expected >= 0";
  std::string problems = p.str();
  try {
    tolerance.Validate();
  } catch (const InputError& e) {
    problems += std::string("\n  ") + e.what();
  }
  try {
    gng.Validate();
  } catch (const InputError& e) {
    problems += std::string("\n  ") + e.what();
  }
  if (!problems.empty()) throw InputError("colour segmentation parameters:" + problems);
}

ObjectColorModel LearnObjectColor(const cv::Mat& bgr, const ColorSegmentationParams& params) {
  params.Validate();
  CheckFrame(bgr, "first frame");

  // Region of interest, downsampled 50% (Table I, step 1), in HSV.
  const cv::Rect roi = FirstFrameRoi(bgr, params);
  cv::Mat small;
  const cv::Size small_size(std::max(2, static_cast<int>(std::lround(roi.width * params.downsample))),
                            std::max(2, static_cast<int>(std::lround(roi.height * params.downsample))));
  cv::resize(bgr(roi), small, small_size, 0, 0, cv::INTER_AREA);
  cv::Mat hsv;
  BgrToHsv8(small, &hsv);
  const float cw = static_cast<float>(params.color_weight);
  const float pw = static_cast<float>(params.position_weight);
  const PointMatrix samples = ColorFeatures(hsv, cw, pw);

  // GNG colour clustering: the neural map M.
  const GrowingNeuralGasResult gng = TrainGrowingNeuralGas(samples, params.gng);
  ObjectColorModel model;
  model.gng_steps = gng.steps;
  DescribeNodes(gng.nodes, cw, pw, roi, &model);
  model.node_pixels = NodePixels(samples, gng.nodes);
  SplitObjectNodes(params, &model);

  // O_c: mean HSV of the object nodes (Table I: O_c = mean(H_k, S_k, V_k), k = 1..rf).
  std::vector<HsvColor> object_colors;
  for (size_t j = 0; j < model.is_object.size(); ++j)
    if (model.is_object[j]) object_colors.push_back(model.node_colors[j]);
  model.color = MeanHsv(object_colors);
  return model;
}

ColorSegmenter::ColorSegmenter(const HsvColor& color, const ColorSegmentationParams& params)
    : color_(color), params_(params) {
  params_.Validate();
  // Per-channel lookup tables of "within tolerance of O_c"; a neutral object ignores hue (noise).
  const bool use_hue = color_.s >= 0.1;
  // Bit 1: the tolerance box; bit 2: the shaded-face box (same hue, saturation floor, darker V).
  const double shade_s = color_.s - params_.shade_saturation_tolerance;
  const bool shade = use_hue && params_.shade_min_value > 0 && shade_s >= 0.4;
  shade_ = shade;
  for (int b = 0; b < 256; ++b) {
    const double h = b / 256.0, x = b / 255.0;
    const bool hue_ok = !use_hue || HueDistance(h, color_.h) <= params_.tolerance.h;
    lut_h_[b] = (hue_ok ? 1 : 0) | (hue_ok && shade ? 2 : 0);
    lut_s_[b] = (std::fabs(x - color_.s) <= params_.tolerance.s ? 1 : 0) | (shade && x >= shade_s ? 2 : 0);
    lut_v_[b] = (std::fabs(x - color_.v) <= params_.tolerance.v ? 1 : 0) |
                (shade && x >= params_.shade_min_value && x <= color_.v + params_.tolerance.v ? 2 : 0);
  }
}

void ColorSegmenter::Segment(const cv::Mat& bgr, FrameSegmentation* out, SegmentationTimes* times,
                             const cv::Rect* window) const {
  CheckFrame(bgr, "segmentation");
  const auto t0 = Clock::now();
  const ColorTables lut{lut_h_, lut_s_, lut_v_, shade_};

  // Threshold at O_c within the tolerance (1 = object colour), inside the ROI and search window.
  const cv::Rect full(0, 0, bgr.cols, bgr.rows);
  const cv::Rect win = window ? (*window & full) : full;
  cv::Rect roi = params_.roi.area() > 0 ? (params_.roi & full) : full;
  roi &= win;
  ThresholdAtColor(bgr, roi, full, lut, out);
  const auto t1 = Clock::now();
  FilterMask(bgr, win, full, params_, lut, out);
  const auto t2 = Clock::now();

  // Merge the object's areas: optional closing, then the largest external region with holes filled.
  std::vector<std::vector<cv::Point>> contours;
  const std::vector<int> parts = MergeRegions(bgr, win, params_, out, &contours);
  MeasureObject(win, full, window != nullptr, out);
  const cv::Rect box = out->box;

  // Contour points: Sobel edge pixels or the traced boundary.
  out->contour_points.resize(0, 2);
  out->part_starts.clear();
  out->edges.create(bgr.size(), CV_8UC1);
  out->edges.setTo(0);
  if (box.area() > 0 && params_.contour_points == ContourPoints::kSobel) {
    SobelContourPoints(box, full, out);
  } else if (box.area() > 0) {
    BoundaryContourPoints(box, parts, &contours, out);
  }
  if (out->part_starts.empty() && out->contour_points.rows() > 0) out->part_starts.push_back(0);
  out->part_starts.push_back(static_cast<int>(out->contour_points.rows()));

  out->grid_points.resize(0, 2);
  if (params_.detect_grid && box.area() > 0) DetectGridPoints(box, params_, out);
  out->found = out->area_px >= params_.min_area_px;
  const auto t3 = Clock::now();
  if (times) {
    times->threshold_s += Seconds(t0, t1);
    times->median_s += Seconds(t1, t2);
    times->edges_s += Seconds(t2, t3);
  }
}

}  // namespace softbench::vision
