#include "image_compare.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace tessera::tools {

std::string CompareResult::str() const {
    if (!sameSize) return "images differ in size";
    char text[160];
    std::snprintf(text, sizeof text, "%.4f%% of pixels within tolerance, largest channel difference %d, PSNR %.2f dB",
                  matchingFraction * 100.0, maxDifference, psnr);
    return text;
}

CompareResult compareImages(const asset::ImageData& expected, const asset::ImageData& actual, int tolerance) {
    CompareResult r;
    r.sameSize = expected.width == actual.width && expected.height == actual.height && expected.channels == actual.channels &&
                 expected.type == asset::PixelType::U8 && actual.type == asset::PixelType::U8 && expected.width > 0;
    if (!r.sameSize) return r;
    const int channels = expected.channels;
    const std::size_t pixels = static_cast<std::size_t>(expected.width) * static_cast<std::size_t>(expected.height);
    r.diff.width = expected.width;
    r.diff.height = expected.height;
    r.diff.channels = 3;
    r.diff.bytes.resize(pixels * 3);
    std::size_t matching = 0;
    double squared = 0.0;
    for (std::size_t p = 0; p < pixels; ++p) {
        int worst = 0;
        for (int c = 0; c < channels; ++c) {
            const int e = expected.bytes[p * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
            const int a = actual.bytes[p * static_cast<std::size_t>(channels) + static_cast<std::size_t>(c)];
            worst = std::max(worst, std::abs(e - a));
            if (c < 3) squared += static_cast<double>((e - a) * (e - a));
        }
        r.maxDifference = std::max(r.maxDifference, worst);
        const bool ok = worst <= tolerance;
        matching += ok ? 1 : 0;
        const auto grey = static_cast<std::uint8_t>(expected.bytes[p * static_cast<std::size_t>(channels)] / 3);
        r.diff.bytes[p * 3 + 0] = ok ? grey : 255;
        r.diff.bytes[p * 3 + 1] = ok ? grey : 0;
        r.diff.bytes[p * 3 + 2] = ok ? grey : 0;
    }
    r.matchingFraction = static_cast<double>(matching) / static_cast<double>(pixels);
    const double mse = squared / static_cast<double>(pixels * 3);
    r.psnr = mse == 0.0 ? std::numeric_limits<double>::infinity() : 10.0 * std::log10(255.0 * 255.0 / mse);
    return r;
}

}  // namespace tessera::tools
