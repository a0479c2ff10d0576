#pragma once
// A virtual compression test of a scene's soft object: the object rests on a fixed plate and a second
// plate, driven down at constant speed, squeezes it. The force-displacement curve at small strain
// gives the apparent Young's modulus of the material, read through the contact model of the shape
// (a block or a cylinder: uniaxial stress over strain; an ellipsoid: Hertz's contact of its poles with
// the plates), and the apparent Poisson ratio (lateral against axial strain): the figures a scene's
// material declares.
#include <vector>

#include "common/gnuplot_plot.h"
#include "sim/scene.h"

namespace softbench::sim {

struct CompressionOptions {
  double max_strain = 0.15;       // nominal strain at the end of the press
  double strain_rate_per_s = 0.05;  // the press's speed over the rest height (quasi-static)
  double fit_strain_lo = 0.02;    // strain range of the modulus and Poisson fits
  double fit_strain_hi = 0.10;
};

// One sample of the press, taken every physics step after first contact.
struct CompressionSample {
  double strain = 0;          // plate travel since touching the object's rest top / rest height
  double force_N = 0;         // normal force of the object on the upper plate
  double stress_Pa = 0;       // force / the object's rest cross-section
  double lateral_strain = 0;  // mean relative growth of its width along x and y
};

struct CompressionResult {
  double rest_height_m = 0;     // of the settled object (its element grid)
  double cross_section_m2 = 0;  // horizontal section at mid-height at rest (the declared shape's)
  std::vector<CompressionSample> samples;
  double youngs_modulus_Pa = 0;  // from the fit range: a block's stress/strain slope, an ellipsoid's Hertz fit
  double poisson_ratio = 0;      // least-squares slope of lateral against axial strain there
};

// Runs the test on `scene`'s object (its shape, elements, mass, constraints, timestep and solver).
// An ellipsoid's modulus uses the declared Poisson ratio (object.target), 0.3 if none is declared:
// the composite's own lateral strain is not a material property (docs/scenes.md, Materials).
// Throws SimulationError if MuJoCo fails, the press never touches the object or a fit fails.
CompressionResult RunCompressionTest(const Scene& scene, const CompressionOptions& options = {});

// The curve as CSV: strain, displacement_mm, force_N, stress_kPa, lateral_strain, one row per sample.
std::string CompressionCsv(const CompressionResult& result);

// Stress against strain, the apparent modulus (and the scene's target, if it declares one) in the
// title, to be drawn into `png` by RenderPlots (common/gnuplot_plot.h).
PlotJob CompressionPlot(const CompressionResult& result, const Scene& scene, const std::filesystem::path& png);

}  // namespace softbench::sim
