#pragma once
// Active contours without edges (Chan & Vese 2001, "Active contours without edges", IEEE TIP 10(2)),
// level-set form, two-phase piecewise-constant model:
//   dphi/dt = delta_eps(phi) [ mu div(grad phi / |grad phi|) - nu - lambda1 (u0 - c1)^2
//                              + lambda2 (u0 - c2)^2 ]                                   (eq. 9)
//   c1 = mean of u0 where phi > 0, c2 = mean of u0 where phi <= 0                      (eqs. 6-7)
//   delta_eps(z) = eps / (pi (eps^2 + z^2))                                           (Sec. II-B)
// phi > 0 is inside. Explicit time stepping on a narrow band, with phi re-initialised to a signed
// distance every few iterations (a distance transform), the step normalised by the largest force
// (CFL), stopped when the inside region no longer changes. Used as the tracking baseline of Cretu et al. 2012 (Section III-C): started from the image
// minus a 5-pixel border on the first frame, then from the previous contour, on the pre-segmented image.
#include <opencv2/core.hpp>

#include "vision/polygon.h"

namespace softbench::vision {

struct ChanVeseParams {
  double mu = 0.2;            // length weight (curvature term), >= 0
  double nu = 0.0;            // area weight, any sign
  double lambda1 = 1.0;       // inside fidelity weight, > 0
  double lambda2 = 1.0;       // outside fidelity weight, > 0
  double dt = 3.0;            // time step, > 0, for the largest force in the band (CFL-normalised):
                              // a pixel at phi = 0.5 moves by at most dt * 0.25 per step
  double epsilon = 1.0;       // width of the regularised Dirac, px, > 0
  int band_px = 3;            // narrow band half-width, px, >= 2
  int reinit_every = 5;       // iterations between re-initialisations and convergence checks, >= 1
  int max_iterations_first = 4000;  // iteration bound from the border start (first frame), >= 1
  int max_iterations = 200;   // iteration bound from the previous contour, >= 1
  int stop_changed_px = 0;    // converged when at most this many pixels changed side, >= 0
  int border_px = 5;          // first-frame start: the image minus this border, >= 1

  // Throws InputError listing every invalid field.
  void Validate() const;
};

// A level-set segmenter that keeps its level set between frames.
class ChanVeseSegmenter {
 public:
  explicit ChanVeseSegmenter(const ChanVeseParams& params);

  // Evolves the level set on `image` (8U or 32F single channel; 8U is scaled to [0, 1]). The first
  // call (or one after Reset) starts from the image minus `border_px`; later calls start from the
  // previous result. Throws InputError on an empty image or one whose size differs from the last.
  // Returns the number of iterations run.
  int Segment(const cv::Mat& image);

  // Starts the next Segment() from the border again.
  void Reset() {
    phi_.release();
    band_box_ = cv::Rect();
  }

  const cv::Mat& phi() const { return phi_; }  // 32F level set, > 0 inside, ~signed distance in px
  cv::Mat Mask() const;                         // 8U, 255 where phi > 0
  bool converged() const { return converged_; }
  // Zero level set of the largest inside region as a polygon with sub-pixel vertices (each boundary
  // pixel centre moved along grad phi to phi = 0); empty when nothing is inside.
  Polygon Contour() const;
  // The zero level set of every inside region (same sub-pixel vertices), largest first; regions
  // smaller than `min_size_px` or `min_fraction` of the largest are left out (ExternalContours).
  std::vector<Polygon> Contours(double min_size_px = 0, double min_fraction = 0) const;

 private:
  void Reinitialise();
  void SeedFarRegions();
  void RefineToZeroLevel(Polygon* poly) const;
  ChanVeseParams params_;
  cv::Mat u0_, phi_, next_, force_;
  cv::Rect band_box_;
  bool converged_ = false;
};

}  // namespace softbench::vision
