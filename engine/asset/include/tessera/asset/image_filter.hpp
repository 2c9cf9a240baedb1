#pragma once
// CPU image filters run once when their inputs change (not per pixel per frame).
#include "tessera/asset/image_data.hpp"

namespace tessera::asset {

// Separable Gaussian blur with sigma = radius / 2 over a (2 radius + 1) kernel, edges clamped. The result
// keeps the input's size, channels and pixel type (16-bit heightmaps stay 16-bit). radius 0 returns a copy.
[[nodiscard]] ImageData gaussianBlur(const ImageData& image, int radius);

// The mip levels below `image` (level 1 down to 1x1), each a 2x2 box filter of the level above (sizes halve, rounded
// down, at least 1; an odd last row or column folds into its neighbour's box). With `srgb` the colour channels
// of an 8-bit image (not alpha) are averaged as linear light, decoded and encoded by the sRGB curve. Computed here rather than by
// glGenerateMipmap, which the GL leaves to the driver (its filter and its sRGB handling differ between
// drivers, and minified textures with them): every driver samples the same levels. Same channels and type.
[[nodiscard]] std::vector<ImageData> mipChain(const ImageData& image, bool srgb);

}  // namespace tessera::asset
