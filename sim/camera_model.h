#pragma once
// What a real camera does to a rendered frame (issue 20): exposure and white-balance drift,
// vignetting, optical (defocus) blur, photon and read noise, and lossy JPEG coding. Applied to the
// colour frame only, after rendering: masks, contours and markers stay exact. Off by default (the
// ideal camera: frames byte-identical to a scene without a camera model). Seeded per frame, so a
// frame's noise does not depend on the frames before it (resume gives the same bytes).
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>

namespace softbench::sim {

struct CameraModelSpec {
  std::string preset = "ideal";    // ideal | flea2-like | webcam-like (CameraModelPreset)
  double read_noise = 0;           // σ of the additive Gaussian read noise, grey levels of 255
  double shot_noise = 0;           // photon noise: its variance is shot_noise × the level, grey levels
  double blur_px = 0;              // σ of a Gaussian defocus blur, px
  double vignetting = 0;           // share of the brightness lost at the image corners (radial, quadratic)
  double exposure_drift = 0;       // relative amplitude of a sinusoidal exposure change
  double white_balance_drift = 0;  // relative amplitude of opposite red and blue gain changes
  double drift_period_s = 7;       // period of both drifts, s
  int jpeg_quality = 0;            // 0: lossless; 1..100: each frame passes through JPEG at this quality

  bool Ideal() const;
};

// The camera model a preset imitates; throws InputError naming `source` and the known presets.
//   ideal:       no effect.
//   flea2-like:  a machine-vision camera sending uncompressed frames (FireWire, as the Point Grey
//                Flea2 class): read noise 2, shot noise 0.05, blur 0.5 px, vignetting 5 %.
//   webcam-like: a USB webcam: read noise 4, shot noise 0.3, blur 1.0 px, vignetting 25 %, auto
//                exposure and white balance drifting by 10 % and 5 %, JPEG quality 70.
CameraModelSpec CameraModelPreset(const std::string& name, const std::string& source);

// The model in words for dataset.json ("webcam-like: read noise 4, shot noise 0.3, blur 1 px, …");
// "" for the ideal camera.
std::string CameraModelSummary(const CameraModelSpec& spec);

// Applies `spec` to the 8-bit BGR frame `bgr` of time `time_s` and number `frame`, with noise drawn
// from (seed, frame). Deterministic: the same arguments give the same bytes.
void ApplyCameraModel(const CameraModelSpec& spec, double time_s, uint64_t seed, int frame, cv::Mat* bgr);

}  // namespace softbench::sim
