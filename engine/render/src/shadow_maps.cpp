#include "tessera/render/shadow_maps.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/core/hash.hpp"
#include "tessera/render/gpu_mesh.hpp"
#include "tessera/render/render_object.hpp"
#include "tessera/render/scene_drawer.hpp"

namespace tessera::render {

using namespace describe;  // the descriptions this module builds from

const char* cubeMethodName(CubeMethod method) { return enumName(method).data(); }

namespace {

constexpr float kNearPlane = 0.05f;

gl::Texture depthTexture(const std::string& label, GLenum target, int size, int layers) {
    gl::Texture t(label, target, GL_DEPTH_COMPONENT32F, size, size, 1, std::max(1, layers));
    t.parameter(GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    t.parameter(GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    t.parameter(GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    t.parameter(GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    t.parameter(GL_TEXTURE_WRAP_R, GL_CLAMP_TO_EDGE);
    t.parameter(GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
    t.parameter(GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
    t.clear(1.0f);
    return t;
}

// GL cube map face orientation (OpenGL spec table 8.19).
std::array<glm::mat4, 6> cubeFaceViews(glm::vec3 p) {
    return {glm::lookAt(p, p + glm::vec3(1, 0, 0), glm::vec3(0, -1, 0)),  glm::lookAt(p, p + glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0)),
            glm::lookAt(p, p + glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)),   glm::lookAt(p, p + glm::vec3(0, -1, 0), glm::vec3(0, 0, -1)),
            glm::lookAt(p, p + glm::vec3(0, 0, 1), glm::vec3(0, -1, 0)),  glm::lookAt(p, p + glm::vec3(0, 0, -1), glm::vec3(0, -1, 0))};
}

glm::vec3 upFor(glm::vec3 direction) { return std::abs(direction.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0); }

bool withinRange(const describe::Light& light, const asset::Bounds& b) {
    if (light.type == describe::LightType::Directional) return true;
    const glm::vec3 closest = glm::clamp(light.position, b.min, b.max);
    return glm::length(closest - light.position) <= light.range;
}

describe::PassKind cubePass(CubeMethod method) {
    switch (method) {
        case CubeMethod::Geometry: return describe::PassKind::ShadowCube;
        case CubeMethod::Instanced: return describe::PassKind::ShadowCubeInstanced;
        case CubeMethod::SixPass: return describe::PassKind::ShadowCubeFace;
    }
    return describe::PassKind::ShadowCube;
}

// The smallest sphere around the camera frustum between view depths n and f (centre on the view axis, as a
// view depth, and radius). It depends only on the projection, so it does not change while the camera turns.
glm::vec2 sliceSphere(float n, float f, float tanX, float tanY) {
    const float k2 = tanX * tanX + tanY * tanY;
    const float a2 = n * n * k2, b2 = f * f * k2;
    const float z = std::clamp(((f * f + b2) - (n * n + a2)) / (2.0f * (f - n)), n, f);
    const float r = std::sqrt(std::max((z - n) * (z - n) + a2, (f - z) * (f - z) + b2));
    return {z, r};
}

}  // namespace

ShadowMaps::ShadowMaps()
    : mMaps2D(depthTexture("shadow maps 2D (none)", GL_TEXTURE_2D_ARRAY, 1, 1)),
      mMapsCube(depthTexture("shadow maps cube (none)", GL_TEXTURE_CUBE_MAP_ARRAY, 1, 1)) {}

void ShadowMaps::configure(const describe::SceneDesc& scene, bool viewportLayerSupported) {
    mViewportLayer = viewportLayerSupported;
    mSlots.clear();
    int count2D = 0, countCube = 0, size2D = 1, sizeCube = 1, cascadeTotal = 0, wanting2D = 0, wantingCube = 0;
    // Directional lights: a map (or cascades) of their own.
    for (std::size_t i = 0; i < scene.lights.size(); ++i) {
        const describe::Light& light = scene.lights[i];
        if (!light.shadow.enabled) continue;
        if (light.type != describe::LightType::Directional) {
            const bool cube = usesCubeMap(light);
            (cube ? wantingCube : wanting2D) += 1;
            (cube ? sizeCube : size2D) = std::max(cube ? sizeCube : size2D, light.shadow.size);
            continue;
        }
        ShadowSlot slot;
        slot.lightIndex = static_cast<int>(i);
        slot.cascades = light.shadow.cascades;
        // The loader keeps a scene's cascades within describe::kMaxCascadeSlots; an edit at run time that goes
        // beyond (the bench's --set, the light editor) falls back to one fitted map for this light.
        if (slot.cascades > 1 && cascadeTotal + slot.cascades > describe::kMaxCascadeSlots) slot.cascades = 1;
        if (slot.cascades > 1) cascadeTotal += slot.cascades;
        slot.layer = count2D;
        count2D += slot.cascades;
        size2D = std::max(size2D, light.shadow.size);
        mSlots.push_back(std::move(slot));
    }
    // Point and spot lights: budget pools, given out per frame (assignBudget).
    for (int k = 0; k < std::min(mBudget, wanting2D); ++k) {
        ShadowSlot slot;
        slot.pool = ShadowPool::Spot2D;
        slot.layer = count2D++;
        mSlots.push_back(std::move(slot));
    }
    for (int k = 0; k < std::min(mBudget, wantingCube); ++k) {
        ShadowSlot slot;
        slot.pool = ShadowPool::Cube;
        slot.cube = true;
        slot.layer = countCube++;
        mSlots.push_back(std::move(slot));
    }
    // Maps of one kind share a size: the largest any light of that kind asks for.
    mMaps2D = depthTexture("shadow maps 2D", GL_TEXTURE_2D_ARRAY, count2D ? size2D : 1, std::max(1, count2D));
    mMapsCube = depthTexture("shadow maps cube", GL_TEXTURE_CUBE_MAP_ARRAY, countCube ? sizeCube : 1, std::max(1, countCube));
    int cascadeSlots = 0;
    for (ShadowSlot& slot : mSlots) {
        const std::string label = slot.pool == ShadowPool::Own ? "shadow " + scene.lights[static_cast<std::size_t>(slot.lightIndex)].name
                                                 : std::string(slot.cube ? "shadow cube " : "shadow spot ") + std::to_string(slot.layer);
        slot.size = slot.cube ? sizeCube : size2D;
        if (!slot.cube) {
            for (int c = 0; c < slot.cascades; ++c) {
                gl::Framebuffer& f = slot.layers[static_cast<std::size_t>(c)];
                f = gl::Framebuffer(slot.cascades > 1 ? label + " cascade " + std::to_string(c) : label);
                f.attachLayer(GL_DEPTH_ATTACHMENT, mMaps2D, 0, slot.layer + c);
                f.drawBuffers({});
            }
            if (slot.cascades > 1) {
                slot.firstCascade = cascadeSlots;
                cascadeSlots += slot.cascades;
            }
            continue;
        }
        slot.target = gl::Framebuffer(label);
        slot.target.attach(GL_DEPTH_ATTACHMENT, mMapsCube);
        slot.target.drawBuffers({});
        for (int face = 0; face < 6; ++face) {
            gl::Framebuffer& f = slot.faces[static_cast<std::size_t>(face)];
            f = gl::Framebuffer(label + " face " + std::to_string(face));
            f.attachLayer(GL_DEPTH_ATTACHMENT, mMapsCube, 0, slot.layer * 6 + face);
            f.drawBuffers({});
        }
    }
}

void ShadowMaps::assignBudget(const describe::SceneDesc& scene, const FrameBlock& camera) {
    // The chosen, each with the pool of its kind; those beyond the budget (or their pool) stay unshadowed.
    int free2D = 0, freeCube = 0;
    for (const ShadowSlot& slot : mSlots) {
        free2D += slot.pool == ShadowPool::Spot2D ? 1 : 0;
        freeCube += slot.pool == ShadowPool::Cube ? 1 : 0;
    }
    const std::vector<int> chosen = chooseShadowedLights(scene, camera.viewProjection, glm::vec3(camera.cameraPosition), mBudget, free2D, freeCube);
    mOverBudget = lightsWantingShadowMaps(scene) - static_cast<int>(chosen.size());  // out of view or beyond the budget: unshadowed
    auto isChosen = [&](int light) { return std::find(chosen.begin(), chosen.end(), light) != chosen.end(); };
    // Keep slots whose light stays chosen (their cached maps stay valid); free the others.
    for (ShadowSlot& slot : mSlots)
        if (slot.pool != ShadowPool::Own && slot.lightIndex >= 0 &&
            (!isChosen(slot.lightIndex) || static_cast<std::size_t>(slot.lightIndex) >= scene.lights.size() ||
             slot.pool != shadowPoolFor(scene.lights[static_cast<std::size_t>(slot.lightIndex)])))
            slot.lightIndex = -1;
    for (int light : chosen) {
        const ShadowPool pool = shadowPoolFor(scene.lights[static_cast<std::size_t>(light)]);
        if (std::any_of(mSlots.begin(), mSlots.end(), [&](const ShadowSlot& s) { return s.pool != ShadowPool::Own && s.lightIndex == light; })) continue;
        for (ShadowSlot& slot : mSlots)
            if (slot.pool == pool && slot.lightIndex < 0) {
                slot.lightIndex = light;
                slot.cacheKey.fill(0);
                break;
            }
    }
}

std::vector<int> ShadowMaps::shadowedLights() const {
    std::vector<int> out;
    for (const ShadowSlot& s : mSlots)
        if (s.lightIndex >= 0) out.push_back(s.lightIndex);
    return out;
}

void ShadowMaps::invalidate() {
    for (ShadowSlot& s : mSlots) s.cacheKey.fill(0);
}

CubeMethod ShadowMaps::methodFor(const describe::Light& light) const {
    CubeMethod m = mDefaultMethod;
    switch (light.shadow.method) {
        case describe::CubeShadowMethod::Auto: break;
        case describe::CubeShadowMethod::Geometry: m = CubeMethod::Geometry; break;
        case describe::CubeShadowMethod::Instanced: m = CubeMethod::Instanced; break;
        case describe::CubeShadowMethod::SixPass: m = CubeMethod::SixPass; break;
    }
    if (m == CubeMethod::Instanced && !mViewportLayer) m = CubeMethod::Geometry;
    return m;
}

void ShadowMaps::describe(const describe::SceneDesc& scene, std::vector<LightData>& lights, LightsBlock& block) const {
    for (const ShadowSlot& s : mSlots) {
        if (s.lightIndex < 0 || static_cast<std::size_t>(s.lightIndex) >= lights.size()) continue;
        const describe::Light& light = scene.lights[static_cast<std::size_t>(s.lightIndex)];
        LightData& data = lights[static_cast<std::size_t>(s.lightIndex)];
        data.spot.z = static_cast<float>(s.layer);
        data.spot.w = s.cube ? 1.0f : 0.0f;
        data.shadowParams = {s.depthBias, static_cast<float>(light.shadow.pcfRadius), 1.0f / static_cast<float>(s.size), s.farPlane};
        const bool cascaded = s.firstCascade >= 0;
        data.shadowBias = {light.shadow.normalBias, s.texelWorld, cascaded ? static_cast<float>(s.cascades) : 0.0f,
                           static_cast<float>(std::max(0, s.firstCascade))};
        data.shadowMatrix = s.viewProjection[0];
        for (int c = 0; cascaded && c < s.cascades; ++c)
            block.cascades[s.firstCascade + c] = {s.viewProjection[static_cast<std::size_t>(c)], s.cascadeInfo[static_cast<std::size_t>(c)]};
    }
}

void ShadowMaps::place2D(ShadowSlot& slot, const describe::Light& light, const asset::Bounds& casterBounds, const FrameBlock& camera) const {
    const float size = static_cast<float>(slot.size);
    if (light.type == describe::LightType::Spot) {
        const float fov = glm::radians(light.outerAngleDegrees + 4.0f);
        const glm::mat4 view = glm::lookAt(light.position, light.position + light.direction, upFor(light.direction));
        const glm::mat4 projection = glm::perspective(fov, 1.0f, kNearPlane, light.range);
        slot.viewProjection[0] = projection * view;
        slot.farPlane = light.range;
        slot.texelWorld = 2.0f * std::tan(fov * 0.5f) / size;  // per metre of depth along the axis
        // scene/1 bias was window depth: d(depth)/dz = f n / ((f - n) z^2), taken at z = 1 m.
        slot.depthBias = light.shadow.legacyBias >= 0.0f ? light.shadow.legacyBias * (light.range - kNearPlane) / (light.range * kNearPlane)
                                                         : light.shadow.depthBias;
        return;
    }
    // Directional: the light looks along its direction from the origin; maps differ only in their ortho box.
    const glm::mat4 rotation = glm::lookAt(glm::vec3(0.0f), light.direction, upFor(light.direction));
    float zMin = 1e30f, zMax = -1e30f;  // light-space depth range of every caster (light looks down -z)
    for (int i = 0; i < 8; ++i) {
        const glm::vec3 corner{(i & 1) ? casterBounds.max.x : casterBounds.min.x, (i & 2) ? casterBounds.max.y : casterBounds.min.y,
                               (i & 4) ? casterBounds.max.z : casterBounds.min.z};
        const float z = (rotation * glm::vec4(corner, 1.0f)).z;
        zMin = std::min(zMin, z);
        zMax = std::max(zMax, z);
    }
    auto box = [&](int c, glm::vec3 centre, float radius, bool snap) {
        glm::vec3 ls = glm::vec3(rotation * glm::vec4(centre, 1.0f));
        const float texel = 2.0f * radius / size;
        if (snap) ls = glm::vec3(glm::floor(glm::vec2(ls) / texel) * texel, ls.z);  // whole texels: no shimmer as the camera moves
        const float near = std::min(-zMax, -ls.z - radius) - 1.0f, far = std::max(-zMin, -ls.z + radius) + 1.0f;
        slot.viewProjection[static_cast<std::size_t>(c)] = glm::ortho(ls.x - radius, ls.x + radius, ls.y - radius, ls.y + radius, near, far) * rotation;
        slot.cascadeInfo[static_cast<std::size_t>(c)].y = texel;
        slot.cascadeInfo[static_cast<std::size_t>(c)].w = static_cast<float>(slot.layer + c);
        return far - near;
    };
    const float fittedRadius = light.shadow.extent > 0.0f ? light.shadow.extent : glm::length(casterBounds.max - casterBounds.min) * 0.5f;
    float depthRange = 1.0f;
    if (slot.cascades == 1) {
        const glm::vec3 centre = (casterBounds.min + casterBounds.max) * 0.5f;
        depthRange = box(0, centre, std::max(fittedRadius, 1e-3f), false);
    } else {
        // Cascades over the camera's view: projection[0][0] = 1 / (aspect tan(fov/2)), projection[1][1] = 1 / tan(fov/2).
        const float near = camera.clip.x;
        const float far = light.shadow.cascadeDistance > 0.0f ? std::min(light.shadow.cascadeDistance, camera.clip.y) : camera.clip.y;
        const auto splits = cascadeSplits(slot.cascades, near, far, light.shadow.cascadeSplit);
        const glm::mat4 cameraToWorld = glm::inverse(camera.view);
        for (int c = 0; c < slot.cascades; ++c) {
            const float n = splits[static_cast<std::size_t>(c)], f = splits[static_cast<std::size_t>(c) + 1];
            // Each map also covers the band where the cascade before it fades into this one.
            const float covered = c == 0 ? n : n - light.shadow.cascadeBlend * (n - splits[static_cast<std::size_t>(c) - 1]);
            glm::vec2 sphere = sliceSphere(covered, f, 1.0f / camera.projection[0][0], 1.0f / camera.projection[1][1]);
            sphere.y = std::ceil(sphere.y * 64.0f) / 64.0f;  // keep float noise from changing the texel size
            const glm::vec3 centre = glm::vec3(cameraToWorld * glm::vec4(0.0f, 0.0f, -sphere.x, 1.0f));
            depthRange = box(c, centre, sphere.y, true);
            slot.cascadeInfo[static_cast<std::size_t>(c)].x = f;
            slot.cascadeInfo[static_cast<std::size_t>(c)].z = f - light.shadow.cascadeBlend * (f - n);
        }
    }
    slot.farPlane = depthRange;
    slot.texelWorld = slot.cascadeInfo[0].y;
    // scene/1 bias was depth in the old fitted ortho map, whose depth range was 4 r - 0.01 m.
    slot.depthBias = light.shadow.legacyBias >= 0.0f ? light.shadow.legacyBias * (4.0f * fittedRadius - 0.01f) : light.shadow.depthBias;
}

// What a material draws in a pass, hashed once a frame per material and pass rather than once per caster and light
// (10000 casters sharing a few materials spent ~3 ms a frame on NVIDIA in drawHash alone). Indexed by material serial
// and pass; 0 is "not hashed yet" (a hash of 0 is hashed again, harmlessly).
std::size_t ShadowMaps::drawHash(const effect::Material& material, describe::PassKind pass) {
    const std::size_t id = static_cast<std::size_t>(material.serial()) * describe::kPassKindCount + static_cast<std::size_t>(pass);
    if (id >= mDrawHashes.size()) mDrawHashes.resize(id + 1, 0u);
    if (mDrawHashes[id] == 0u) mDrawHashes[id] = material.drawHash(pass);
    return mDrawHashes[id];
}

// Everything that changes what a light's map holds: the light's placement and settings, and each caster in range:
// transform and mesh (mCasterKeys, this frame's), and what its material draws in the shadow pass (values, textures,
// program); the time when a caster is animated, the camera when one is tessellated.
std::size_t ShadowMaps::contentKey(const ShadowSlot& slot, const describe::Light& light, const std::vector<RenderObject>& objects, float time,
                                   const FrameBlock& camera) {
    const describe::PassKind pass = slot.cube ? cubePass(methodFor(light)) : describe::PassKind::Shadow;
    std::size_t key = 1469598103934665603ull;
    hashFloats(key, &light.position.x, 3);
    hashFloats(key, &light.direction.x, 3);
    hashFloats(key, &light.range, 1);
    hashFloats(key, &light.outerAngleDegrees, 1);
    hashFloats(key, &light.shadow.slopeBias, 1);
    hashCombine(key, static_cast<std::size_t>(light.type));
    hashCombine(key, static_cast<std::size_t>(pass));
    hashCombine(key, static_cast<std::size_t>(slot.lightIndex));
    bool animated = false, tessellated = false;
    for (std::size_t i = 0; i < objects.size(); ++i) {
        const RenderObject& o = objects[i];
        if (!o.casts() || !withinRange(light, o.worldBounds)) continue;
        hashCombine(key, mCasterKeys[i]);
        hashCombine(key, drawHash(*o.material, pass));
        animated = animated || o.animated;
        tessellated = tessellated || o.mesh->patches;
    }
    if (animated) hashFloats(key, &time, 1);  // animated casters: re-render every frame they move
    if (tessellated) {
        // Tessellation factors come from the main camera: the caster's shape follows it.
        hashFloats(key, &camera.cameraViewProjection[0][0], 16);
        hashFloats(key, &camera.cameraPosition.x, 3);
        hashFloats(key, &camera.cameraViewport.x, 2);
    }
    return key;
}

ShadowStats ShadowMaps::render(SceneDrawer& drawer, const std::vector<RenderObject>& objects, const describe::SceneDesc& scene, float time) {
    ShadowStats stats;
    asset::Bounds casterBounds{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const RenderObject& o : objects) {
        if (!o.casts()) continue;
        casterBounds.min = glm::min(casterBounds.min, o.worldBounds.min);
        casterBounds.max = glm::max(casterBounds.max, o.worldBounds.max);
    }
    if (casterBounds.min.x > casterBounds.max.x) casterBounds = {glm::vec3(-1.0f), glm::vec3(1.0f)};
    stats.overBudget = mOverBudget;
    mDrawHashes.clear();
    // Each caster's placement and mesh hashed once a frame, not once per light.
    std::vector<std::size_t>& casterKeys = mCasterKeys;
    casterKeys.assign(mSlots.empty() ? 0 : objects.size(), 0u);
    for (std::size_t i = 0; i < casterKeys.size(); ++i) {
        const RenderObject& o = objects[i];
        if (!o.casts()) continue;
        std::size_t k = 1469598103934665603ull;
        hashFloats(k, &o.model[0][0], 16);
        hashCombine(k, reinterpret_cast<std::size_t>(o.mesh));
        casterKeys[i] = k;
    }
    for (ShadowSlot& slot : mSlots) {
        if (slot.lightIndex < 0 || static_cast<std::size_t>(slot.lightIndex) >= scene.lights.size()) continue;
        const describe::Light& light = scene.lights[static_cast<std::size_t>(slot.lightIndex)];
        if (slot.pool != ShadowPool::Own) ++stats.shadowed;
        if (slot.cube) {
            slot.farPlane = light.range;
            slot.texelWorld = 2.0f / static_cast<float>(slot.size);
            slot.depthBias = light.shadow.legacyBias >= 0.0f ? light.shadow.legacyBias * light.range : light.shadow.depthBias;
        } else {
            place2D(slot, light, casterBounds, drawer.camera());
        }
        const std::size_t key = contentKey(slot, light, objects, time, drawer.camera());
        gl::DebugGroup group("shadow " + light.name);
        drawer.setShadowSlopeBias(light.shadow.slopeBias);
        PassCounters counters{"shadow " + light.name};
        for (int c = 0; c < (slot.cube ? 1 : slot.cascades); ++c) {
            std::size_t mapKey = key;
            if (!slot.cube) hashFloats(mapKey, &slot.viewProjection[static_cast<std::size_t>(c)][0][0], 16);
            if (mapKey == 0) mapKey = 1;
            std::size_t& cached = slot.cacheKey[static_cast<std::size_t>(c)];
            if (mCaching && mapKey == cached) {
                ++stats.mapsCached;
                continue;
            }
            if (slot.cube) renderCube(slot, drawer, objects, light, counters);
            else render2D(slot, c, drawer, counters);
            cached = mapKey;
            ++slot.renders;
            ++stats.mapsRendered;
        }
        if (counters.candidates == 0 && counters.draws == 0) counters.pass += " (cached)";
        stats.draws += counters.draws;
        stats.passes.push_back(std::move(counters));
    }
    return stats;
}

namespace {
// The frame block of a shadow pass: the light's matrices, the main camera's position (tessellation factors
// then match the view, so displaced geometry casts the shadow of exactly what the camera sees).
FrameBlock shadowFrame(const FrameBlock& camera, const ShadowSlot& slot, float far) {
    FrameBlock frame;
    frame.clip = {kNearPlane, far, 1.0f, 0.0f};
    const float size = static_cast<float>(slot.size);
    frame.viewport = {size, size, 1.0f / size, 1.0f / size};
    frame.cameraPosition = camera.cameraPosition;
    // Only the camera's: screen-space tessellation reads projection[1][1] (tessellation.glsl).
    frame.view = camera.view;
    frame.projection = camera.projection;
    frame.cameraViewProjection = camera.cameraViewProjection;
    frame.cameraViewport = camera.cameraViewport;
    return frame;
}
}  // namespace

void ShadowMaps::render2D(ShadowSlot& slot, int cascade, SceneDrawer& drawer, PassCounters& counters) {
    gl::StateTracker& state = drawer.state();
    const glm::mat4& viewProjection = slot.viewProjection[static_cast<std::size_t>(cascade)];
    FrameBlock frame = shadowFrame(drawer.camera(), slot, slot.farPlane);
    frame.viewProjection = viewProjection;
    frame.inverseViewProjection = glm::inverse(viewProjection);
    drawer.setFrameBlock(frame);
    const gl::Framebuffer& target = slot.layers[static_cast<std::size_t>(cascade)];
    state.bindFramebuffer(target.id());
    state.viewport(0, 0, slot.size, slot.size);
    gl::RasterState open;
    open.colorWrite = false;
    open.depthWrite = true;
    state.apply(open);
    target.clearDepth(1.0f);
    drawer.drawObjects(describe::PassKind::Shadow, [](const RenderObject& o) { return o.casts(); }, &viewProjection, counters);
}

void ShadowMaps::renderCube(ShadowSlot& slot, SceneDrawer& drawer, const std::vector<RenderObject>& objects, const describe::Light& light,
                            PassCounters& counters) {
    gl::StateTracker& state = drawer.state();
    state.viewport(0, 0, slot.size, slot.size);
    gl::RasterState open;
    open.colorWrite = false;
    open.depthWrite = true;
    const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, kNearPlane, light.range);
    const auto views = cubeFaceViews(light.position);
    ShadowBlock block;
    for (int f = 0; f < 6; ++f) {
        slot.faceViewProjection[static_cast<std::size_t>(f)] = projection * views[static_cast<std::size_t>(f)];
        block.faceViewProjection[f] = slot.faceViewProjection[static_cast<std::size_t>(f)];
    }
    block.lightPositionFar = glm::vec4(light.position, light.range);
    block.bias = {light.shadow.slopeBias, slot.texelWorld, 0.0f, 0.0f};
    FrameBlock frame = shadowFrame(drawer.camera(), slot, light.range);
    frame.viewProjection = block.faceViewProjection[0];
    drawer.setFrameBlock(frame);
    const CubeMethod method = methodFor(light);
    auto facesOf = [&](const RenderObject& o) {
        int mask = 0;
        for (int f = 0; f < 6; ++f)
            if (boundsTouch(block.faceViewProjection[f], o.worldBounds)) mask |= 1 << f;
        return mask;
    };
    if (method == CubeMethod::SixPass) {
        for (int f = 0; f < 6; ++f) {
            const gl::Framebuffer& fbo = slot.faces[static_cast<std::size_t>(f)];
            state.bindFramebuffer(fbo.id());
            state.apply(open);
            fbo.clearDepth(1.0f);
            block.faceInfo = {f, 1 << f, slot.layer * 6, 0};
            drawer.setShadowBlock(block);
            drawer.drawObjects(describe::PassKind::ShadowCubeFace, [](const RenderObject& o) { return o.casts(); },
                                 &block.faceViewProjection[f], counters);
        }
        return;
    }
    state.bindFramebuffer(slot.target.id());
    state.apply(open);
    // The layered attachment spans every cube of the array: clear only this light's six layers.
    mMapsCube.clearDepthLayers(slot.layer * 6, 6, 1.0f);
    // One draw per caster and face mask (the mask is in the shadow block); casters that touch no face are culled.
    const describe::PassKind pass = cubePass(method);
    for (const RenderObject& o : objects) {
        if (!o.casts()) continue;
        ++counters.candidates;
        const int mask = facesOf(o);
        if (mask == 0 && drawer.world().culling) {
            ++counters.culled;
            continue;
        }
        block.faceInfo = {0, mask == 0 ? 0x3f : mask, slot.layer * 6, 0};
        int instances = 0;
        for (int f = 0; f < 6; ++f)
            if (block.faceInfo.y & (1 << f)) {
                block.faceList[instances / 4][instances % 4] = f;
                ++instances;
            }
        drawer.setShadowBlock(block);
        const int count = method == CubeMethod::Instanced ? instances : 1;
        drawer.drawBatch({&o, drawer.world().repeat(o, count), count, -1, drawer.world().lodOf(o, glm::vec3(drawer.camera().cameraPosition))}, pass, false);
        ++counters.drawn;
        ++counters.draws;
    }
}

}  // namespace tessera::render
