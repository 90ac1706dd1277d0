// libFuzzer target: the camera's colour table (deploy/perception/colour_table.yaml). Any
// input either loads or is a ConfigError (one line, exit 2 in tacit-agent and tacit-viewer);
// anything else escaping is a finding. A table that loads must classify an image.

#include <cstddef>
#include <cstdint>
#include <string>

#include "tacit/config.hpp"
#include "tacit/perception/colour_table.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const auto table = tacit::perception::ColourTable::parse(text, "fuzz.yaml");
    // What perception does next: label every pixel of a frame through the lookup table.
    cv::Mat bgr(4, 64, CV_8UC3), labels;
    for (int i = 0; i < bgr.rows * bgr.cols; ++i) {
      bgr.at<cv::Vec3b>(i / bgr.cols, i % bgr.cols) =
          cv::Vec3b(static_cast<std::uint8_t>(i * 4), static_cast<std::uint8_t>(i * 7),
                    static_cast<std::uint8_t>(i * 13));
    }
    table.classify(bgr, labels);
    for (int i = 0; i < labels.rows * labels.cols; ++i) {
      if (labels.at<std::uint8_t>(i / labels.cols, i % labels.cols) > table.classes().size()) {
        __builtin_trap();  // a label names no class
      }
    }
  } catch (const tacit::ConfigError&) {
  }
  return 0;
}
