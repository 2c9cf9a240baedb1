#include "tessera/asset/image_filter.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tessera::asset {

ImageData gaussianBlur(const ImageData& image, int radius) {
    if (radius <= 0 || image.width == 0) return image;
    const double sigma = std::max(0.5, radius / 2.0);
    std::vector<double> weights(static_cast<std::size_t>(2 * radius + 1));
    double total = 0.0;
    for (int i = -radius; i <= radius; ++i) total += weights[static_cast<std::size_t>(i + radius)] = std::exp(-0.5 * i * i / (sigma * sigma));
    for (double& w : weights) w /= total;
    const int w = image.width, h = image.height, c = image.channels;
    std::vector<double> source(static_cast<std::size_t>(w * h * c)), pass(source.size());
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) source[static_cast<std::size_t>((y * w + x) * c + k)] = image.sample(x, y, k);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) {
                double sum = 0.0;
                for (int i = -radius; i <= radius; ++i)
                    sum += weights[static_cast<std::size_t>(i + radius)] * source[static_cast<std::size_t>((y * w + std::clamp(x + i, 0, w - 1)) * c + k)];
                pass[static_cast<std::size_t>((y * w + x) * c + k)] = sum;
            }
    ImageData out = ImageData::allocate(w, h, c, image.type);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) {
                double sum = 0.0;
                for (int i = -radius; i <= radius; ++i)
                    sum += weights[static_cast<std::size_t>(i + radius)] * pass[static_cast<std::size_t>((std::clamp(y + i, 0, h - 1) * w + x) * c + k)];
                out.setSample(x, y, k, static_cast<float>(sum));
            }
    return out;
}

namespace {
double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }
double linearToSrgb(double c) { return c <= 0.0031308 ? c * 12.92 : 1.055 * std::pow(c, 1.0 / 2.4) - 0.055; }
}  // namespace

std::vector<ImageData> mipChain(const ImageData& image, bool srgb) {
    std::vector<ImageData> levels;
    if (image.width <= 0 || image.height <= 0) return levels;
    const int c = image.channels;
    auto isColour = [&](int k) { return srgb && image.type == PixelType::U8 && k < 3; };  // sRGB formats are 8-bit; alpha is linear
    // The level above as linear values: the chain is averaged in double and only rounded where stored.
    int w = image.width, h = image.height;
    std::vector<double> above(static_cast<std::size_t>(w) * static_cast<std::size_t>(h) * static_cast<std::size_t>(c));
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            for (int k = 0; k < c; ++k) {
                const double v = image.sample(x, y, k);
                above[(static_cast<std::size_t>(y) * static_cast<std::size_t>(w) + static_cast<std::size_t>(x)) * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] =
                    isColour(k) ? srgbToLinear(v) : v;
            }
    while (w > 1 || h > 1) {
        const int nw = std::max(1, w / 2), nh = std::max(1, h / 2);
        std::vector<double> below(static_cast<std::size_t>(nw) * static_cast<std::size_t>(nh) * static_cast<std::size_t>(c), 0.0);
        for (int y = 0; y < nh; ++y) {
            // Source rows of this texel: two, or three where an odd last row folds in (one for a 1-high level).
            const int y0 = std::min(2 * y, h - 1), y1 = (y == nh - 1) ? h - 1 : std::min(2 * y + 1, h - 1);
            for (int x = 0; x < nw; ++x) {
                const int x0 = std::min(2 * x, w - 1), x1 = (x == nw - 1) ? w - 1 : std::min(2 * x + 1, w - 1);
                const double count = static_cast<double>((y1 - y0 + 1) * (x1 - x0 + 1));
                for (int k = 0; k < c; ++k) {
                    double sum = 0.0;
                    for (int sy = y0; sy <= y1; ++sy)
                        for (int sx = x0; sx <= x1; ++sx)
                            sum += above[(static_cast<std::size_t>(sy) * static_cast<std::size_t>(w) + static_cast<std::size_t>(sx)) * static_cast<std::size_t>(c) +
                                         static_cast<std::size_t>(k)];
                    below[(static_cast<std::size_t>(y) * static_cast<std::size_t>(nw) + static_cast<std::size_t>(x)) * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)] =
                        sum / count;
                }
            }
        }
        ImageData level = ImageData::allocate(nw, nh, c, image.type);
        for (int y = 0; y < nh; ++y)
            for (int x = 0; x < nw; ++x)
                for (int k = 0; k < c; ++k) {
                    const double v =
                        below[(static_cast<std::size_t>(y) * static_cast<std::size_t>(nw) + static_cast<std::size_t>(x)) * static_cast<std::size_t>(c) + static_cast<std::size_t>(k)];
                    level.setSample(x, y, k, static_cast<float>(isColour(k) ? linearToSrgb(std::clamp(v, 0.0, 1.0)) : v));
                }
        levels.push_back(std::move(level));
        above = std::move(below);
        w = nw;
        h = nh;
    }
    return levels;
}

}  // namespace tessera::asset
