#include "tacit/perception/colour_table.hpp"

#include <opencv2/imgproc.hpp>

namespace tacit::perception {

namespace {

void read_range(const ConfigNode& c, const char* key, int lo, int hi, int& out_min, int& out_max,
                bool may_wrap) {
  if (!c.has(key)) return;  // the whole range
  const auto v = c.get<std::vector<int>>(key);
  if (v.size() != 2) c.fail(key, "must be [min, max]");
  if (v[0] < lo || v[0] > hi || v[1] < lo || v[1] > hi) {
    c.fail(key, "values must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  if (!may_wrap && v[0] > v[1]) c.fail(key, "min must not exceed max");
  out_min = v[0];
  out_max = v[1];
}

bool in_hue(int h, const ColourClass& c) {
  return c.hue_min <= c.hue_max ? (h >= c.hue_min && h <= c.hue_max)
                                : (h >= c.hue_min || h <= c.hue_max);
}

}  // namespace

ColourTable ColourTable::load_file(const std::string& path) {
  return from_config(ConfigNode::load_file(path));
}

ColourTable ColourTable::parse(const std::string& text, const std::string& name) {
  try {
    return from_config(ConfigNode::from_string(text, name));
  } catch (const YAML::Exception& e) {  // e.g. a key that is not a scalar
    throw ConfigError(name, e.mark.line + 1, "", "YAML: " + e.msg);
  }
}

std::string ColourTable::shipped() { return shipped_path("perception/colour_table.yaml"); }

ColourTable ColourTable::from_config(const ConfigNode& root) {
  root.expect_only({"classes"});
  ColourTable t;
  t.file_ = root.file();
  const ConfigNode list = root.child("classes");
  t.line_ = list.line();
  const auto elements = list.elements();
  if (elements.empty()) list.fail("", "needs at least one class");
  if (elements.size() > kMaxColourClasses) {
    list.fail("", "at most " + std::to_string(kMaxColourClasses) + " classes");
  }
  for (const ConfigNode& e : elements) {
    e.expect_only({"name", "hue", "saturation", "value"});
    ColourClass c;
    c.name = e.get<std::string>("name");
    if (c.name.empty()) e.fail("name", "must not be empty");
    if (t.index_of(c.name) >= 0) e.fail("name", "'" + c.name + "' is defined twice");
    c.line = e.line();
    read_range(e, "hue", 0, 179, c.hue_min, c.hue_max, /*may_wrap=*/true);
    read_range(e, "saturation", 0, 255, c.saturation_min, c.saturation_max, false);
    read_range(e, "value", 0, 255, c.value_min, c.value_max, false);
    t.classes_.push_back(c);
  }
  t.build_lut();
  return t;
}

int ColourTable::index_of(std::string_view name) const {
  for (std::size_t i = 0; i < classes_.size(); ++i) {
    if (classes_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int ColourTable::require(std::string_view name, const std::string& needed_by) const {
  const int i = index_of(name);
  if (i < 0) {
    throw ConfigError(file_, line_, "classes",
                      "no class named '" + std::string(name) + "' (needed by " + needed_by + ")");
  }
  return i;
}

void ColourTable::build_lut() {
  // Every bin's centre, converted to HSV at once.
  cv::Mat bgr(1, 64 * 64 * 64, CV_8UC3);
  auto* p = bgr.ptr<cv::Vec3b>(0);
  for (int b = 0; b < 64; ++b) {
    for (int g = 0; g < 64; ++g) {
      for (int r = 0; r < 64; ++r) {
        p[(b << 12) | (g << 6) | r] =
            cv::Vec3b(static_cast<std::uint8_t>(4 * b + 2), static_cast<std::uint8_t>(4 * g + 2),
                      static_cast<std::uint8_t>(4 * r + 2));
      }
    }
  }
  cv::Mat hsv;
  cv::cvtColor(bgr, hsv, cv::COLOR_BGR2HSV);
  lut_.assign(64 * 64 * 64, kUnclassified);
  const auto* q = hsv.ptr<cv::Vec3b>(0);
  for (std::size_t i = 0; i < lut_.size(); ++i) {
    const int h = q[i][0], s = q[i][1], v = q[i][2];
    for (std::size_t k = 0; k < classes_.size(); ++k) {
      const ColourClass& c = classes_[k];
      if (in_hue(h, c) && s >= c.saturation_min && s <= c.saturation_max && v >= c.value_min &&
          v <= c.value_max) {
        lut_[i] = static_cast<std::uint8_t>(k + 1);
        break;
      }
    }
  }
}

void ColourTable::classify(const cv::Mat& bgr, cv::Mat& labels) const {
  CV_Assert(bgr.type() == CV_8UC3);
  labels.create(bgr.rows, bgr.cols, CV_8U);
  for (int v = 0; v < bgr.rows; ++v) {
    const auto* in = bgr.ptr<cv::Vec3b>(v);
    auto* out = labels.ptr<std::uint8_t>(v);
    for (int u = 0; u < bgr.cols; ++u) out[u] = label(in[u][0], in[u][1], in[u][2]);
  }
}

}  // namespace tacit::perception
