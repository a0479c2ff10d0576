#include "apps/vision_options.h"

#include <algorithm>

#include "apps/flag_checks.h"

namespace softbench::apps {
namespace {

// "node_spacing" -> "--node-spacing".
std::string FlagName(const char* name) {
  std::string flag = std::string("--") + name;
  std::replace(flag.begin(), flag.end(), '_', '-');
  return flag;
}

// Adds one flag per tracker setting (vision::ForEachSetting), each checked against its range or choices.
struct FlagBinder {
  CLI::App* cmd;
  void Text(const char* name, std::string& v, const char* help) const { cmd->add_option(FlagName(name), v, help); }
  void Choice(const char* name, std::string& v, const std::vector<std::string>& values, const char* help) const {
    cmd->add_option(FlagName(name), v, help)->check(CLI::IsMember(values))->capture_default_str();
  }
  template <typename T>
  void Number(const char* name, std::optional<T>& v, vision::SettingRange r, const char* help) const {
    cmd->add_option(FlagName(name), v, help)->check(FiniteIn(r.min, r.max));
  }
  template <typename T>
  void Integer(const char* name, std::optional<T>& v, vision::SettingRange r, const char* help) const {
    Number(name, v, r, help);
  }
  void Seed(const char* name, uint64_t& v, const char* help) const {
    cmd->add_option(FlagName(name), v, help)->capture_default_str();
  }
};

}  // namespace

void AddVisionFlags(CLI::App* cmd, vision::TrackerSettings* f) { vision::ForEachSetting(*f, FlagBinder{cmd}); }

}  // namespace softbench::apps
