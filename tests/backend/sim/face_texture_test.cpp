#include "backend/sim/face_texture.h"

#include <gtest/gtest.h>

#include <opencv2/imgproc.hpp>

namespace attendant::sim {
namespace {

// Every grey level once: a 16x16 ramp.
cv::Mat ramp() {
  cv::Mat grey(16, 16, CV_8UC1);
  for (int v = 0; v < 256; ++v)
    grey.at<std::uint8_t>(v / 16, v % 16) = static_cast<std::uint8_t>(v);
  return grey;
}

cv::Vec3b hsvOf(const cv::Vec3b& rgb) {
  cv::Mat pixel(1, 1, CV_8UC3, cv::Scalar(rgb[0], rgb[1], rgb[2]));
  cv::Mat hsv;
  cv::cvtColor(pixel, hsv, cv::COLOR_RGB2HSV);
  return hsv.at<cv::Vec3b>(0, 0);
}

TEST(FaceTextureTest, GreyConversionGivesBackTheOriginalImage) {
  const cv::Mat grey = ramp();
  for (const RgbColor& skin : {kDefaultSkinColor, RgbColor{141, 85, 36}, RgbColor{255, 219, 172}}) {
    const cv::Mat rgb = colorizeFace(grey, skin);
    ASSERT_EQ(rgb.type(), CV_8UC3);
    cv::Mat back;
    cv::cvtColor(rgb, back, cv::COLOR_RGB2GRAY);
    cv::Mat diff;
    cv::absdiff(back, grey, diff);
    double worst = 0.0;
    cv::minMaxLoc(diff, nullptr, &worst);
    EXPECT_LE(worst, 1.0) << "skin " << int(skin[0]) << " " << int(skin[1]) << " " << int(skin[2]);
  }
}

TEST(FaceTextureTest, SkinLevelsTakeTheSkinChromaAndDarkLevelsStayNeutral) {
  const cv::Mat rgb = colorizeFace(ramp(), kDefaultSkinColor);
  const auto at = [&](int g) { return rgb.at<cv::Vec3b>(g / 16, g % 16); };
  const cv::Vec3b skin_hsv = hsvOf({224, 180, 150});
  // Mid tones of a face (shading below the skin's own luminance, 190):
  // the skin's hue and saturation.
  for (int g : {120, 150, 180}) {
    const cv::Vec3b hsv = hsvOf(at(g));
    EXPECT_NEAR(hsv[0], skin_hsv[0], 2) << "grey " << g;
    EXPECT_NEAR(hsv[1], skin_hsv[1], 12) << "grey " << g;
  }
  // Hair and background: nearly grey.
  for (int g : {20, 40}) {
    const cv::Vec3b c = at(g);
    EXPECT_LE(std::max({c[0], c[1], c[2]}) - std::min({c[0], c[1], c[2]}), 1) << "grey " << g;
  }
  // Highlights desaturate towards white.
  EXPECT_LT(hsvOf(at(240))[1], skin_hsv[1] / 3);
  EXPECT_EQ(at(255), cv::Vec3b(255, 255, 255));
}

}  // namespace
}  // namespace attendant::sim
