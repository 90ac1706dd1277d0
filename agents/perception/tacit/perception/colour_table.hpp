#pragma once
// The colour table perception segments camera images with (as on the ERS-7, where a
// look-up table maps each pixel's colour to a class). Loaded from YAML: a list of classes,
// each a box in HSV (OpenCV's scale: hue 0..179, i.e. degrees / 2; saturation and value
// 0..255); the first class whose box holds a colour wins, anything else is unclassified.
// At load the boxes become a 64 x 64 x 64 look-up table over BGR (6 bits a channel).
//
//   classes:
//     - {name: orange, hue: [4, 20], saturation: [120, 255], value: [100, 255]}
//     - {name: pink, hue: [145, 175], saturation: [100, 255], value: [120, 255]}
//
// A hue range [lo, hi] with lo > hi wraps through 0 (reds). Every error is a ConfigError
// naming the file, line and key.

#include <cstdint>
#include <opencv2/core.hpp>
#include <string>
#include <string_view>
#include <vector>

#include "tacit/config.hpp"

namespace tacit::perception {

struct ColourClass {
  std::string name;
  int hue_min = 0, hue_max = 179;
  int saturation_min = 0, saturation_max = 255;
  int value_min = 0, value_max = 255;
  int line = 0;  // where it was defined
};

inline constexpr std::uint8_t kUnclassified = 0;  // class k is stored as k + 1
inline constexpr std::size_t kMaxColourClasses = 32;

class ColourTable {
 public:
  static ColourTable load_file(const std::string& path);
  // Parses YAML text; `name` stands for the file in errors. Throws only ConfigError (the
  // entry point for fuzzing the parser).
  static ColourTable parse(const std::string& text, const std::string& name);
  static ColourTable from_config(const ConfigNode& root);
  // The shipped table, deploy/perception/colour_table.yaml.
  static std::string shipped();

  const std::vector<ColourClass>& classes() const { return classes_; }
  // The class index, or -1. Stored labels are index + 1.
  int index_of(std::string_view name) const;
  // Throws ConfigError (at the table's `classes:` line) when `name` is not a class.
  int require(std::string_view name, const std::string& needed_by) const;
  std::uint8_t label(std::uint8_t b, std::uint8_t g, std::uint8_t r) const {
    return lut_[(static_cast<std::size_t>(b >> 2) << 12) | (static_cast<std::size_t>(g >> 2) << 6) |
                static_cast<std::size_t>(r >> 2)];
  }
  // `labels` (CV_8U, same size) gets every pixel's label.
  void classify(const cv::Mat& bgr, cv::Mat& labels) const;
  const std::string& file() const { return file_; }

 private:
  void build_lut();

  std::vector<ColourClass> classes_;
  std::vector<std::uint8_t> lut_;
  std::string file_;
  int line_ = 0;
};

}  // namespace tacit::perception
