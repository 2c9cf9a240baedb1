#pragma once
// Image comparison for goldens and tools/imgdiff: a pixel matches when every channel is within `tolerance`
// (0..255); the images match when at least `minMatching` of the pixels do.
#include <string>

#include "tessera/asset/image_data.hpp"

namespace tessera::tools {

struct CompareResult {
    bool sameSize = false;
    double matchingFraction = 0.0;
    int maxDifference = 0;
    double psnr = 0.0;  // dB over RGB, infinity for identical images
    asset::ImageData diff;  // RGB: mismatching pixels red over a dimmed copy of the expected image
    [[nodiscard]] bool passes(double minMatching) const { return sameSize && matchingFraction >= minMatching; }
    [[nodiscard]] std::string str() const;
};

[[nodiscard]] CompareResult compareImages(const asset::ImageData& expected, const asset::ImageData& actual, int tolerance);

}  // namespace tessera::tools
