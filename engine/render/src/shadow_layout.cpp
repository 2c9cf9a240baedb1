#include "tessera/render/shadow_layout.hpp"

#include <algorithm>
#include <cmath>

#include "tessera/render/render_world.hpp"  // boundsTouch

namespace tessera::render {

using describe::Light;
using describe::LightType;

bool usesCubeMap(const Light& light) {
    if (light.type == LightType::Point) return true;
    return light.type == LightType::Spot && light.outerAngleDegrees > kMaxSpot2DAngle;
}

ShadowPool shadowPoolFor(const Light& light) {
    if (light.type == LightType::Directional) return ShadowPool::Own;
    return usesCubeMap(light) ? ShadowPool::Cube : ShadowPool::Spot2D;
}

bool shadowLayoutChanged(const Light& before, const Light& after) {
    if (before.shadow.enabled != after.shadow.enabled) return true;
    if (!after.shadow.enabled) return false;
    return shadowPoolFor(before) != shadowPoolFor(after) || before.shadow.size != after.shadow.size ||
           (after.type == LightType::Directional && before.shadow.cascades != after.shadow.cascades);
}

std::array<float, describe::kMaxCascades + 1> cascadeSplits(int count, float near, float far, float lambda) {
    std::array<float, describe::kMaxCascades + 1> s{};
    for (int i = 0; i <= count; ++i) {
        const float f = static_cast<float>(i) / static_cast<float>(count);
        s[static_cast<std::size_t>(i)] = lambda * near * std::pow(far / near, f) + (1.0f - lambda) * (near + (far - near) * f);
    }
    s[0] = near;
    s[static_cast<std::size_t>(count)] = far;
    return s;
}

int lightsWantingShadowMaps(const describe::SceneDesc& scene) {
    return static_cast<int>(std::count_if(scene.lights.begin(), scene.lights.end(),
                                          [](const Light& l) { return l.shadow.enabled && l.type != LightType::Directional; }));
}

std::vector<int> chooseShadowedLights(const describe::SceneDesc& scene, const glm::mat4& viewProjection, const glm::vec3& eye, int budget,
                                      int free2D, int freeCube) {
    struct Candidate {
        float score;
        int light;
    };
    std::vector<Candidate> candidates;
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const Light& light = scene.lights[i];
        if (!light.shadow.enabled || light.type == LightType::Directional) continue;
        const asset::Bounds reach{light.position - glm::vec3(light.range), light.position + glm::vec3(light.range)};
        if (!boundsTouch(viewProjection, reach)) continue;  // lights nothing the camera sees
        const float d = glm::length(light.position - eye), r = std::max(light.range, 1e-6f);
        const float score = d <= r ? 2.0f - d / r : (r / d) * (r / d);
        candidates.push_back({score, static_cast<int>(i)});
    }
    std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) { return a.score > b.score; });
    std::vector<int> chosen;
    for (const Candidate& c : candidates) {
        int& pool = usesCubeMap(scene.lights[static_cast<std::size_t>(c.light)]) ? freeCube : free2D;
        if (static_cast<int>(chosen.size()) < budget && pool > 0) {
            chosen.push_back(c.light);
            --pool;
        }
    }
    return chosen;
}

}  // namespace tessera::render
