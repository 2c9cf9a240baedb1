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

}  // namespace tessera::asset
