#pragma once
// The shadow layout's rules as pure functions of the scene description (no GL): which kind of map a light
// takes, when an edit of a light must lay the maps out again, the cascades' split distances, and which point and
// spot lights the budget shadows for a view. ShadowMaps applies them and RenderScene::setLight asks them, so an
// editor never keeps a rule of its own (tests/unit/render/shadow_layout_test.cpp checks each without a context).
#include <array>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/describe/scene_desc.hpp"

namespace tessera::render {

// Where a shadow slot's map comes from: a directional light's own (its cascades), or a budget pool shared by the
// point and spot lights chosen this frame (spots in the 2D array, points and wide spots in the cube array).
enum class ShadowPool : std::uint8_t { Own, Spot2D, Cube };

// Spots whose full cone is at most this fit one perspective frustum with margin; wider ones use a cube map.
inline constexpr float kMaxSpot2DAngle = 100.0f;

// A point light, or a spot wider than kMaxSpot2DAngle: drawn into a cube map.
[[nodiscard]] bool usesCubeMap(const describe::Light& light);
// The pool a shadowed light draws from.
[[nodiscard]] ShadowPool shadowPoolFor(const describe::Light& light);
// True when replacing `before` by `after` changes what ShadowMaps::configure lays out: shadows switched, another
// kind of light or of map (a spot's cone across kMaxSpot2DAngle), another map size or cascade count.
[[nodiscard]] bool shadowLayoutChanged(const describe::Light& before, const describe::Light& after);

// Split distances of `count` cascades from `near` to `far`: `lambda` between uniform (0) and logarithmic (1);
// entries 0 and `count` are exactly near and far.
[[nodiscard]] std::array<float, describe::kMaxCascades + 1> cascadeSplits(int count, float near, float far, float lambda);

// The point and spot lights the budget shadows for a camera (scene indices, in the order chosen): lights whose
// reach (the box of their range) the view does not touch get none; the rest rank by how much of the view their
// range covers, (range / distance)^2, or 2 - distance / range with the camera inside it; ties by scene order.
// Each takes a free slot of its pool (`free2D`, `freeCube`) while fewer than `budget` are chosen.
[[nodiscard]] std::vector<int> chooseShadowedLights(const describe::SceneDesc& scene, const glm::mat4& viewProjection, const glm::vec3& eye,
                                                    int budget, int free2D, int freeCube);
// How many point and spot lights want a shadow map (chosen or not).
[[nodiscard]] int lightsWantingShadowMaps(const describe::SceneDesc& scene);

}  // namespace tessera::render
