#pragma once
// CPU reference of shaders/include/tessera/gerstner.glsl: summed Gerstner waves (GPU Gems 1, ch. 1), the exact
// normal and the seed's closed form. Used by tests and by game code that needs the water height.
#include <vector>

#include <glm/glm.hpp>

namespace tessera::geometry {

struct GerstnerWave {
    glm::vec2 direction{1.0f, 0.0f};
    float amplitude = 0.2f;
    float wavelength = 10.0f;
    float steepness = 0.5f;  // Q
    float speed = 1.0f;      // phase speed; phi = speed * w

    bool operator==(const GerstnerWave&) const = default;
};

[[nodiscard]] glm::dvec3 gerstnerPosition(const std::vector<GerstnerWave>& waves, glm::dvec2 xz, double t);
// Exact: normalize(dP/dz x dP/dx) of the summed position at the grid point.
[[nodiscard]] glm::dvec3 gerstnerNormal(const std::vector<GerstnerWave>& waves, glm::dvec2 xz, double t);
// The seed's closed form evaluated at the displaced point P (drops the cross terms between waves).
[[nodiscard]] glm::dvec3 gerstnerSeedNormal(const std::vector<GerstnerWave>& waves, glm::dvec3 displaced, double t);
// Waves from the ocean effect's `waves` / `waveShapes` vec4 arrays.
[[nodiscard]] std::vector<GerstnerWave> gerstnerWaves(const std::vector<float>& waves, const std::vector<float>& shapes, int count);

}  // namespace tessera::geometry
