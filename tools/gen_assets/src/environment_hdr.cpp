#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "tessera/gen_assets/textures.hpp"

namespace tessera::gen_assets {

namespace {
constexpr float kPi = 3.14159265358979f;

glm::vec3 directionOf(float u, float v) {
    const float phi = (u - 0.5f) * 2.0f * kPi;  // atan(x, -z)
    const float theta = v * kPi;                // from +Y
    return {std::sin(theta) * std::sin(phi), std::cos(theta), -std::sin(theta) * std::cos(phi)};
}

glm::vec3 fromAngles(float elevationDegrees, float azimuthDegrees) {
    const float e = elevationDegrees * kPi / 180.0f, a = azimuthDegrees * kPi / 180.0f;
    return {std::cos(e) * std::sin(a), std::sin(e), -std::cos(e) * std::cos(a)};
}
}  // namespace

asset::ImageData generateEnvironmentHdr(int width) {
    const int height = width / 2;
    asset::ImageData image = asset::ImageData::allocate(width, height, 3, asset::PixelType::F32);
    const glm::vec3 sun = fromAngles(35.0f, 60.0f);
    const float sunCos = std::cos(2.5f * kPi / 180.0f);
    const glm::vec3 panel = fromAngles(20.0f, -100.0f);
    const glm::vec3 right = glm::normalize(glm::cross(panel, glm::vec3(0, 1, 0)));
    const glm::vec3 up = glm::cross(right, panel);
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            const glm::vec3 d = directionOf((static_cast<float>(x) + 0.5f) / static_cast<float>(width), (static_cast<float>(y) + 0.5f) / static_cast<float>(height));
            glm::vec3 c;
            if (d.y >= 0.0f) {
                const float t = std::pow(1.0f - d.y, 4.0f);
                c = glm::mix(glm::vec3(0.18f, 0.32f, 0.75f), glm::vec3(1.1f, 1.0f, 0.9f), t);
            } else {
                const float t = std::min(-d.y * 4.0f, 1.0f);
                c = glm::mix(glm::vec3(0.55f, 0.5f, 0.45f), glm::vec3(0.16f, 0.14f, 0.11f), t);
            }
            // A soft-edged rectangular panel (a window), 30 x 16 degrees.
            if (glm::dot(d, panel) > 0.0f) {
                const float px = std::abs(glm::dot(d, right)) / glm::dot(d, panel), py = std::abs(glm::dot(d, up)) / glm::dot(d, panel);
                const float edge = std::clamp((0.27f - px) * 20.0f, 0.0f, 1.0f) * std::clamp((0.14f - py) * 20.0f, 0.0f, 1.0f);
                c += glm::vec3(4.0f, 3.9f, 3.6f) * edge;
            }
            if (glm::dot(d, sun) > sunCos) c += glm::vec3(40.0f, 38.0f, 34.0f);
            for (int k = 0; k < 3; ++k) image.setSample(x, y, k, c[k]);
        }
    return image;
}

}  // namespace tessera::gen_assets
