#include "sim/material_compression.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>
#include <string>

#include "common/error.h"
#include "common/gnuplot_plot.h"
#include "sim/mjcf_builder.h"
#include "sim/model_loader.h"
#include "sim/mujoco_errors.h"

namespace softbench::sim {

namespace {

constexpr double kSettle_s = 0.5;           // the object comes to rest on the lower plate
constexpr double kApproachGap_m = 0.003;    // the upper plate starts this far above its top
constexpr double kPlateHalfSize_m = 0.25;   // plates wider than any object
constexpr double kApproachSpeed_m_s = 0.05;  // the upper plate's speed down to the object
constexpr double kDefaultPoissonRatio = 0.3;  // Hertz's (1 - nu^2) when the scene declares no material

// The object between two plates; the upper plate slides on a joint held by an equality (the
// press's screw) whose angle the test sets each step.
std::string CompressionWorld(const Scene& s, double plate_start_z) {
  ObjectSpec o = s.object;
  o.position_m = {0, 0};
  o.yaw_deg = 0;
  std::ostringstream x;
  x << "<mujoco model=\"compression\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << SolverMjcf(s, o)
    << "  <asset><material name=\"object\" rgba=\"1 1 1 1\"/></asset>\n"
    << "  <worldbody>\n"
    << "    <geom name=\"lower_plate\" type=\"box\" size=\"" << kPlateHalfSize_m << " " << kPlateHalfSize_m
    << " 0.005\" pos=\"0 0 -0.005\" friction=\"0.8 0.005 0.0001\" solref=\"0.004 1\" solimp=\"0.95 0.99 0.001\"/>\n"
    << "    <body name=\"upper_plate\" pos=\"0 0 " << plate_start_z << "\">\n"
    << "      <joint name=\"press\" type=\"slide\" axis=\"0 0 1\" damping=\"1\"/>\n"
    << "      <geom name=\"upper_plate\" type=\"box\" size=\"" << kPlateHalfSize_m << " " << kPlateHalfSize_m
    << " 0.005\" pos=\"0 0 0.005\" mass=\"0.2\" friction=\"0.8 0.005 0.0001\" solref=\"0.004 1\""
    << " solimp=\"0.95 0.99 0.001\"/>\n"
    << "    </body>\n"
    << ObjectBodyMjcf(o, RestingCentreZ(o, 0.0))
    << "  </worldbody>\n"
    << "  <equality><joint name=\"press\" joint1=\"press\" polycoef=\"0 0 0 0 0\" solref=\"-100000 -200\""
    << " solimp=\"0.99 0.99 0.001\"/></equality>\n"
    << "</mujoco>\n";
  return x.str();
}

struct Extent {
  double min[3], max[3];
};

// Bounding box of the composite's element bodies (their grid is the object's outer surface).
Extent ObjectExtent(const mjModel* m, const mjData* d, int object_body) {
  Extent e;
  for (int k = 0; k < 3; ++k) {
    e.min[k] = std::numeric_limits<double>::infinity();
    e.max[k] = -e.min[k];
  }
  for (int b = 0; b < m->nbody; ++b) {
    if (m->body_parentid[b] != object_body) continue;
    for (int k = 0; k < 3; ++k) {
      e.min[k] = std::min(e.min[k], d->xpos[3 * b + k]);
      e.max[k] = std::max(e.max[k], d->xpos[3 * b + k]);
    }
  }
  return e;
}

// Normal force the object exerts on the upper plate: the sum over its contacts.
double PlateForce(const mjModel* m, const mjData* d, int plate_geom) {
  double force = 0;
  for (int c = 0; c < d->ncon; ++c) {
    const mjContact& con = d->contact[c];
    if (con.geom1 != plate_geom && con.geom2 != plate_geom) continue;
    mjtNum f[6];
    mj_contactForce(m, d, c, f);
    force += f[0];
  }
  return force;
}

double CrossSection(const ObjectSpec& o) {
  const double a = o.size_m[0], b = o.size_m[1];
  return o.shape == "box" ? 4 * a * b : M_PI * a * b;
}

// Least-squares slope through the origin-free line y = c + k x of the samples in [lo, hi].
double FitSlope(const std::vector<CompressionSample>& s, double lo, double hi, double CompressionSample::*y) {
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const CompressionSample& p : s) {
    if (p.strain < lo || p.strain > hi) continue;
    n += 1;
    sx += p.strain;
    sy += p.*y;
    sxx += p.strain * p.strain;
    sxy += p.strain * (p.*y);
  }
  const double den = n * sxx - sx * sx;
  return n >= 2 && den > 0 ? (n * sxy - sx * sy) / den : std::numeric_limits<double>::quiet_NaN();
}

// An ellipsoid pressed between two plates touches each at a pole whose radii of curvature are a^2/c
// and b^2/c (c the vertical half axis); each pole is indented by half the plate travel d, and Hertz's
// law gives F = 4/3 E/(1 - nu^2) sqrt(R) (d/2)^(3/2) with R the poles' mean radius sqrt(Rx Ry). The
// modulus is the least-squares fit of F against (d/2)^(3/2) through the origin.
double HertzModulus(const CompressionResult& r, const ObjectSpec& o, double lo, double hi) {
  const double c = o.size_m[2];
  const double radius = std::sqrt((o.size_m[0] * o.size_m[0] / c) * (o.size_m[1] * o.size_m[1] / c));
  double sxx = 0, sxy = 0;
  for (const CompressionSample& p : r.samples) {
    if (p.strain < lo || p.strain > hi) continue;
    const double x = std::pow(0.5 * p.strain * r.rest_height_m, 1.5);
    sxx += x * x;
    sxy += x * p.force_N;
  }
  if (sxx <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double nu = o.has_target ? o.target_poisson_ratio : kDefaultPoissonRatio;
  return 0.75 * (sxy / sxx) * (1 - nu * nu) / std::sqrt(radius);
}

}  // namespace

CompressionResult RunCompressionTest(const Scene& scene, const CompressionOptions& options) {
  InstallMujocoErrorHandlers();
  const std::string context = "compression test of " + scene.name;
  const ObjectSpec& o = scene.object;
  // The plate starts well above the object while it settles, then moves down to it.
  const double start_z = 2 * (RestingCentreZ(o, 0.0) + o.element_radius_m) + 0.05;
  ModelPtr model = CompileMjcf("compression.xml", CompressionWorld(scene, start_z), {}, context);
  mjModel* m = model.get();
  DataPtr data(mj_makeData(m));
  mjData* d = data.get();
  if (!d) throw SimulationError(context + ": MuJoCo could not allocate mjData");
  const int object_body = mj_name2id(m, mjOBJ_BODY, kObjectBody);
  const int plate_geom = mj_name2id(m, mjOBJ_GEOM, "upper_plate");
  const int press = mj_name2id(m, mjOBJ_EQUALITY, "press");
  auto step = [&](double plate_z) {
    m->eq_data[press * mjNEQDATA] = plate_z - start_z;
    mj_step(m, d);
    ThrowOnMujocoWarnings(d, context + " at t = " + std::to_string(d->time) + " s");
  };
  while (d->time < kSettle_s) step(start_z);
  mj_forward(m, d);
  const Extent rest = ObjectExtent(m, d, object_body);
  CompressionResult r;
  r.rest_height_m = rest.max[2] - rest.min[2];
  r.cross_section_m2 = CrossSection(o);
  const double rest_width[2] = {rest.max[0] - rest.min[0], rest.max[1] - rest.min[1]};
  // The plate's underside meets the object's top (its element grid) at plate_z = rest.max[2].
  const double touch_z = rest.max[2];
  const double speed = options.strain_rate_per_s * r.rest_height_m;
  const double dt = m->opt.timestep;
  // Down to just above the object quickly, then a short rest so that the approach leaves no motion.
  double plate_z = start_z;
  while (plate_z > touch_z + kApproachGap_m) {
    plate_z = std::max(touch_z + kApproachGap_m, plate_z - kApproachSpeed_m_s * dt);
    step(plate_z);
  }
  for (const double until = d->time + kSettle_s; d->time < until;) step(plate_z);
  while (plate_z > touch_z - options.max_strain * r.rest_height_m) {
    plate_z -= speed * dt;
    step(plate_z);
    const double strain = (touch_z - plate_z) / r.rest_height_m;
    if (strain < 0) continue;
    const Extent e = ObjectExtent(m, d, object_body);
    CompressionSample p;
    p.strain = strain;
    p.force_N = PlateForce(m, d, plate_geom);
    p.stress_Pa = p.force_N / r.cross_section_m2;
    p.lateral_strain = 0.5 * ((e.max[0] - e.min[0]) / rest_width[0] + (e.max[1] - e.min[1]) / rest_width[1]) - 1;
    r.samples.push_back(p);
  }
  if (r.samples.empty() || r.samples.back().force_N <= 0) {
    throw SimulationError(context + ": the upper plate never pressed the object");
  }
  r.poisson_ratio = FitSlope(r.samples, options.fit_strain_lo, options.fit_strain_hi, &CompressionSample::lateral_strain);
  r.youngs_modulus_Pa = o.shape == "ellipsoid"
                            ? HertzModulus(r, o, options.fit_strain_lo, options.fit_strain_hi)
                            : FitSlope(r.samples, options.fit_strain_lo, options.fit_strain_hi, &CompressionSample::stress_Pa);
  if (!std::isfinite(r.youngs_modulus_Pa) || !std::isfinite(r.poisson_ratio)) {
    throw SimulationError(context + ": too few samples in the " + std::to_string(options.fit_strain_lo) + "-" +
                          std::to_string(options.fit_strain_hi) + " strain range to fit the modulus");
  }
  return r;
}

std::string CompressionCsv(const CompressionResult& r) {
  std::ostringstream x;
  x << "strain,displacement_mm,force_N,stress_kPa,lateral_strain\n";
  char line[160];
  for (const CompressionSample& p : r.samples) {
    std::snprintf(line, sizeof line, "%.6f,%.4f,%.5f,%.5f,%.6f\n", p.strain, 1000 * p.strain * r.rest_height_m,
                  p.force_N, p.stress_Pa / 1000, p.lateral_strain);
    x << line;
  }
  return x.str();
}

PlotJob CompressionPlot(const CompressionResult& r, const Scene& scene, const std::filesystem::path& png) {
  const double target_kPa = scene.object.target_youngs_modulus_kPa;  // 0: none declared
  char title[200];
  std::snprintf(title, sizeof title, "%s: compression between two plates; apparent E %.1f kPa (target %s), nu %.2f",
                scene.name.c_str(), r.youngs_modulus_Pa / 1000,
                target_kPa > 0 ? (std::to_string(static_cast<int>(std::lround(target_kPa))) + " kPa").c_str() : "none",
                r.poisson_ratio);
  PlotSeries measured;
  measured.title = "measured";
  measured.line_width = 2;
  for (const CompressionSample& p : r.samples) {
    measured.x.push_back(p.strain);
    measured.y.push_back(p.stress_Pa / 1000);
  }
  PlotJob job;
  job.plot.title = title;
  job.plot.x_label = "nominal strain";
  job.plot.y_label = "nominal stress (kPa)";
  job.plot.width_px = 800;
  job.plot.height_px = 560;
  job.plot.series = {measured};
  job.png = png;
  return job;
}

}  // namespace softbench::sim
