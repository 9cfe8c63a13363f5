#include "backend/sim/face_texture.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>

namespace attendant::sim {
namespace {

double smoothstep(double from, double to, double x) {
  const double t = std::clamp((x - from) / (to - from), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

}  // namespace

double luminanceOf(const RgbColor& rgb) { return 0.299 * rgb[0] + 0.587 * rgb[1] + 0.114 * rgb[2]; }

cv::Mat colorizeFace(const cv::Mat& grey, const RgbColor& skin) {
  if (grey.type() != CV_8UC1) throw std::invalid_argument("colorizeFace: grey must be CV_8UC1");
  // Y_s in (0, 255): a black or white "skin" has no chroma to give; use a
  // nearly neutral offset rather than divide by zero.
  const double y_skin = std::clamp(luminanceOf(skin), 1.0, 254.0);
  std::array<cv::Vec3b, 256> lut;
  for (int g = 0; g < 256; ++g) {
    const double c = g <= y_skin ? g / y_skin * smoothstep(kDarkFadeStart, kDarkFadeEnd, g)
                                 : (255.0 - g) / (255.0 - y_skin);
    for (int ch = 0; ch < 3; ++ch) {
      const double v = g + c * (skin[ch] - y_skin);
      lut[g][ch] = static_cast<std::uint8_t>(std::clamp(std::lround(v), 0L, 255L));
    }
  }
  cv::Mat out(grey.size(), CV_8UC3);
  for (int r = 0; r < grey.rows; ++r) {
    const std::uint8_t* in = grey.ptr<std::uint8_t>(r);
    auto* o = out.ptr<cv::Vec3b>(r);
    for (int c = 0; c < grey.cols; ++c) o[c] = lut[in[c]];
  }
  return out;
}

}  // namespace attendant::sim
