// softbench: the one command-line program; see `softbench --help`.
#include <cstdio>
#include <exception>

#include "apps/commands.h"
#include "apps/parse_errors.h"
#include "common/error.h"
#include "common/version.h"

int main(int argc, char** argv) {
  CLI::App app{
      "softbench: a testbench for monitoring and learning the deformation of soft objects squeezed by "
      "a three-finger robotic hand (Cretu, Payeur, Petriu 2012), on a MuJoCo simulator with exact "
      "ground truth."};
  app.set_version_flag("--version", softbench::kSoftwareVersion);
  app.require_subcommand(1);
#ifdef SOFTBENCH_WITH_SIM
  softbench::apps::AddScenesCommand(app);
  softbench::apps::AddGenerateCommand(app);
  softbench::apps::AddSweepMergeCommand(app);
#endif
  softbench::apps::AddSheetCommand(app);
  softbench::apps::AddCheckCommand(app);
  softbench::apps::AddDatasetCommands(app);
  softbench::apps::AddVisionCommands(app);
  softbench::apps::AddLearningCommands(app);
  softbench::apps::AddReportCommand(app);
#ifdef SOFTBENCH_WITH_SIM
  softbench::apps::AddCompareCommand(app);
  softbench::apps::AddRegressCommand(app);
  softbench::apps::AddMaterialCommand(app);
  softbench::apps::AddStressCommand(app);
  softbench::apps::AddLearnCurveCommand(app);
#endif
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "error: %s\n", softbench::apps::ExplainParseError(app, e, argc, argv).c_str());
    return 2;
  } catch (const softbench::InputError& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  } catch (const softbench::Interrupted& e) {
    std::fprintf(stderr, "interrupted: %s\n", e.what());
    return e.exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 1;
  }
  return 0;
}
