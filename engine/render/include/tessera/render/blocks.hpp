#pragma once
// std140 mirrors of the engine's uniform blocks in shaders/include/tessera/{frame,lights,object,shadow}.glsl.
// Only vec4/mat4 members, so C++ and std140 layouts agree by construction (checked by static_asserts and
// by a GL test that compares with reflected offsets).
#include <glm/glm.hpp>

#include "tessera/describe/scene_desc.hpp"

namespace tessera::render {

struct FrameBlock {
    glm::mat4 view{1.0f};
    glm::mat4 projection{1.0f};
    glm::mat4 viewProjection{1.0f};
    glm::mat4 inverseViewProjection{1.0f};
    // The main camera, also in shadow passes: tessellation factors computed from it match the view exactly. Never
    // jittered (temporal anti-aliasing), so they do not change from frame to frame either.
    glm::mat4 cameraViewProjection{1.0f};
    glm::vec4 cameraPosition{0.0f};  // xyz, w = time in seconds
    glm::vec4 viewport{1.0f};        // width, height, 1/width, 1/height of the target drawn now
    glm::vec4 cameraViewport{1.0f};  // the same for the main camera's view
    glm::vec4 clip{0.1f, 500.0f, 0.0f, 0.0f};  // near, far, pass (0 forward, 1 shadow), unused
    // Temporal anti-aliasing (PipelineDesc::jitterIf): the main camera's last frame, unjittered (the current frame's
    // without a last one), and this frame's jitter.
    glm::mat4 previousViewProjection{1.0f};
    // xy: the projection's offset this frame in NDC (0 unjittered); z: frames the history holds (0: none, it starts
    // again, e.g. after a resize), w: unused
    glm::vec4 temporal{0.0f};
};
static_assert(sizeof(FrameBlock) == 6 * 64 + 5 * 16);

struct LightData {
    glm::vec4 positionType{0.0f};     // xyz position, w type (0 directional, 1 point, 2 spot)
    glm::vec4 directionRange{0.0f};   // xyz direction the light points to, w range
    glm::vec4 colorPower{0.0f};       // rgb colour, w power
    glm::vec4 attenuation{1, 0, 0, 0};  // constant, linear, quadratic, unused
    glm::vec4 spot{0.0f};             // cos(inner), cos(outer), shadow slot (-1 none), shadow kind (0 2D, 1 cube)
    glm::vec4 shadowParams{0.0f};     // depth bias (m), pcf radius, 1 / map size, far plane (cube)
    // normal bias (texels); world size of a texel (ortho: metres; spot: per metre of depth; cube: per metre of
    // the major axis); cascade count (0: no cascades); first cascade in LightsBlock::cascades
    glm::vec4 shadowBias{0.0f};
    glm::mat4 shadowMatrix{1.0f};     // world -> shadow clip (2D maps)
};
static_assert(sizeof(LightData) == 7 * 16 + 64);

struct CascadeData {
    glm::mat4 matrix{1.0f};  // world -> shadow clip
    glm::vec4 info{0.0f};    // far end (view depth), world size of a texel, view depth where blending starts, array layer
};

// Lighting method values of LightsBlock::count.z (shaders/include/tessera/lights.glsl TESSERA_LIGHTING_*).
inline constexpr int kLightingReference = 0;
inline constexpr int kLightingClustered = 1;

// The lights themselves (LightData) live in a storage buffer (light_clusters.hpp); this block holds what every
// lit pixel reads besides them.
struct LightsBlock {
    glm::ivec4 count{0};             // x: lights, y: directional lights, z: method (kLighting*), w: cluster capacity
    glm::ivec4 directional[2]{};     // indices of the directional lights (describe::kMaxDirectionalLights), 4 per vector
    glm::ivec4 clusterGrid{1, 1, 1, 1};  // tiles across, tiles down, depth slices, clusters
    glm::vec4 clusterDepth{0.1f, 500.0f, 1.0f, 0.0f};  // near, far, slices / log(far / near), unused
    glm::mat4 clusterView{1.0f};     // the camera the clusters were built for
    glm::mat4 clusterProjection{1.0f};
    glm::mat4 clusterInverseProjection{1.0f};
    glm::vec4 ambient{0.0f};
    CascadeData cascades[describe::kMaxCascadeSlots];
    glm::vec4 environment{0.0f};  // x: the prefiltered map's last level (perceptual roughness 1), w: 1 when there is one
    glm::vec4 environmentSH[9]{};  // irradiance E(n) = sum of rgb * Y_i(n), real spherical harmonics of bands 0-2
    glm::vec4 sun{0.0f, 1.0f, 0.0f, 2.0f};  // xyz towards the sun the sky follows, w: cos of its disc's radius (> 1: no disc)
    glm::vec4 sunRadiance{0.0f};            // rgb: radiance of the disc
    glm::vec4 fog{0.0f};       // density per metre at height y, 1 / falloff (0: uniform), w: 1 when on (describe::Fog)
    glm::vec4 fogColor{0.0f};  // rgb: tint of the light it scatters
};
static_assert(describe::kMaxDirectionalLights <= 8);

struct ObjectBlock {
    glm::mat4 model{1.0f};
    glm::mat4 normalMatrix{1.0f};
    // x: the object's first joint matrix (skinned), y: its first active morph target entry, z: how many are active
    // (morphed meshes; shaders/include/tessera/object.glsl)
    glm::uvec4 deform{0};
    // World now -> world in the last frame (temporal anti-aliasing's motion pass): the last frame's model times the
    // inverse of this one; identity for an object that did not move.
    glm::mat4 motion{1.0f};
};

// One morph target's displacement of one vertex (RenderScene::morphDeltas): position, normal, tangent (xyz), both
// texture coordinate sets (xy: TEXCOORD_0, zw: TEXCOORD_1) and the vertex colour. 80 bytes a vertex per target.
struct MorphDelta {
    glm::vec4 position{0.0f};
    glm::vec4 normal{0.0f};
    glm::vec4 tangent{0.0f};
    glm::vec4 uv{0.0f};
    glm::vec4 color{0.0f};
};

struct ShadowBlock {
    glm::mat4 faceViewProjection[6];
    glm::vec4 lightPositionFar{0.0f};  // xyz light position, w far plane
    glm::ivec4 faceInfo{0};            // x: face of a six-pass draw, y: mask of faces to emit, z: first array layer
    glm::ivec4 faceList[2]{};          // instanced: face for each instance, packed 4 per vector
    glm::vec4 bias{0.0f};              // x: slope bias, y: 2 / map size (a texel per metre of the major axis)
};

}  // namespace tessera::render
