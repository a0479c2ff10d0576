#include "vision/tracker_settings.h"

#include <algorithm>
#include <cmath>

#include <opencv2/imgcodecs.hpp>

#include "common/error.h"
#include "common/number_list.h"
#include "vision/hsv_threshold.h"

namespace softbench::vision {

namespace fs = std::filesystem;

cv::Rect ParseRect(const std::string& flag, const std::string& text) {
  const auto v = ParseNumberList(flag, text, 4, "x,y,width,height in pixels");
  const cv::Rect r(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3]));
  if (r.width <= 0 || r.height <= 0) throw InputError(flag + " = '" + text + "': width and height must be > 0");
  return r;
}

namespace {

// Reads each setting present in a JSON object.
struct JsonSettingReader {
  const JsonFields& f;
  void Text(const char* name, std::string& v, const char*) const { f.Read(name, v); }
  void Choice(const char* name, std::string& v, const std::vector<std::string>& values, const char*) const {
    if (!f.Has(name)) return;
    v = f.Get<std::string>(name);
    if (std::find(values.begin(), values.end(), v) == values.end()) {
      std::string list;
      for (size_t i = 0; i < values.size(); ++i) list += (i ? i + 1 == values.size() ? " or " : ", " : "") + values[i];
      f.Fail(name, f.At(name), list);
    }
  }
  void Number(const char* name, std::optional<double>& v, SettingRange r, const char*) const {
    if (f.Has(name)) v = f.Number(name, r.min, r.max);
  }
  void Integer(const char* name, std::optional<int>& v, SettingRange r, const char*) const {
    if (f.Has(name)) v = static_cast<int>(f.Integer(name, static_cast<long long>(r.min), static_cast<long long>(r.max)));
  }
  void Seed(const char* name, uint64_t& v, const char*) const {
    if (f.Has(name)) v = static_cast<uint64_t>(f.Integer(name, 0, static_cast<long long>(kSeedRange.max)));
  }
};

// Writes each setting given (text not empty, numbers set) into a JSON object.
struct JsonSettingWriter {
  nlohmann::json& j;
  void Text(const char* name, const std::string& v, const char*) const {
    if (!v.empty()) j[name] = v;
  }
  void Choice(const char* name, const std::string& v, const std::vector<std::string>&, const char*) const { j[name] = v; }
  template <typename T>
  void Number(const char* name, const std::optional<T>& v, SettingRange, const char*) const {
    if (v) j[name] = *v;
  }
  template <typename T>
  void Integer(const char* name, const std::optional<T>& v, SettingRange r, const char* help) const {
    Number(name, v, r, help);
  }
  void Seed(const char* name, uint64_t v, const char*) const { j[name] = v; }
};

}  // namespace

void TrackerSettings::Validate(const std::string& source) const {
  try {
    MakeParams(*this, std::nullopt);
  } catch (const InputError& e) {
    throw InputError(source + ": tracker: " + e.what());
  }
}

TrackerSettings TrackerSettingsFromJson(const JsonFields& object) {
  TrackerSettings s;
  ForEachSetting(s, JsonSettingReader{object});
  object.RejectUnknown();
  s.Validate(object.source());
  return s;
}

nlohmann::json TrackerSettingsToJson(const TrackerSettings& settings) {
  nlohmann::json j = nlohmann::json::object();
  ForEachSetting(settings, JsonSettingWriter{j});
  return j;
}

std::vector<std::string> IgnoredSettings(const TrackerSettings& f, const ContourTrackerParams& params) {
  std::vector<std::string> ignored;
  if (f.close && !params.segmentation.detect_grid) {
    ignored.push_back("--close " + std::to_string(*f.close) +
                      " is ignored: grid points are not tracked (the closing runs only with them; --grid on tracks "
                      "them)");
  }
  return ignored;
}

ContourTrackerParams MakeParams(const TrackerSettings& f, const std::optional<dataset::DatasetInfo>& info) {
  ContourTrackerParams p;
  if (!f.roi.empty()) p.segmentation.roi = ParseRect("--roi", f.roi);
  if (!f.tolerance.empty()) {
    const auto t = ParseNumberList("--tolerance", f.tolerance, 3, "h,s,v half-widths in [0,1]");
    p.segmentation.tolerance = {t[0], t[1], t[2]};
  }
  bool grid = false;
  if (f.grid == "on") {
    grid = true;
  } else if (f.grid == "auto") {
    grid = info && info->has_grid;
  }
  if (grid) {
    p.segmentation.detect_grid = true;
    p.segmentation.close_ksize = f.close.value_or(7);
  }
  if (f.node_spacing) p.node_spacing_px = *f.node_spacing;
  if (f.max_nodes) p.contour_gng.max_nodes = *f.max_nodes;
  if (f.motion_threshold) p.motion_threshold = *f.motion_threshold;
  if (f.median) p.segmentation.median_ksize = *f.median;
  if (f.restore) p.segmentation.restore_px = *f.restore;
  if (f.arc_weight) p.arc_weight = *f.arc_weight;
  if (f.ng_epochs) p.ng.epochs = *f.ng_epochs;
  p.keep_order = f.node_order != "off";
  p.project_nodes = f.project_nodes != "off";
  if (f.realign) p.realign_px = *f.realign;
  if (f.shade_min_value) p.segmentation.shade_min_value = *f.shade_min_value;
  p.segmentation.gng.seed = f.seed;
  p.contour_gng.seed = f.seed;
  p.ng.seed = f.seed;
  p.Validate();
  return p;
}

cv::Rect HsvRectangle(const TrackerSettings& f, const fs::path& dataset_root, bool is_dataset) {
  if (!f.hsv_rect.empty()) return ParseRect("--hsv-rect", f.hsv_rect);
  if (is_dataset) {
    const fs::path mask_path = dataset::DatasetPaths{dataset_root}.Mask(0);
    const cv::Mat mask = cv::imread(mask_path.string(), cv::IMREAD_GRAYSCALE);
    if (!mask.empty()) return RectangleInsideMask(mask);
  }
  throw InputError("the classical HSV method needs --hsv-rect x,y,w,h (a rectangle inside the object on the "
                   "first frame)");
}

}  // namespace softbench::vision
