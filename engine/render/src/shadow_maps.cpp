#include "tessera/render/shadow_maps.hpp"

#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/render/renderer.hpp"

namespace tessera::render {

const char* cubeMethodName(CubeMethod method) {
    switch (method) {
        case CubeMethod::Geometry: return "geometry";
        case CubeMethod::Instanced: return "instanced";
        case CubeMethod::SixPass: return "six_pass";
    }
    return "geometry";
}

namespace {

// Spots whose full cone is at most this fit one perspective frustum with margin; wider ones use a cube.
constexpr float kMaxSpot2DAngle = 100.0f;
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
    const float one = 1.0f;
    glClearTexImage(t.id(), 0, GL_DEPTH_COMPONENT, GL_FLOAT, &one);
    return t;
}

// GL cube map face orientation (OpenGL spec table 8.19).
std::array<glm::mat4, 6> cubeFaceViews(glm::vec3 p) {
    return {glm::lookAt(p, p + glm::vec3(1, 0, 0), glm::vec3(0, -1, 0)),  glm::lookAt(p, p + glm::vec3(-1, 0, 0), glm::vec3(0, -1, 0)),
            glm::lookAt(p, p + glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)),   glm::lookAt(p, p + glm::vec3(0, -1, 0), glm::vec3(0, 0, -1)),
            glm::lookAt(p, p + glm::vec3(0, 0, 1), glm::vec3(0, -1, 0)),  glm::lookAt(p, p + glm::vec3(0, 0, -1), glm::vec3(0, -1, 0))};
}

glm::vec3 upFor(glm::vec3 direction) { return std::abs(direction.y) > 0.99f ? glm::vec3(0, 0, 1) : glm::vec3(0, 1, 0); }

// Conservative: false only when all 8 corners lie outside one clip plane.
bool boundsTouch(const glm::mat4& viewProjection, const asset::Bounds& b) {
    int outside[6] = {};
    for (int i = 0; i < 8; ++i) {
        const glm::vec4 c = viewProjection * glm::vec4((i & 1) ? b.max.x : b.min.x, (i & 2) ? b.max.y : b.min.y, (i & 4) ? b.max.z : b.min.z, 1.0f);
        outside[0] += c.x < -c.w;
        outside[1] += c.x > c.w;
        outside[2] += c.y < -c.w;
        outside[3] += c.y > c.w;
        outside[4] += c.z < -c.w;
        outside[5] += c.z > c.w;
    }
    for (int o : outside)
        if (o == 8) return false;
    return true;
}

bool withinRange(const scene::Light& light, const asset::Bounds& b) {
    if (light.type == scene::LightType::Directional) return true;
    const glm::vec3 closest = glm::clamp(light.position, b.min, b.max);
    return glm::length(closest - light.position) <= light.range;
}

void hashCombine(std::size_t& seed, std::size_t value) { seed ^= value + 0x9e3779b97f4a7c15ull + (seed << 6) + (seed >> 2); }
void hashFloats(std::size_t& seed, const float* data, std::size_t count) {
    for (std::size_t i = 0; i < count; ++i) hashCombine(seed, std::hash<float>{}(data[i]));
}

}  // namespace

ShadowMaps::ShadowMaps()
    : mMaps2D(depthTexture("shadow maps 2D (none)", GL_TEXTURE_2D_ARRAY, 1, 1)),
      mMapsCube(depthTexture("shadow maps cube (none)", GL_TEXTURE_CUBE_MAP_ARRAY, 1, 1)) {}

bool ShadowMaps::usesCube(const scene::Light& light) {
    if (light.type == scene::LightType::Point) return true;
    return light.type == scene::LightType::Spot && light.outerAngleDegrees > kMaxSpot2DAngle;
}

void ShadowMaps::configure(const scene::SceneDesc& scene, bool viewportLayerSupported) {
    mViewportLayer = viewportLayerSupported;
    mSlots.clear();
    int count2D = 0, countCube = 0, size2D = 1, sizeCube = 1;
    for (std::size_t i = 0; i < scene.lights.size() && i < scene::kMaxLights; ++i) {
        const scene::Light& light = scene.lights[i];
        if (!light.shadow.enabled) continue;
        ShadowSlot slot;
        slot.lightIndex = static_cast<int>(i);
        slot.cube = usesCube(light);
        slot.layer = slot.cube ? countCube++ : count2D++;
        (slot.cube ? sizeCube : size2D) = std::max(slot.cube ? sizeCube : size2D, light.shadow.size);
        mSlots.push_back(std::move(slot));
    }
    // Maps of one kind share a size: the largest any light of that kind asks for.
    mMaps2D = depthTexture("shadow maps 2D", GL_TEXTURE_2D_ARRAY, count2D ? size2D : 1, std::max(1, count2D));
    mMapsCube = depthTexture("shadow maps cube", GL_TEXTURE_CUBE_MAP_ARRAY, countCube ? sizeCube : 1, std::max(1, countCube));
    for (ShadowSlot& slot : mSlots) {
        const std::string label = "shadow " + scene.lights[static_cast<std::size_t>(slot.lightIndex)].name;
        slot.size = slot.cube ? sizeCube : size2D;
        slot.target = gl::Framebuffer(label);
        if (slot.cube) slot.target.attach(GL_DEPTH_ATTACHMENT, mMapsCube);
        else slot.target.attachLayer(GL_DEPTH_ATTACHMENT, mMaps2D, 0, slot.layer);
        slot.target.drawBuffers({});
        if (!slot.cube) continue;
        for (int face = 0; face < 6; ++face) {
            gl::Framebuffer& f = slot.faces[static_cast<std::size_t>(face)];
            f = gl::Framebuffer(label + " face " + std::to_string(face));
            f.attachLayer(GL_DEPTH_ATTACHMENT, mMapsCube, 0, slot.layer * 6 + face);
            f.drawBuffers({});
        }
    }
}

void ShadowMaps::invalidate() {
    for (ShadowSlot& s : mSlots) s.cacheKey = 0;
}

CubeMethod ShadowMaps::methodFor(const scene::Light& light) const {
    CubeMethod m = mDefaultMethod;
    switch (light.shadow.method) {
        case scene::CubeShadowMethod::Auto: break;
        case scene::CubeShadowMethod::Geometry: m = CubeMethod::Geometry; break;
        case scene::CubeShadowMethod::Instanced: m = CubeMethod::Instanced; break;
        case scene::CubeShadowMethod::SixPass: m = CubeMethod::SixPass; break;
    }
    if (m == CubeMethod::Instanced && !mViewportLayer) m = CubeMethod::Geometry;
    return m;
}

void ShadowMaps::describe(const scene::SceneDesc& scene, std::array<LightData, scene::kMaxLights>& lights) const {
    for (const ShadowSlot& s : mSlots) {
        const scene::Light& light = scene.lights[static_cast<std::size_t>(s.lightIndex)];
        LightData& data = lights[static_cast<std::size_t>(s.lightIndex)];
        data.spot.z = static_cast<float>(s.layer);
        data.spot.w = s.cube ? 1.0f : 0.0f;
        data.shadowParams = {light.shadow.bias, static_cast<float>(light.shadow.pcfRadius), 1.0f / static_cast<float>(s.size), s.farPlane};
        data.shadowMatrix = s.viewProjection;
    }
}

ShadowStats ShadowMaps::render(Renderer& renderer, const std::vector<RenderObject>& objects, const scene::SceneDesc& scene, float time) {
    ShadowStats stats;
    asset::Bounds sceneBounds{glm::vec3(1e30f), glm::vec3(-1e30f)};
    for (const RenderObject& o : objects) {
        if (!o.castShadows) continue;
        sceneBounds.min = glm::min(sceneBounds.min, o.worldBounds.min);
        sceneBounds.max = glm::max(sceneBounds.max, o.worldBounds.max);
    }
    for (ShadowSlot& slot : mSlots) {
        const scene::Light& light = scene.lights[static_cast<std::size_t>(slot.lightIndex)];
        std::size_t key = 1469598103934665603ull;
        hashFloats(key, &light.position.x, 3);
        hashFloats(key, &light.direction.x, 3);
        hashFloats(key, &light.range, 1);
        hashFloats(key, &light.outerAngleDegrees, 1);
        hashFloats(key, &light.shadow.bias, 1);
        hashFloats(key, &light.shadow.slopeBias, 1);
        hashFloats(key, &light.shadow.extent, 1);
        hashCombine(key, static_cast<std::size_t>(methodFor(light)));
        bool animated = false;
        for (const RenderObject& o : objects) {
            if (!o.castShadows || !withinRange(light, o.worldBounds)) continue;
            hashFloats(key, &o.model[0][0], 16);
            hashCombine(key, reinterpret_cast<std::size_t>(o.material));
            animated = animated || o.animated;
        }
        if (animated) hashFloats(key, &time, 1);  // animated casters: re-render every frame they move
        if (mCaching && key == slot.cacheKey) {
            ++stats.mapsCached;
            continue;
        }
        renderSlot(slot, renderer, objects, light, sceneBounds, stats);
        slot.cacheKey = key;
        ++slot.renders;
        ++stats.mapsRendered;
    }
    return stats;
}

void ShadowMaps::renderSlot(ShadowSlot& slot, Renderer& renderer, const std::vector<RenderObject>& objects, const scene::Light& light,
                            const asset::Bounds& sceneBounds, ShadowStats& stats) {
    gl::DebugGroup group("shadow " + light.name);
    gl::StateTracker& state = renderer.state();
    renderer.setShadowSlopeBias(light.shadow.slopeBias);
    FrameBlock frame;
    frame.clip = {kNearPlane, light.range, 1.0f, 0.0f};
    frame.viewport = {static_cast<float>(slot.size), static_cast<float>(slot.size), 1.0f / static_cast<float>(slot.size),
                      1.0f / static_cast<float>(slot.size)};
    // Keep the main camera's position: tessellation factors then match the view, so displaced geometry
    // casts the shadow of exactly what the camera sees.
    frame.cameraPosition = renderer.cameraFrameBlock().cameraPosition;
    frame.cameraViewProjection = renderer.cameraFrameBlock().cameraViewProjection;
    frame.cameraViewport = renderer.cameraFrameBlock().cameraViewport;
    state.viewport(0, 0, slot.size, slot.size);
    gl::RenderState open;
    open.colorWrite = false;
    open.depthWrite = true;
    const float one = 1.0f;

    if (!slot.cube) {
        glm::mat4 view, projection;
        if (light.type == scene::LightType::Directional) {
            const glm::vec3 center = (sceneBounds.min + sceneBounds.max) * 0.5f;
            const float radius = light.shadow.extent > 0.0f ? light.shadow.extent : glm::length(sceneBounds.max - sceneBounds.min) * 0.5f;
            view = glm::lookAt(center - light.direction * radius * 2.0f, center, upFor(light.direction));
            projection = glm::ortho(-radius, radius, -radius, radius, 0.01f, radius * 4.0f);
            slot.farPlane = radius * 4.0f;
        } else {
            view = glm::lookAt(light.position, light.position + light.direction, upFor(light.direction));
            projection = glm::perspective(glm::radians(light.outerAngleDegrees + 4.0f), 1.0f, kNearPlane, light.range);
            slot.farPlane = light.range;
        }
        slot.viewProjection = projection * view;
        frame.view = view;
        frame.projection = projection;
        frame.viewProjection = slot.viewProjection;
        frame.inverseViewProjection = glm::inverse(slot.viewProjection);
        renderer.setFrameBlock(frame);
        state.bindFramebuffer(slot.target.id());
        state.apply(open);
        glClearNamedFramebufferfv(slot.target.id(), GL_DEPTH, 0, &one);
        for (const RenderObject& o : objects) {
            if (!o.castShadows || !boundsTouch(slot.viewProjection, o.worldBounds)) continue;
            renderer.drawObject(o, effect::PassKind::Shadow, 1, false);
            ++stats.draws;
        }
        return;
    }

    slot.farPlane = light.range;
    const glm::mat4 projection = glm::perspective(glm::radians(90.0f), 1.0f, kNearPlane, light.range);
    const auto views = cubeFaceViews(light.position);
    ShadowBlock block;
    for (int f = 0; f < 6; ++f) {
        slot.faceViewProjection[static_cast<std::size_t>(f)] = projection * views[static_cast<std::size_t>(f)];
        block.faceViewProjection[f] = slot.faceViewProjection[static_cast<std::size_t>(f)];
    }
    block.lightPositionFar = glm::vec4(light.position, light.range);
    frame.projection = projection;
    frame.view = views[0];
    frame.viewProjection = block.faceViewProjection[0];
    renderer.setFrameBlock(frame);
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
            glClearNamedFramebufferfv(fbo.id(), GL_DEPTH, 0, &one);
            block.faceInfo = {f, 1 << f, slot.layer * 6, 0};
            renderer.setShadowBlock(block);
            for (const RenderObject& o : objects) {
                if (!o.castShadows || !(facesOf(o) & (1 << f))) continue;
                renderer.drawObject(o, effect::PassKind::ShadowCubeFace, 1, false);
                ++stats.draws;
            }
        }
        return;
    }
    state.bindFramebuffer(slot.target.id());
    state.apply(open);
    // The layered attachment spans every cube of the array: clear only this light's six layers.
    glClearTexSubImage(mMapsCube.id(), 0, 0, 0, slot.layer * 6, slot.size, slot.size, 6, GL_DEPTH_COMPONENT, GL_FLOAT, &one);
    for (const RenderObject& o : objects) {
        if (!o.castShadows) continue;
        const int mask = facesOf(o);
        if (mask == 0) continue;
        block.faceInfo = {0, mask, slot.layer * 6, 0};
        int instances = 0;
        for (int f = 0; f < 6; ++f)
            if (mask & (1 << f)) {
                block.faceList[instances / 4][instances % 4] = f;
                ++instances;
            }
        renderer.setShadowBlock(block);
        if (method == CubeMethod::Instanced) renderer.drawObject(o, effect::PassKind::ShadowCubeInstanced, instances, false);
        else renderer.drawObject(o, effect::PassKind::ShadowCube, 1, false);
        ++stats.draws;
    }
}

}  // namespace tessera::render
