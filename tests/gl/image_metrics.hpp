#pragma once
// Image metrics of the anti-aliasing tests (antialiasing_test.cpp, temporal_aa_test.cpp): RGBA float images, top row
// first, compared with a supersampled reference in linear light over the pixels where it has edges.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace tessera::testing {

// RGB clamped to [0, 1] (the alpha of the cleared background is not part of the picture).
inline double channel(const std::vector<float>& image, std::size_t pixel, int c) { return std::clamp(double(image[pixel * 4 + std::size_t(c)]), 0.0, 1.0); }
inline double luminance(const std::vector<float>& image, std::size_t pixel) {
    return 0.2126 * channel(image, pixel, 0) + 0.7152 * channel(image, pixel, 1) + 0.0722 * channel(image, pixel, 2);
}

inline double srgbToLinear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }
inline double linearToSrgb(double v) { return v <= 0.0031308 ? 12.92 * v : 1.055 * std::pow(v, 1.0 / 2.4) - 0.055; }

inline std::vector<float> boxFilter(const std::vector<float>& big, int width, int height, int factor) {
    std::vector<float> out(std::size_t(width * height * 4), 0.0f);
    const int bigWidth = width * factor;
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x)
            for (int c = 0; c < 4; ++c) {
                double sum = 0.0;
                for (int j = 0; j < factor; ++j)
                    for (int i = 0; i < factor; ++i)
                        sum += std::clamp(double(big[std::size_t(((y * factor + j) * bigWidth + x * factor + i) * 4 + c)]), 0.0, 1.0);
                out[std::size_t((y * width + x) * 4 + c)] = float(sum / (factor * factor));
            }
    return out;
}

// A display image (sRGB-encoded RGB) box-filtered in linear light: each sample decoded, averaged, encoded again
// (averaging encoded values darkens every edge and would penalise a correct resolve).
inline std::vector<float> boxFilterEncoded(const std::vector<float>& big, int width, int height, int factor) {
    std::vector<float> linear(big.size());
    for (std::size_t i = 0; i < big.size(); ++i) linear[i] = i % 4 == 3 ? big[i] : float(srgbToLinear(std::clamp(double(big[i]), 0.0, 1.0)));
    std::vector<float> out = boxFilter(linear, width, height, factor);
    for (std::size_t i = 0; i < out.size(); ++i)
        if (i % 4 != 3) out[i] = float(linearToSrgb(out[i]));
    return out;
}

// Edge pixels: the reference differs from a 4-neighbour by more than 0.05 in luminance; the rest (but the border) interior.
inline void splitEdges(const std::vector<float>& reference, int w, int h, std::vector<std::size_t>& edges, std::vector<std::size_t>& interior) {
    for (int y = 1; y + 1 < h; ++y)
        for (int x = 1; x + 1 < w; ++x) {
            const std::size_t p = std::size_t(y * w + x);
            double contrast = 0.0;
            for (std::size_t q : {p - 1, p + 1, p - std::size_t(w), p + std::size_t(w)})
                contrast = std::max(contrast, std::fabs(luminance(reference, p) - luminance(reference, q)));
            (contrast > 0.05 ? edges : interior).push_back(p);
        }
}

inline double psnr(const std::vector<float>& image, const std::vector<float>& reference, const std::vector<std::size_t>& pixels) {
    double squared = 0.0;
    for (std::size_t p : pixels)
        for (int c = 0; c < 3; ++c) squared += std::pow(channel(image, p, c) - channel(reference, p, c), 2.0);
    const double mse = squared / double(pixels.size() * 3);
    return 10.0 * std::log10(1.0 / std::max(mse, 1e-12));
}

}  // namespace tessera::testing
