// softbench material: a virtual compression test of a scene's object, against the material it declares.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "apps/commands.h"
#include "common/atomic_output.h"
#include "common/error.h"
#include "common/gnuplot_plot.h"
#include "common/output_guard.h"
#include "sim/material_compression.h"
#include "sim/scene.h"

namespace softbench::apps {
namespace fs = std::filesystem;

namespace {

// The stress-strain plot, drawn by gnuplot; compression.gp is the script with its data inline, for users
// to restyle and re-run. Returns "" when drawn, else why not (gnuplot missing or failing costs the
// picture, not the measurement).
std::string Plot(const fs::path& dir, const sim::Scene& scene, const sim::CompressionResult& r) {
  const PlotJob job = sim::CompressionPlot(r, scene, dir / "compression.png");
  WriteFileAtomically(dir / "compression.gp", GnuplotScript({job}));
  try {
    RenderPlots({job});
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

void AddMaterialCommand(CLI::App& app) {
  struct Args {
    std::string scene = sim::kDefaultScene, out, json;
    double max_strain = 0.15;
  };
  auto a = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "material", "Compress a scene's object between two plates: force-displacement curve, apparent E and Poisson ratio");
  cmd->add_option("SCENE", a->scene, "Scene name or .json file")->capture_default_str();
  cmd->add_option("--out", a->out, "Folder for compression.csv, compression.png and compression.gp (default out/material/SCENE)");
  cmd->add_option("--json", a->json, "Also write the figures as JSON to this file");
  cmd->add_option("--max-strain", a->max_strain, "Nominal strain at the end of the press")->capture_default_str();
  cmd->callback([a] {
    if (!(a->max_strain >= 0.11 && a->max_strain <= 0.5)) {
      throw InputError("--max-strain = " + std::to_string(a->max_strain) + ", expected in [0.11, 0.5] (the fit uses 2-10 %)");
    }
    const fs::path scene_path = sim::ResolveScene(a->scene, sim::DefaultScenesDir());
    const sim::Scene scene = sim::LoadScene(scene_path);
    const fs::path dir = a->out.empty() ? fs::path("out") / "material" / scene.name : fs::path(a->out);
    if (!a->json.empty()) CheckOutputSparesInputs(a->json, {scene_path}, "--json");
    // Found out before the press runs: the folder (created if missing) must take the outputs.
    std::error_code ec;
    fs::create_directories(dir, ec);
    if (ec || !fs::is_directory(dir)) throw InputError("--out " + dir.string() + ": cannot create the folder");
    WriteFileAtomically(dir / "compression.csv.probe", "");
    fs::remove(dir / "compression.csv.probe");
    sim::CompressionOptions options;
    options.max_strain = a->max_strain;
    std::printf("compressing %s between two plates to %.0f %% strain ...\n", scene.name.c_str(), 100 * a->max_strain);
    std::fflush(stdout);
    const sim::CompressionResult r = sim::RunCompressionTest(scene, options);
    WriteFileAtomically(dir / "compression.csv", sim::CompressionCsv(r));
    const double target_kPa = scene.object.target_youngs_modulus_kPa;
    const std::string no_plot = Plot(dir, scene, r);
    const double e_kPa = r.youngs_modulus_Pa / 1000;
    std::printf("rest height %.1f mm, cross-section %.1f cm2, force at %.0f %% strain %.2f N\n", 1000 * r.rest_height_m,
                1e4 * r.cross_section_m2, 100 * a->max_strain, r.samples.back().force_N);
    std::printf("apparent Young's modulus  %.2f kPa", e_kPa);
    if (target_kPa > 0) std::printf("  (target %.2f kPa, %+.0f %%)", target_kPa, 100 * (e_kPa / target_kPa - 1));
    std::printf("\napparent Poisson ratio    %.3f", r.poisson_ratio);
    if (target_kPa > 0) std::printf("  (target %.3f)", scene.object.target_poisson_ratio);
    std::printf("\nwrote %s, %s%s\n", (dir / "compression.csv").string().c_str(),
                (dir / "compression.gp").string().c_str(),
                no_plot.empty() ? (", " + (dir / "compression.png").string()).c_str() : "");
    if (!no_plot.empty()) std::fprintf(stderr, "warning: no compression.png: %s\n", no_plot.c_str());
    if (!a->json.empty()) {
      nlohmann::json j = {{"scene", scene.name},
                          {"youngs_modulus_kPa", e_kPa},
                          {"poisson_ratio", r.poisson_ratio},
                          {"target_youngs_modulus_kPa", target_kPa},
                          {"target_poisson_ratio", scene.object.target_poisson_ratio},
                          {"rest_height_m", r.rest_height_m},
                          {"cross_section_m2", r.cross_section_m2},
                          {"max_force_N", r.samples.back().force_N}};
      WriteFileAtomically(a->json, j.dump(2) + "\n");
    }
  });
}

}  // namespace softbench::apps
