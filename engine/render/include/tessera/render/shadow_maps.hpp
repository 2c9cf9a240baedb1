#pragma once
// Shadow maps for every shadow-casting light: an orthographic 2D map for directional lights, a 2D
// perspective map for spots whose cone fits one frustum, a cube map for point lights and wide spots.
// Cube maps render in one pass (layered geometry stage or instanced gl_Layer) or six passes.
#include <array>
#include <vector>

#include <glm/glm.hpp>

#include "tessera/asset/mesh_data.hpp"
#include "tessera/gl/objects.hpp"
#include "tessera/render/blocks.hpp"
#include "tessera/render/render_world.hpp"
#include "tessera/render/shadow_layout.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::render {

class SceneDrawer;
struct RenderObject;

enum class CubeMethod { Geometry, Instanced, SixPass };
[[nodiscard]] const char* cubeMethodName(CubeMethod method);

// One light's map: a layer of the shared 2D depth array (one per cascade for cascaded directional lights),
// or six layers of the shared cube-map array. Arrays (not one texture per light) keep the lighting shader
// free of dynamically indexed sampler arrays, which llvmpipe expands into a switch per tap (and LLVM 15
// crashed compiling with PCF loops).
struct ShadowSlot {
    int lightIndex = -1;           // the light it holds this frame; -1: a budget slot no light was given
    ShadowPool pool = ShadowPool::Own;
    bool cube = false;
    int size = 0;
    int layer = 0;                 // 2D: first array layer (cascade c is layer + c); cube: cube index (first layer = 6 * layer)
    int cascades = 1;              // 2D maps: 1, or the directional light's cascade count
    int firstCascade = -1;         // cascaded: first entry in LightsBlock::cascades
    gl::Framebuffer target;        // cube: the whole array, layered (gl_Layer = 6 * layer + face)
    std::array<gl::Framebuffer, describe::kMaxCascades> layers;  // 2D: one target per cascade
    std::array<gl::Framebuffer, 6> faces;  // six-pass fallback: one layer each
    std::array<glm::mat4, describe::kMaxCascades> viewProjection{};  // 2D, per cascade
    std::array<glm::vec4, describe::kMaxCascades> cascadeInfo{};     // CascadeData::info
    std::array<glm::mat4, 6> faceViewProjection{};
    float farPlane = 1.0f;
    float texelWorld = 0.0f;  // world size of a texel: ortho metres; spot per metre of depth; cube per metre of the major axis
    float depthBias = 0.0f;   // metres (the scene/1 bias converted where the light uses one)
    std::array<std::size_t, describe::kMaxCascades> cacheKey{};  // hash of the light, its casters and the map's matrix; 0 = never rendered
    int renders = 0;          // maps (cascades) rendered so far
};

struct ShadowStats {
    int shadowed = 0;       // point and spot lights given a map this frame
    int overBudget = 0;     // point and spot lights that want one but were left unshadowed (beyond the budget)
    int mapsRendered = 0;
    int mapsCached = 0;
    int draws = 0;
    std::vector<PassCounters> passes;  // per light whose map was rendered: its views' objects (summed over cascades / faces)
};

class ShadowMaps {
public:
    ShadowMaps();
    // Allocates maps for the scene's shadow-casting lights: one per directional light, and pools of at most
    // budget() spot maps and budget() cube maps that point and spot lights are given each frame.
    void configure(const describe::SceneDesc& scene, bool viewportLayerSupported);
    // Point and spot lights shadowed per frame (the pipeline's `lighting.shadow_budget`); configure() after a change.
    void setBudget(int lights) { mBudget = std::max(0, lights); }
    [[nodiscard]] int budget() const { return mBudget; }
    // Gives the budget's slots to the point and spot lights that matter most for this camera (chooseShadowedLights
    // in shadow_layout.hpp). A light keeps the slot it had (and so its cached map) while it stays chosen.
    void assignBudget(const describe::SceneDesc& scene, const FrameBlock& camera);
    // Renders the maps that are out of date (assignBudget first). Returns what was done.
    ShadowStats render(SceneDrawer& drawer, const std::vector<RenderObject>& objects, const describe::SceneDesc& scene, float time);
    // Fills the shadow part of each shadowed light's data (slot, kind, matrices, bias) and the cascades.
    void describe(const describe::SceneDesc& scene, std::vector<LightData>& lights, LightsBlock& block) const;
    // The lights that have a map this frame (scene indices, in slot order).
    [[nodiscard]] std::vector<int> shadowedLights() const;

    [[nodiscard]] const std::vector<ShadowSlot>& slots() const { return mSlots; }
    // The depth arrays to bind (a 1-layer placeholder when no light needs one).
    [[nodiscard]] const gl::Texture& maps2D() const { return mMaps2D; }
    [[nodiscard]] const gl::Texture& mapsCube() const { return mMapsCube; }
    // Method used for cube maps of lights with method `auto`; the default comes from measurements
    // (docs/benchmarks.md) and can be overridden globally (bench --set shadow.cube_method=...).
    void setDefaultCubeMethod(CubeMethod method) { mDefaultMethod = method; }
    [[nodiscard]] CubeMethod defaultCubeMethod() const { return mDefaultMethod; }
    void setCaching(bool on) { mCaching = on; }
    [[nodiscard]] bool caching() const { return mCaching; }
    void invalidate();
    [[nodiscard]] bool viewportLayerSupported() const { return mViewportLayer; }

private:
    CubeMethod methodFor(const describe::Light& light) const;
    std::size_t drawHash(const effect::Material& material, describe::PassKind pass);
    // The hash of what `slot`'s map of `light` holds this frame (its cache key before the cascade's matrix).
    std::size_t contentKey(const ShadowSlot& slot, const describe::Light& light, const std::vector<RenderObject>& objects, float time,
                           const FrameBlock& camera);
    // The 2D maps' matrices for this frame (cascades follow the camera, snapped to whole texels).
    void place2D(ShadowSlot& slot, const describe::Light& light, const asset::Bounds& casterBounds, const FrameBlock& camera) const;
    void render2D(ShadowSlot& slot, int cascade, SceneDrawer& drawer, PassCounters& counters);
    void renderCube(ShadowSlot& slot, SceneDrawer& drawer, const std::vector<RenderObject>& objects, const describe::Light& light,
                    PassCounters& counters);
    std::vector<ShadowSlot> mSlots;
    std::vector<std::size_t> mDrawHashes, mCasterKeys;  // render()'s per-frame tables, kept for their storage
    int mBudget = 16;
    int mOverBudget = 0;
    gl::Texture mMaps2D;
    gl::Texture mMapsCube;
    CubeMethod mDefaultMethod = CubeMethod::Geometry;
    bool mViewportLayer = false;
    bool mCaching = true;
};

}  // namespace tessera::render

namespace tessera {
template <>
struct EnumNames<render::CubeMethod> {
    static constexpr std::array<std::string_view, 3> kNames{"geometry", "instanced", "six_pass"};
};
}  // namespace tessera
