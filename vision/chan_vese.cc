#include "vision/chan_vese.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <opencv2/imgproc.hpp>

#include "common/error.h"

namespace softbench::vision {
namespace {

// Sums of the image u over {phi > 0} and {phi <= 0} and their pixel counts: the numerators and
// denominators of the region means c1, c2 (Chan & Vese 2001, eqs. 6-7, with the sharp Heaviside).
struct RegionSums {
  double in = 0, out = 0;
  long n_in = 0, n_out = 0;
};

RegionSums SumByRegion(const cv::Mat& phi, const cv::Mat& u0) {
  RegionSums s;
  const int w = u0.cols, h = u0.rows;
  for (int y = 0; y < h; ++y) {
    const float* p = phi.ptr<float>(y);
    const float* u = u0.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      if (p[x] > 0) s.in += u[x], ++s.n_in;
      else s.out += u[x];
    }
  }
  s.n_out = static_cast<long>(w) * h - s.n_in;
  return s;
}

}  // namespace

void ChanVeseParams::Validate() const {
  std::ostringstream p;
  if (!(mu >= 0)) p << "\n  mu = " << mu << ", expected >= 0";
  if (!std::isfinite(nu)) p << "\n  nu = " << nu << ", expected a finite number";
  if (!(lambda1 > 0)) p << "\n  lambda1 = " << lambda1 << ", expected > 0";
  if (!(lambda2 > 0)) p << "\n  lambda2 = " << lambda2 << ", expected > 0";
  if (!(dt > 0)) p << "\n  dt = " << dt << ", expected > 0";
  if (!(epsilon > 0)) p << "\n  epsilon = " << epsilon << ", expected > 0";
  if (band_px < 2) p << "\n  band_px = " << band_px << ", expected >= 2";
  if (reinit_every < 1) p << "\n  reinit_every = " << reinit_every << ", expected >= 1";
  if (max_iterations_first < 1) p << "\n  max_iterations_first = " << max_iterations_first << ", expected >= 1";
  if (max_iterations < 1) p << "\n  max_iterations = " << max_iterations << ", expected >= 1";
  if (stop_changed_px < 0) p << "\n  stop_changed_px = " << stop_changed_px << ", expected >= 0";
  if (border_px < 1) p << "\n  border_px = " << border_px << ", expected >= 1";
  if (!p.str().empty()) throw InputError("Chan-Vese parameters:" + p.str());
}

ChanVeseSegmenter::ChanVeseSegmenter(const ChanVeseParams& params) : params_(params) { params_.Validate(); }

cv::Mat ChanVeseSegmenter::Mask() const {
  cv::Mat m;
  if (!phi_.empty()) cv::compare(phi_, 0, m, cv::CMP_GT);
  return m;
}

void ChanVeseSegmenter::Reinitialise() {
  // phi <- signed distance to the boundary of {phi > 0}: + inside, - outside (half a pixel off the
  // pixel-centre boundary on each side, so the zero level sits between inside and outside pixels).
  // Only the band matters: distances are computed in the last band's box grown by how far the front
  // can have moved since (every step moves it at most a pixel), elsewhere phi = +-(band + 1).
  const cv::Rect full(0, 0, phi_.cols, phi_.rows);
  const int grow = params_.band_px + params_.reinit_every + 2;
  const cv::Rect region =
      band_box_.area() > 0
          ? cv::Rect(band_box_.x - grow, band_box_.y - grow, band_box_.width + 2 * grow, band_box_.height + 2 * grow) & full
          : full;
  cv::Mat inside, outside, din, dout;
  cv::compare(phi_, 0, inside, cv::CMP_GT);
  const float far = static_cast<float>(params_.band_px + 1);
  cv::Mat fresh(phi_.size(), CV_32F, cv::Scalar(-far));
  fresh.setTo(far, inside);
  cv::bitwise_not(inside(region), outside);
  cv::distanceTransform(inside(region), din, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  cv::distanceTransform(outside, dout, cv::DIST_L2, cv::DIST_MASK_PRECISE);
  // din > 0 inside (distance to nearest outside pixel), dout > 0 outside.
  cv::Mat local = din - dout;
  local.forEach<float>([far](float& v, const int*) {
    v = v > 0 ? v - 0.5f : (v < 0 ? v + 0.5f : v);
    v = std::clamp(v, -far, far);
  });
  local.copyTo(fresh(region));
  phi_ = fresh;
  // The band's bounding box (plus a pixel for the stencil): the only pixels the steps touch.
  cv::Mat band;
  cv::compare(cv::abs(phi_(region)), static_cast<float>(params_.band_px), band, cv::CMP_LT);
  cv::Rect b = cv::boundingRect(band);
  b.x += region.x;
  b.y += region.y;
  band_box_ = b.area() > 0 ? (cv::Rect(b.x - 1, b.y - 1, b.width + 2, b.height + 2) & full) : cv::Rect();
}

void ChanVeseSegmenter::SeedFarRegions() {
  // The steps only touch the band round the front, so a region that appears away from it (e.g. a
  // strip of side face a few pixels beside the object) would never be found, though the level set
  // evolved on the whole image would find it: pixels farther than the band from the front whose data
  // term favours the other side (lambda1 (u - c1)^2 vs lambda2 (u - c2)^2, c1 and c2 the current
  // means) change side first, and the distances are computed afresh over the whole image.
  if (phi_.empty() || phi_.size() != u0_.size()) return;
  const RegionSums sums = SumByRegion(phi_, u0_);
  if (sums.n_in == 0 || sums.n_out == 0) return;
  const float c1 = static_cast<float>(sums.in / sums.n_in), c2 = static_cast<float>(sums.out / sums.n_out);
  const int w = u0_.cols, h = u0_.rows;
  const float l1 = static_cast<float>(params_.lambda1), l2 = static_cast<float>(params_.lambda2);
  const float band = static_cast<float>(params_.band_px);
  long flipped = 0;
  for (int y = 0; y < h; ++y) {
    float* p = phi_.ptr<float>(y);
    const float* u = u0_.ptr<float>(y);
    for (int x = 0; x < w; ++x) {
      if (std::abs(p[x]) < band) continue;
      const float in = l1 * (u[x] - c1) * (u[x] - c1), out = l2 * (u[x] - c2) * (u[x] - c2);
      if (p[x] < 0 && in < out) p[x] = band + 1, ++flipped;
      else if (p[x] > 0 && out < in) p[x] = -(band + 1), ++flipped;
    }
  }
  if (flipped > 0) band_box_ = cv::Rect();  // distances over the whole image
}

int ChanVeseSegmenter::Segment(const cv::Mat& image) {
  if (image.empty() || image.channels() != 1) {
    throw InputError("Chan-Vese: expected a non-empty single-channel image");
  }
  if (image.type() == CV_8U) {
    image.convertTo(u0_, CV_32F, 1.0 / 255);
  } else {
    image.convertTo(u0_, CV_32F);
  }
  int max_iter = params_.max_iterations;
  if (phi_.empty() || phi_.size() != u0_.size()) {
    if (!phi_.empty()) {
      throw InputError("Chan-Vese: image is " + std::to_string(u0_.cols) + "x" + std::to_string(u0_.rows) +
                       ", expected " + std::to_string(phi_.cols) + "x" + std::to_string(phi_.rows) +
                       " like the previous one");
    }
    // First frame: inside = the image minus a border (Cretu et al. 2012, Section III-C).
    phi_ = cv::Mat(u0_.size(), CV_32F, cv::Scalar(-1));
    const int b = params_.border_px;
    if (u0_.cols > 2 * b && u0_.rows > 2 * b) phi_(cv::Rect(b, b, u0_.cols - 2 * b, u0_.rows - 2 * b)) = 1;
    max_iter = params_.max_iterations_first;
    band_box_ = cv::Rect();
  } else {
    SeedFarRegions();
  }
  Reinitialise();

  const int w = u0_.cols, h = u0_.rows;
  const float mu = static_cast<float>(params_.mu), nu = static_cast<float>(params_.nu);
  const float l1 = static_cast<float>(params_.lambda1), l2 = static_cast<float>(params_.lambda2);
  const float dt = static_cast<float>(params_.dt), eps = static_cast<float>(params_.epsilon);
  const float band = static_cast<float>(params_.band_px);
  const float inv_pi = static_cast<float>(1.0 / M_PI);
  cv::Mat before = Mask();
  converged_ = false;
  int it = 0;
  while (it < max_iter) {
    // Region means c1, c2 (eqs. 6-7, with the sharp Heaviside).
    const RegionSums sums = SumByRegion(phi_, u0_);
    const float c1 = sums.n_in ? static_cast<float>(sums.in / sums.n_in) : 0.f;
    const float c2 = sums.n_out ? static_cast<float>(sums.out / sums.n_out) : 0.f;

    // Explicit steps of eq. 9 on the band |phi| < band_px, until the next re-initialisation. The
    // step is normalised by the largest |force| in the band (a CFL rule), so the front moves at the
    // same speed whatever the contrast (early on, c1 mixes object and background and forces are weak).
    for (int k = 0; k < params_.reinit_every && it < max_iter; ++k, ++it) {
      // Outside the band phi does not change: a full copy after each re-initialisation, then the box.
      if (k == 0) {
        phi_.copyTo(next_);
      } else {
        phi_(band_box_).copyTo(next_(band_box_));
      }
      force_.create(h, w, CV_32F);
      float max_force = 0;
      const int bx0 = band_box_.x, bx1 = band_box_.x + band_box_.width;
      const int by0 = band_box_.y, by1 = band_box_.y + band_box_.height;
      for (int y = by0; y < by1; ++y) {
        const float* pm = phi_.ptr<float>(std::max(y - 1, 0));
        const float* p0 = phi_.ptr<float>(y);
        const float* pp = phi_.ptr<float>(std::min(y + 1, h - 1));
        const float* u = u0_.ptr<float>(y);
        float* fo = force_.ptr<float>(y);
        for (int x = bx0; x < bx1; ++x) {
          const float f = p0[x];
          if (f >= band || f <= -band) continue;
          const int xm = std::max(x - 1, 0), xp = std::min(x + 1, w - 1);
          // Curvature div(grad phi / |grad phi|) by central differences.
          const float fx = 0.5f * (p0[xp] - p0[xm]);
          const float fy = 0.5f * (pp[x] - pm[x]);
          const float fxx = p0[xp] - 2 * f + p0[xm];
          const float fyy = pp[x] - 2 * f + pm[x];
          const float fxy = 0.25f * (pp[xp] - pp[xm] - pm[xp] + pm[xm]);
          const float g2 = fx * fx + fy * fy;
          float kappa = (fxx * fy * fy - 2 * fx * fy * fxy + fyy * fx * fx) / (g2 * std::sqrt(g2) + 1e-8f);
          kappa = std::clamp(kappa, -1.0f, 1.0f);
          const float a = u[x] - c1, b = u[x] - c2;
          fo[x] = mu * kappa - nu - l1 * a * a + l2 * b * b;
          max_force = std::max(max_force, std::fabs(fo[x]));
        }
      }
      const float step = max_force > 0 ? dt / max_force : 0.f;
      for (int y = by0; y < by1; ++y) {
        const float* p0 = phi_.ptr<float>(y);
        const float* fo = force_.ptr<float>(y);
        float* out = next_.ptr<float>(y);
        for (int x = bx0; x < bx1; ++x) {
          const float f = p0[x];
          if (f >= band || f <= -band) continue;
          const float delta = eps * inv_pi / (eps * eps + f * f);
          out[x] = f + step * delta * fo[x];
        }
      }
      std::swap(phi_, next_);
    }

    // Re-initialise and check convergence: did any pixel change side since the last check?
    Reinitialise();
    cv::Mat now = Mask(), diff;
    cv::bitwise_xor(now, before, diff);
    const int changed = cv::countNonZero(diff);
    before = now;
    if (changed <= params_.stop_changed_px) {
      converged_ = true;
      break;
    }
  }
  return it;
}

Polygon ChanVeseSegmenter::Contour() const {
  if (phi_.empty()) return {};
  Polygon poly = LargestContour(Mask());
  RefineToZeroLevel(&poly);
  return poly;
}

std::vector<Polygon> ChanVeseSegmenter::Contours(double min_size_px, double min_fraction) const {
  if (phi_.empty()) return {};
  std::vector<Polygon> parts = ExternalContours(Mask(), min_size_px, min_fraction);
  for (Polygon& p : parts) RefineToZeroLevel(&p);
  return parts;
}

void ChanVeseSegmenter::RefineToZeroLevel(Polygon* poly_ptr) const {
  Polygon& poly = *poly_ptr;
  const int w = phi_.cols, h = phi_.rows;
  for (cv::Point2d& p : poly) {
    const int x = static_cast<int>(p.x), y = static_cast<int>(p.y);
    const float f = phi_.at<float>(y, x);
    const float gx = 0.5f * (phi_.at<float>(y, std::min(x + 1, w - 1)) - phi_.at<float>(y, std::max(x - 1, 0)));
    const float gy = 0.5f * (phi_.at<float>(std::min(y + 1, h - 1), x) - phi_.at<float>(std::max(y - 1, 0), x));
    const float g2 = gx * gx + gy * gy;
    if (g2 < 1e-6f) continue;
    double sx = -f * gx / g2, sy = -f * gy / g2;
    const double len = std::hypot(sx, sy);
    if (len > 1.0) sx /= len, sy /= len;
    p.x += sx;
    p.y += sy;
  }
}

}  // namespace softbench::vision
