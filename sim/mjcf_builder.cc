#include "sim/mjcf_builder.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <sstream>
#include <vector>

namespace softbench::sim {

namespace {

std::string V(double a) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", a);
  return b;
}
std::string V3(double a, double b, double c) { return V(a) + " " + V(b) + " " + V(c); }
std::string Rgba(const Rgb& c) { return V3(c[0], c[1], c[2]) + " 1"; }

int ShellElementCount(const std::array<int, 3>& count) {
  return count[0] * count[1] * count[2] - (count[0] - 2) * (count[1] - 2) * (count[2] - 2);
}

// The pedestal's geoms (world-fixed, group 2, palm-dark): a column on the palm and the plate the
// object stands on.
// The distractors on the table (not touched by anything: no contacts), each resting on it.
std::string DistractorsMjcf(const Scene& s) {
  std::ostringstream x;
  for (size_t i = 0; i < s.background.distractors.size(); ++i) {
    const DistractorSpec& d = s.background.distractors[i];
    const double half_height = d.shape == "sphere" ? d.size_m[0] : d.size_m[2];
    const std::string size = d.shape == "box"        ? V3(d.size_m[0], d.size_m[1], d.size_m[2])
                             : d.shape == "cylinder" ? V(d.size_m[0]) + " " + V(d.size_m[2])
                                                     : V(d.size_m[0]);
    x << "    <geom name=\"distractor" << i << "\" type=\"" << d.shape << "\" size=\"" << size << "\" pos=\""
      << V3(d.position_m[0], d.position_m[1], half_height - 0.001) << "\" rgba=\"" << Rgba(d.color)
      << "\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  return x.str();
}

std::string PedestalMjcf(const Scene& s) {
  if (!s.pedestal.enabled) return "";
  const PedestalSpec& p = s.pedestal;
  const double cx = s.object.position_m[0], cy = s.object.position_m[1];
  const double plate_top = kPalmTopZ + p.height_m;
  const std::string look = "\" group=\"2\" rgba=\"" + std::string(kPedestalRgba) +
                           "\" contype=\"1\" conaffinity=\"1\" condim=\"3\" friction=\"1 0.005 0.0001\""
                           " solref=\"0.004 1\" solimp=\"0.95 0.99 0.001\"/>\n";
  std::ostringstream x;
  x << "    <geom name=\"pedestal_column\" type=\"cylinder\" size=\"" << V(0.6 * p.radius_m) << " "
    << V(0.5 * (plate_top - 0.004 - kPalmTopZ)) << "\" pos=\"" << V3(cx, cy, 0.5 * (plate_top - 0.004 + kPalmTopZ)) << look;
  x << "    <geom name=\"pedestal_plate\" type=\"cylinder\" size=\"" << V(p.radius_m) << " 0.002\" pos=\""
    << V3(cx, cy, plate_top - 0.002) << look;
  return x.str();
}

// Connect constraints (to the world, at the element's body origin: the bottom of its sphere) for the
// bottom-layer elements within glue_radius_m of the plate's centre, from MuJoCo 2.2.2's composite
// layout: grid point (u, v, w) in [-1, 1]³ scaled by the half extents, normalised for an ellipsoid
// (the scene reader allows glue on ellipsoids and boxes only).
std::string GlueMjcf(const Scene& s, const std::array<int, 3>& count) {
  if (!s.pedestal.enabled || s.pedestal.glue_radius_m <= 0) return "";
  const ObjectSpec& o = s.object;
  std::ostringstream x;
  x << "  <equality>\n";
  for (int i = 0; i < count[0]; ++i) {
    for (int j = 0; j < count[1]; ++j) {
      double g[3] = {2.0 * i / (count[0] - 1) - 1, 2.0 * j / (count[1] - 1) - 1, -1};
      double n = 1;
      if (o.shape == "ellipsoid") n = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      const double hx = o.size_m[0] * g[0] / n, hy = o.size_m[1] * g[1] / n;
      if (std::hypot(hx, hy) > s.pedestal.glue_radius_m) continue;
      x << "    <connect name=\"glue_" << i << "_" << j << "\" body1=\"B" << i << "_" << j << "_0\" anchor=\"0 0 0\""
        << " solref=\"0.004 1\"/>\n";
    }
  }
  x << "  </equality>\n";
  return x.str();
}

// The elements' own springs, only when the scene asks for them (the MJCF stays as before otherwise).
std::string ElementSpringMjcf(const ObjectSpec& o) {
  std::string x;
  if (o.element_stiffness_N_m > 0) x += " stiffness=\"" + V(o.element_stiffness_N_m) + "\"";
  if (o.element_armature_kg > 0) x += " armature=\"" + V(o.element_armature_kg) + "\"";
  return x;
}

}  // namespace

double RestingCentreZ(const ObjectSpec& o, double floor_z) {
  const std::array<int, 3> count = ElementCounts(o);
  const double half_height = o.element_spacing_m * (count[2] - 1) / 2;
  return floor_z + half_height + o.element_radius_m + 0.001;
}

std::string SolverMjcf(const Scene& s, const ObjectSpec& o) {
  const int shell = ShellElementCount(ElementCounts(o));
  // Constraint budget: the shell holds about 3 constraint rows per element, each contact 4 (pyramidal
  // cone); room for 250 contacts. The measured peaks (settling included, force levels up to the
  // scene's limit) are 1564 rows and 91 contacts on long_blue_sponge, 1.4 and 6.6 times below these
  // (docs/scenes.md, "Buffers"). The default buffers would silently drop constraints (DESIGN.md §3);
  // these raise a warning that stops the run. Larger ones cost start-up: mjData holds an njmax x njmax
  // matrix, zeroed twice per model (the compiler makes a data too).
  const int njmax = 3 * shell + 1000;
  const int nconmax = shell + 200;
  std::ostringstream x;
  x << "  <option timestep=\"" << V(s.timestep_s) << "\" solver=\"CG\""
    << " iterations=\"" << s.solver_iterations << "\" tolerance=\"" << V(s.solver_tolerance) << "\""
    << " cone=\"pyramidal\" noslip_iterations=\"0\"/>\n"
    << "  <size njmax=\"" << njmax << "\" nconmax=\"" << nconmax << "\" nstack=\"1000000\"/>\n";
  return x.str();
}

std::string ObjectBodyMjcf(const ObjectSpec& o, double centre_z) {
  // MuJoCo's composite takes one spacing; the element counts carry the aspect ratio.
  const std::array<int, 3> count = ElementCounts(o);
  const double spacing = o.element_spacing_m;
  const double element_mass = o.mass_kg / ShellElementCount(count);
  const std::string solref = V(o.stiffness_timeconst_s) + " " + V(o.damping_ratio);
  std::ostringstream x;
  x << "    <body name=\"" << kObjectBody << "\" pos=\"" << V3(o.position_m[0], o.position_m[1], centre_z)
    << "\" euler=\"0 0 " << V(o.yaw_deg * M_PI / 180) << "\">\n"
    << "      <freejoint/>\n"
    << "      <composite solrefsmooth=\"" << V(o.coupling_timeconst_s) << " " << V(o.damping_ratio)
    << "\" type=\"" << o.shape << "\" count=\"" << count[0] << " " << count[1] << " "
    << count[2] << "\" spacing=\"" << V(spacing) << "\">\n"
    << "        <skin material=\"object\" rgba=\"" << Rgba(o.color) << "\" texcoord=\"" << (o.grid ? "true" : "false")
    << "\" inflate=\"" << V(o.skin_inflate_m) << "\" subgrid=\"2\"/>\n"
    << "        <geom type=\"sphere\" size=\"" << V(o.element_radius_m) << "\" mass=\"" << V(element_mass)
    << "\" friction=\"" << V(o.friction) << " 0.005 0.0001\" solref=\"0.004 1\" solimp=\"0.95 0.99 0.001\""
    << " condim=\"3\" contype=\"2\" conaffinity=\"1\"/>\n"
    // A high impedance makes the shape constraints stiff enough for the fingers to feel (the
    // default 0.9–0.95 leaves a foam ball that yields to a few newtons).
    << "        <joint kind=\"main\" solreffix=\"" << solref << "\" damping=\"0.002\""
    << ElementSpringMjcf(o) << "/>\n"
    << "        <tendon kind=\"main\" solreffix=\"" << solref << "\"/>\n"
    << "      </composite>\n"
    << "    </body>\n";
  return x.str();
}

double PedestalRestCentreZ(const Scene& s) {
  // The element spheres' outer surface is the element grid (MuJoCo puts each sphere one radius inside
  // its body); the object stands on the plate with it.
  return kPalmTopZ + s.pedestal.height_m + s.object.size_m[2];
}

std::string EncodeGridTexture(int lines, int size_px) {
  cv::Mat tex(size_px, size_px, CV_8UC3, cv::Scalar(255, 255, 255));
  const int thickness = std::max(2, size_px / 60);
  for (int i = 0; i < lines; ++i) {
    // Lines at the centres of `lines` equal bands, so none falls on the object's edge.
    const int p = static_cast<int>(std::lround((i + 0.5) * size_px / lines));
    cv::line(tex, {p, 0}, {p, size_px - 1}, cv::Scalar(0, 0, 0), thickness);
    cv::line(tex, {0, p}, {size_px - 1, p}, cv::Scalar(0, 0, 0), thickness);
  }
  std::vector<unsigned char> png;
  cv::imencode(".png", tex, png);
  return std::string(png.begin(), png.end());
}

std::string BuildSceneMjcf(const Scene& s, const std::string& hand_file) {
  const ObjectSpec& o = s.object;
  const std::array<int, 3> count = ElementCounts(o);
  const double bottom_z = s.pedestal.enabled ? PedestalRestCentreZ(s) : RestingCentreZ(o, kPalmTopZ);

  std::ostringstream x;
  x << "<mujoco model=\"" << s.name << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << SolverMjcf(s, o)
    << "  <visual>\n"
    << "    <global offwidth=\"" << s.render.width << "\" offheight=\"" << s.render.height << "\"/>\n"
    << "    <quality offsamples=\"0\" shadowsize=\"0\"/>\n"
    << "    <headlight ambient=\"0.25 0.25 0.25\" diffuse=\"0 0 0\" specular=\"0 0 0\"/>\n"
    << "    <map znear=\"0.05\" zfar=\"5\"/>\n"
    << "  </visual>\n"
    << "  <asset>\n";
  if (o.grid) {
    x << "    <texture name=\"grid\" type=\"2d\" file=\"" << kGridTexture << "\"/>\n"
      << "    <material name=\"object\" texture=\"grid\" rgba=\"" << Rgba(o.color)
      << "\" specular=\"0.05\" shininess=\"0.1\"/>\n";
  } else {
    x << "    <material name=\"object\" rgba=\"" << Rgba(o.color) << "\" specular=\"0.1\" shininess=\"0.2\"/>\n";
  }
  if (s.background.texture == "cloth") {
    // A woven look: a fine checker of the table colour and a lighter shade, with random flecks.
    const Rgb& c = s.background.color;
    const Rgb light{std::min(1.0, c[0] * 1.35 + 0.02), std::min(1.0, c[1] * 1.35 + 0.02), std::min(1.0, c[2] * 1.35 + 0.02)};
    x << "    <texture name=\"cloth\" type=\"2d\" builtin=\"checker\" width=\"256\" height=\"256\" rgb1=\""
      << V3(c[0], c[1], c[2]) << "\" rgb2=\"" << V3(light[0], light[1], light[2]) << "\" mark=\"random\" random=\"0.08\" markrgb=\""
      << V3(0.6 * c[0], 0.6 * c[1], 0.6 * c[2]) << "\"/>\n"
      << "    <material name=\"background\" texture=\"cloth\" texrepeat=\"400 400\" rgba=\"1 1 1 1\" specular=\"0\"/>\n";
  } else {
    x << "    <material name=\"background\" rgba=\"" << Rgba(s.background.color) << "\" specular=\"0\"/>\n";
  }
  x << "  </asset>\n"
    << "  <include file=\"" << hand_file << "\"/>\n"
    << "  <worldbody>\n"
    << "    <light name=\"overhead\" directional=\"true\" pos=\"0 0 1\" dir=\"0 0 -1\" diffuse=\""
    << V3(s.lighting.intensity, s.lighting.intensity, s.lighting.intensity)
    << "\" specular=\"0.1 0.1 0.1\" castshadow=\"false\"/>\n"
    // A plane's third size is its rendering grid spacing: 0.01 m drew 200 x 200 quads in every pass
    // (40 % of the render time under llvmpipe); the lighting is uniform on it, so 0.5 m draws the same pixels.
    << "    <geom name=\"background\" type=\"plane\" size=\"1 1 0.5\" pos=\"0 0 -0.001\" material=\"background\""
    << " contype=\"0\" conaffinity=\"0\"/>\n"
    << "    <camera name=\"" << kTopCamera << "\" pos=\"" << V3(o.position_m[0], o.position_m[1], kPalmTopZ + s.camera.height_m)
    << "\" xyaxes=\"1 0 0 0 1 0\" fovy=\"" << V(s.camera.fovy_deg) << "\"/>\n"
    << "    <camera name=\"side\" pos=\"0 -0.45 0.12\" xyaxes=\"1 0 0 0 0 1\" fovy=\"30\"/>\n"
    << DistractorsMjcf(s)
    << PedestalMjcf(s)
    << ObjectBodyMjcf(o, bottom_z)
    << "  </worldbody>\n"
    << GlueMjcf(s, count)
    << "</mujoco>\n";
  return x.str();
}

}  // namespace softbench::sim
