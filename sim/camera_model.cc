#include "sim/camera_model.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "common/error.h"
#include "common/seeded_random.h"

namespace softbench::sim {
namespace {

// A standard normal deviate by the Box-Muller transform (std::normal_distribution is
// implementation-defined; this is the same on every standard library).
double Gaussian(SeededRandom& rng) {
  const double u1 = 1.0 - rng.Uniform01();  // in (0, 1]
  const double u2 = rng.Uniform01();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

uint8_t Saturate(double v) { return static_cast<uint8_t>(std::clamp(std::lround(v), 0L, 255L)); }

}  // namespace

bool CameraModelSpec::Ideal() const {
  return read_noise == 0 && shot_noise == 0 && blur_px == 0 && vignetting == 0 && exposure_drift == 0 &&
         white_balance_drift == 0 && jpeg_quality == 0;
}

CameraModelSpec CameraModelPreset(const std::string& name, const std::string& source) {
  CameraModelSpec c;
  c.preset = name;
  if (name == "ideal") return c;
  if (name == "flea2-like") {
    c.read_noise = 2;
    c.shot_noise = 0.05;
    c.blur_px = 0.5;
    c.vignetting = 0.05;
    return c;
  }
  if (name == "webcam-like") {
    c.read_noise = 4;
    c.shot_noise = 0.3;
    c.blur_px = 1.0;
    c.vignetting = 0.25;
    c.exposure_drift = 0.10;
    c.white_balance_drift = 0.05;
    c.jpeg_quality = 70;
    return c;
  }
  throw InputError(source + ": camera_model.preset = '" + name + "', expected ideal, flea2-like or webcam-like");
}

std::string CameraModelSummary(const CameraModelSpec& spec) {
  if (spec.Ideal()) return "";
  char text[320];
  std::snprintf(text, sizeof text,
                "%s: read noise %g, shot noise %g, blur %g px, vignetting %g, exposure drift %g, white balance "
                "drift %g (period %g s), JPEG quality %d",
                spec.preset.c_str(), spec.read_noise, spec.shot_noise, spec.blur_px, spec.vignetting,
                spec.exposure_drift, spec.white_balance_drift, spec.drift_period_s, spec.jpeg_quality);
  return text;
}

void ApplyCameraModel(const CameraModelSpec& spec, double time_s, uint64_t seed, int frame, cv::Mat* bgr) {
  if (spec.Ideal() || bgr->empty()) return;
  CV_Assert(bgr->type() == CV_8UC3);
  cv::Mat& image = *bgr;
  const int w = image.cols, h = image.rows;

  // Light reaching the sensor: exposure and white balance (per channel gains) and the lens's
  // vignetting (radial, quadratic in the distance from the centre, `vignetting` lost at a corner).
  const double phase = 2.0 * M_PI * time_s / spec.drift_period_s;
  const double exposure = 1.0 + spec.exposure_drift * std::sin(phase);
  const double balance = spec.white_balance_drift * std::sin(phase + 2.0);  // its own phase
  const double gain[3] = {exposure * (1.0 + balance), exposure, exposure * (1.0 - balance)};  // B, G, R
  const double cx = 0.5 * (w - 1), cy = 0.5 * (h - 1), corner2 = cx * cx + cy * cy;
  if (spec.exposure_drift > 0 || spec.white_balance_drift > 0 || spec.vignetting > 0) {
    for (int y = 0; y < h; ++y) {
      auto* row = image.ptr<cv::Vec3b>(y);
      for (int x = 0; x < w; ++x) {
        const double r2 = corner2 > 0 ? ((x - cx) * (x - cx) + (y - cy) * (y - cy)) / corner2 : 0;
        const double falloff = 1.0 - spec.vignetting * r2;
        for (int c = 0; c < 3; ++c) row[x][c] = Saturate(row[x][c] * gain[c] * falloff);
      }
    }
  }
  // Defocus: OpenCV's 8-bit Gaussian blur is bit-exact (fixed point), the same bytes on every CPU.
  if (spec.blur_px > 0) cv::GaussianBlur(image, image, cv::Size(0, 0), spec.blur_px, spec.blur_px, cv::BORDER_REFLECT);
  // The sensor: photon noise (variance proportional to the level) and read noise, per pixel and
  // channel, from a generator of this frame alone.
  if (spec.read_noise > 0 || spec.shot_noise > 0) {
    SeededRandom rng(seed * 0x9E3779B97F4A7C15ull + static_cast<uint64_t>(frame) * 0xD1B54A32D192ED03ull + 0xC0FFEEull);
    const double read2 = spec.read_noise * spec.read_noise;
    for (int y = 0; y < h; ++y) {
      auto* row = image.ptr<cv::Vec3b>(y);
      for (int x = 0; x < w; ++x) {
        for (int c = 0; c < 3; ++c) {
          const double level = row[x][c];
          row[x][c] = Saturate(level + std::sqrt(read2 + spec.shot_noise * level) * Gaussian(rng));
        }
      }
    }
  }
  // Lossy coding: the frame as a JPEG file would give it back.
  if (spec.jpeg_quality > 0) {
    std::vector<uint8_t> bytes;
    cv::imencode(".jpg", image, bytes, {cv::IMWRITE_JPEG_QUALITY, spec.jpeg_quality});
    image = cv::imdecode(bytes, cv::IMREAD_COLOR);
  }
}

}  // namespace softbench::sim
