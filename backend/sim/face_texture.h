// Skin-coloured face textures from the grey ORL images, so a colour camera
// sees a face in skin colour while its grey conversion (Haar cascade,
// Fisherfaces) sees the original image.
//
// Each grey level g keeps its luminance exactly (Rec. 601 weights, those of
// OpenCV's RGB->grey conversion) and gets a chroma derived from the
// identity's skin tone s (luminance Y_s):
//   out = g + c(g) (s - Y_s)
//   c(g) = g / Y_s * smoothstep(kDarkFadeStart, kDarkFadeEnd, g)   g <= Y_s
//   c(g) = (255 - g) / (255 - Y_s)                                  g >  Y_s
// Below the skin's luminance this is the skin tone darkened (shading keeps
// skin chromaticity), fading to neutral in the darkest levels (hair,
// background, eyes); above it, highlights desaturate towards white. Every
// channel stays inside [0, 255] without clipping, so luminance is kept
// exactly up to rounding.
#pragma once

#include <opencv2/core/mat.hpp>

#include "backend/sim/scenario.h"

namespace attendant::sim {

// Grey levels below kDarkFadeStart get no chroma, above kDarkFadeEnd the
// full shading chroma. ORL skin lies at about 110-200, hair and background
// at 30-90.
inline constexpr double kDarkFadeStart = 45.0;
inline constexpr double kDarkFadeEnd = 110.0;

// The Rec. 601 luminance of an RGB colour (0..255).
double luminanceOf(const RgbColor& rgb);

// `grey` (CV_8UC1) coloured with `skin`: CV_8UC3 in RGB order, same size.
cv::Mat colorizeFace(const cv::Mat& grey, const RgbColor& skin);

}  // namespace attendant::sim
