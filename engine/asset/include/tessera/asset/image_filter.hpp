#pragma once
// CPU image filters run once when their inputs change (not per pixel per frame).
#include "tessera/asset/image_data.hpp"

namespace tessera::asset {

// Separable Gaussian blur with sigma = radius / 2 over a (2 radius + 1) kernel, edges clamped. The result
// keeps the input's size, channels and pixel type (16-bit heightmaps stay 16-bit). radius 0 returns a copy.
[[nodiscard]] ImageData gaussianBlur(const ImageData& image, int radius);

}  // namespace tessera::asset
