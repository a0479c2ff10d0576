// Speed of the vision pipeline (issue 3 targets), on one core (OpenCV's thread pool is set to 1):
//  - NG fit per frame vs Chan-Vese fit per frame on the same pre-segmented frames (>= 5x);
//  - the whole per-frame pipeline (motion test, threshold, median, Sobel, NG) at 160x120 and 640x480
//    (>= 1000 and >= 200 frames/s);
//  - NG's own cost vs threshold + median + Sobel on the same frame (NG <= segmentation);
//  - the first-frame colour GNG at 130x75 (a 260x150 frame downsampled 50%; < 50 ms).
// Frames are synthetic squeezed ellipses (tests/vision/synthetic_images.h), alternating between two
// squeeze levels so that every frame has motion and is refitted.
#include <benchmark/benchmark.h>

#include <opencv2/core/utility.hpp>

#include "tests/vision/synthetic_images.h"
#include "vision/chan_vese.h"
#include "vision/color_segmentation.h"
#include "vision/contour_tracker.h"
#include "vision/neural_gas.h"

namespace softbench::vision {
namespace {

const int kOneThread = [] {
  cv::setNumThreads(1);
  return 1;
}();

// A scene scaled to the frame size: the object spans about half the frame height.
testing::EllipseScene SceneAt(int width, int height, double squeeze) {
  testing::EllipseScene s;
  s.size = {width, height};
  s.centre = {width / 2.0, height / 2.0};
  s.a = height * 0.25;
  s.b = height * 0.22;
  return testing::Squeezed(s, squeeze);
}

struct Frames {
  cv::Mat a, b;  // two squeeze levels 2% apart
};
const Frames& FramesAt(int width, int height) {
  static std::map<std::pair<int, int>, Frames> cache;
  auto it = cache.find({width, height});
  if (it == cache.end()) {
    Frames f{testing::RenderFrame(SceneAt(width, height, 0.10)), testing::RenderFrame(SceneAt(width, height, 0.12))};
    it = cache.emplace(std::make_pair(width, height), f).first;
  }
  return it->second;
}

// Whole per-frame pipeline: motion test, threshold, median, Sobel, NG (or Chan-Vese).
void TrackerNext(benchmark::State& state, TrackMethod method) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const Frames& f = FramesAt(w, h);
  ContourTrackerParams p;
  p.method = method;
  // Frame a is the first frame: the drift correction would skip the NG fit on every other frame, and
  // this measures the fit.
  p.realign_px = 0;
  ContourTracker t(p);
  t.Start(f.a);  // not timed (Chan-Vese from the border is slow)
  bool flip = false;
  for (auto _ : state) {
    benchmark::DoNotOptimize(t.Next(flip ? f.a : f.b));
    flip = !flip;
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["nodes"] = t.node_count();
  const TrackerTimes& tt = t.times();
  const double moved = static_cast<double>(std::max<long>(1, tt.fitted - 1));
  state.counters["fit_us"] = 1e6 * tt.fit_s / moved;
  state.counters["seg_us"] =
      1e6 * (tt.segmentation.threshold_s + tt.segmentation.median_s + tt.segmentation.edges_s) / moved;
}
void BM_PipelineNeuralGas(benchmark::State& s) { TrackerNext(s, TrackMethod::kNeuralGas); }
void BM_PipelineChanVese(benchmark::State& s) { TrackerNext(s, TrackMethod::kChanVese); }
BENCHMARK(BM_PipelineNeuralGas)->Args({160, 120})->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_PipelineChanVese)->Args({160, 120})->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond);

// Segmentation alone (threshold + median + merge + contour points) of one whole frame; range(2) = 1
// uses the paper's Sobel edge pixels instead of the boundary trace.
void BM_Segmentation(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const Frames& f = FramesAt(w, h);
  ColorSegmentationParams p;
  if (state.range(2) == 1) p.contour_points = ContourPoints::kSobel;
  const ObjectColorModel m = LearnObjectColor(f.a, p);
  ColorSegmenter seg(m.color, p);
  FrameSegmentation out;
  bool flip = false;
  for (auto _ : state) {
    seg.Segment(flip ? f.a : f.b, &out);
    benchmark::DoNotOptimize(out.contour_points.data());
    flip = !flip;
  }
  state.counters["inputs"] = static_cast<double>(out.contour_points.rows());
}
BENCHMARK(BM_Segmentation)
    ->Args({160, 120, 0})->Args({320, 240, 0})->Args({640, 480, 0})
    ->Args({160, 120, 1})->Args({320, 240, 1})->Args({640, 480, 1})
    ->Unit(benchmark::kMicrosecond);

// The fit stages alone on the same two pre-segmented frames: NG from the previous nodes, Chan-Vese
// from the previous level set.
struct Segmented {
  FrameSegmentation a, b;
  PointMatrix nodes;
};
const Segmented& SegmentedAt(int w, int h) {
  static std::map<std::pair<int, int>, Segmented> cache;
  auto it = cache.find({w, h});
  if (it == cache.end()) {
    const Frames& f = FramesAt(w, h);
    ContourTracker t({});
    t.Start(f.a);
    Segmented s;
    t.Next(f.b);
    s.b = t.segmentation();
    t.Next(f.a);
    s.a = t.segmentation();
    s.nodes.resize(t.node_count(), 2);
    const auto tf = t.Next(f.b);
    for (int i = 0; i < t.node_count(); ++i) s.nodes(i, 0) = tf.nodes[i].x, s.nodes(i, 1) = tf.nodes[i].y;
    it = cache.emplace(std::make_pair(w, h), std::move(s)).first;
  }
  return it->second;
}

void BM_FitNeuralGas(benchmark::State& state) {
  const Segmented& s = SegmentedAt(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  NeuralGas ng(s.nodes, {});
  bool flip = false;
  uint64_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(ng.Fit(flip ? s.a.contour_points : s.b.contour_points, ++k));
    flip = !flip;
  }
  state.counters["nodes"] = static_cast<double>(s.nodes.rows());
  state.counters["inputs"] = static_cast<double>(s.a.contour_points.rows());
}
void BM_FitChanVese(benchmark::State& state) {
  const Segmented& s = SegmentedAt(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  ChanVeseSegmenter cv(ChanVeseParams{});
  cv.Segment(s.a.filtered);  // from the border: slow, not timed
  for (int k = 0; k < 10 && !cv.converged(); ++k) cv.Segment(s.a.filtered);
  bool flip = false;
  long iterations = 0;
  for (auto _ : state) {
    iterations += cv.Segment(flip ? s.a.filtered : s.b.filtered);
    flip = !flip;
  }
  state.counters["cv_iterations"] = static_cast<double>(iterations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FitNeuralGas)->Args({160, 120})->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_FitChanVese)->Args({160, 120})->Args({320, 240})->Args({640, 480})->Unit(benchmark::kMicrosecond);

// First-frame colour GNG (Table I step 1) on a 260x150 frame: 130x75 after the 50% downsampling.
void BM_FirstFrameColorGng(benchmark::State& state) {
  const cv::Mat frame = testing::RenderFrame(SceneAt(260, 150, 0.0));
  for (auto _ : state) benchmark::DoNotOptimize(LearnObjectColor(frame, {}).color);
}
BENCHMARK(BM_FirstFrameColorGng)->Unit(benchmark::kMillisecond);

// The whole first frame (colour GNG, segmentation, contour GNG, first NG) at 320x240.
void BM_FirstFrameStart(benchmark::State& state) {
  const Frames& f = FramesAt(320, 240);
  for (auto _ : state) {
    ContourTracker t({});
    benchmark::DoNotOptimize(t.Start(f.a));
  }
}
BENCHMARK(BM_FirstFrameStart)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace softbench::vision
