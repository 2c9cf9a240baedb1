#include "tessera/describe/scene_desc.hpp"
#include "tessera/core/text.hpp"

#include <cctype>
#include <cmath>
#include <filesystem>
#include <unordered_set>
#include <sstream>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/describe/document_resolve.hpp"
#include "tessera/describe/schema_reader.hpp"

namespace tessera::describe {


glm::mat4 Camera::view() const {
    // Looking straight up or down, +Y cannot be the up vector (lookAt would divide by zero): then -Z is up on
    // screen, as a top view in every DCC tool has it.
    const glm::vec3 forward = glm::normalize(target - position);
    glm::vec3 upward = std::abs(forward.y) > 0.9999f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
    if (glm::length(up) > 0.0f && glm::length(glm::cross(forward, up)) > 1e-4f) upward = glm::normalize(up);
    return glm::lookAt(position, target, upward);
}
float Camera::focus() const { return focusDistance > 0.0f ? focusDistance : glm::length(target - position); }

float Camera::focalLengthMm() const { return 0.5f * sensorHeight / std::tan(glm::radians(fovDegrees) * 0.5f); }

float Camera::cocScale() const {
    if (focusRange > 0.0f || orthographic || aperture <= 0.0f) return 0.0f;
    const double f = focalLengthMm() * 1e-3, sensor = sensorHeight * 1e-3;
    const double s = std::max(double(focus()), 2.0 * f);  // focused nearer than twice the focal length: macro, not modelled
    return static_cast<float>(f * f / (aperture * (s - f)) / sensor);
}

namespace {
// How much taller the field must be so a frame of `composed` width / height fits a view of `aspect`.
float fitScale(float composed, float aspect) { return composed > 0.0f && aspect > 0.0f && aspect < composed ? composed / aspect : 1.0f; }
}  // namespace

float Camera::fovYDegrees(float aspect) const {
    const float scale = fitScale(aspectRatio, aspect);
    if (scale == 1.0f) return fovDegrees;
    return glm::degrees(2.0f * std::atan(std::tan(glm::radians(fovDegrees) * 0.5f) * scale));
}

glm::mat4 Camera::projection(float aspect) const {
    if (orthographic) {
        const float half = orthoHalfHeight * fitScale(aspectRatio, aspect);
        return glm::ortho(-half * aspect, half * aspect, -half, half, nearPlane, farPlane);
    }
    return glm::perspective(glm::radians(fovYDegrees(aspect)), aspect, nearPlane, farPlane);
}

glm::mat4 Transform::matrix() const {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), position);
    m = glm::rotate(m, glm::radians(rotationDegrees.y), {0, 1, 0});
    m = glm::rotate(m, glm::radians(rotationDegrees.x), {1, 0, 0});
    m = glm::rotate(m, glm::radians(rotationDegrees.z), {0, 0, 1});
    return glm::scale(m, scale);
}

const Light* SceneDesc::sun() const {
    for (const Light& l : lights)
        if (l.type == LightType::Directional && (environment.sky.sun.empty() || l.name == environment.sky.sun)) return &l;
    return nullptr;
}

glm::vec3 SceneDesc::sunDirection() const {
    const Light* l = sun();
    return l ? glm::normalize(-l->direction) : glm::normalize(glm::vec3(0.3f, 0.7f, 0.4f));
}

namespace {

// True when the value was there and read.
bool readVec3(const Node* n, glm::vec3& out, Diagnostics& d) {
    if (!n) return false;
    auto v = readFloats(*n, 3, d);
    if (v) out = {(*v)[0], (*v)[1], (*v)[2]};
    return v.has_value();
}
// A colour in linear RGB: three finite numbers, none negative (HDR values above 1 are fine); a negative one would
// subtract light, which no renderer path expects (it turned a PBR scene black or magenta).
bool readColor(const Node* n, glm::vec3& out, Diagnostics& d, const char* what) {
    if (!n) return false;
    glm::vec3 c(0.0f);
    if (!readVec3(n, c, d)) return false;
    for (int k = 0; k < 3; ++k)
        if (!std::isfinite(c[k]) || c[k] < 0.0f || c[k] > 1e6f) {
            std::ostringstream found;
            found << "[" << c.x << ", " << c.y << ", " << c.z << "]";
            d.error(n->pos(), std::string(what) + " is a colour in linear RGB: three numbers from 0 to 1e6 (above 1 for HDR), found " + found.str());
            return false;
        }
    out = c;
    return true;
}
bool readVec2(const Node* n, glm::vec2& out, Diagnostics& d) {
    if (!n) return false;
    auto v = readFloats(*n, 2, d);
    if (v) out = {(*v)[0], (*v)[1]};
    return v.has_value();
}
void readFloat(const Node* n, float& out, Diagnostics& d, float min, float max, const char* what) {
    if (!n) return;
    if (auto v = readNumber(*n, d)) {
        if (*v < min || *v > max)
            d.error(n->pos(), std::string(what) + " must be between " + std::to_string(min) + " and " + std::to_string(max) +
                                  ", found " + n->text());
        out = static_cast<float>(*v);
    }
}
void readIntIn(const Node* n, int& out, Diagnostics& d, int min, int max, const char* what) {
    if (!n) return;
    if (auto v = readInt(*n, d)) {
        if (*v < min || *v > max)
            d.error(n->pos(), std::string(what) + " must be between " + std::to_string(min) + " and " + std::to_string(max));
        out = *v;
    }
}

Camera readCamera(const Node& node, Diagnostics& d) {
    Camera c;
    MapReader r(node, d, "camera", {"position", "target", "fov", "near", "far", "focus_distance", "focus_range", "aperture", "sensor_height"});
    readVec3(r.optional("position"), c.position, d);
    readVec3(r.optional("target"), c.target, d);
    readFloat(r.optional("fov"), c.fovDegrees, d, 1.0f, 170.0f, "fov");
    readFloat(r.optional("near"), c.nearPlane, d, 1e-4f, 1e4f, "near");
    readFloat(r.optional("far"), c.farPlane, d, 1e-3f, 1e7f, "far");
    readFloat(r.optional("focus_distance"), c.focusDistance, d, 0.01f, 1e6f, "focus_distance");
    readFloat(r.optional("focus_range"), c.focusRange, d, 0.01f, 1e6f, "focus_range");
    readFloat(r.optional("aperture"), c.aperture, d, 0.5f, 64.0f, "aperture");
    readFloat(r.optional("sensor_height"), c.sensorHeight, d, 1.0f, 200.0f, "sensor_height");
    if (glm::length(c.target - c.position) < 1e-6f) d.error(node.pos(), "the camera's target is its position: it looks nowhere");
    if (c.nearPlane >= c.farPlane)
        d.error(node.pos(), "the camera's near plane (" + std::to_string(c.nearPlane) + ") must be nearer than its far plane (" + std::to_string(c.farPlane) + ")");
    return c;
}

ShadowSettings readShadow(const Node& node, Diagnostics& d) {
    ShadowSettings s;
    if (node.isScalar()) {
        if (auto b = readBool(node, d)) s.enabled = *b;
        return s;
    }
    s.enabled = true;
    MapReader r(node, d, "shadow", {"enabled", "size", "depth_bias", "normal_bias", "slope_bias", "bias", "pcf_radius", "extent", "cascades",
                                    "distance", "split", "blend", "method"});
    if (const Node* n = r.optional("enabled"))
        if (auto b = readBool(*n, d)) s.enabled = *b;
    readIntIn(r.optional("size"), s.size, d, 16, 8192, "shadow size");
    readFloat(r.optional("depth_bias"), s.depthBias, d, 0.0f, 10.0f, "shadow depth_bias");
    readFloat(r.optional("normal_bias"), s.normalBias, d, 0.0f, 16.0f, "shadow normal_bias");
    readFloat(r.optional("slope_bias"), s.slopeBias, d, 0.0f, 16.0f, "shadow slope_bias");
    if (const Node* n = r.optional("bias")) {
        // scene/1's bias was light-space depth: its size in metres grew with the square of the distance for spots.
        readFloat(n, s.legacyBias, d, 0.0f, 1.0f, "shadow bias");
        if (r.optional("depth_bias")) d.error(n->pos(), "shadow: give depth_bias (metres) or the old bias, not both");
        else
            d.warning(n->pos(), "shadow 'bias' is in light-space depth units, whose size in metres depends on the distance; it is converted "
                                "(exactly for point and directional lights, at 1 m for spots) - write depth_bias in metres instead");
    }
    readIntIn(r.optional("pcf_radius"), s.pcfRadius, d, 0, 4, "pcf_radius");
    readFloat(r.optional("extent"), s.extent, d, 0.0f, 1e5f, "shadow extent");
    readIntIn(r.optional("cascades"), s.cascades, d, 1, kMaxCascades, "shadow cascades");
    readFloat(r.optional("distance"), s.cascadeDistance, d, 0.0f, 1e7f, "shadow distance");
    readFloat(r.optional("split"), s.cascadeSplit, d, 0.0f, 1.0f, "shadow split");
    readFloat(r.optional("blend"), s.cascadeBlend, d, 0.0f, 0.5f, "shadow blend");
    if (const Node* n = r.optional("method"))
        if (auto e = readEnum<CubeShadowMethod>(*n, "cube shadow method", d)) s.method = *e;
    return s;
}

Light readLight(const Node& node, std::size_t index, Diagnostics& d) {
    Light l;
    l.pos = node.pos();
    l.name = "light " + std::to_string(index);
    MapReader r(node, d, "light", {"name", "type", "position", "direction", "color", "power", "attenuation", "range",
                                   "inner_angle", "outer_angle", "shadow"});
    if (const Node* n = r.optional("name"))
        if (auto s = readString(*n, d)) l.name = *s;
    if (const Node* n = r.required("type"))
        if (auto e = readEnum<LightType>(*n, "light type", d)) l.type = *e;
    readVec3(r.optional("position"), l.position, d);
    readVec3(r.optional("direction"), l.direction, d);
    if (glm::length(l.direction) < 1e-6f) d.error(node.pos(), "light direction must not be zero");
    else l.direction = glm::normalize(l.direction);
    readColor(r.optional("color"), l.color, d, "a light's color");
    readFloat(r.optional("power"), l.power, d, 0.0f, 1e6f, "power");
    if (const Node* a = r.optional("attenuation")) {
        readVec3(a, l.attenuation, d);
        if (l.attenuation.x < 0.0f || l.attenuation.y < 0.0f || l.attenuation.z < 0.0f)
            d.error(a->pos(), "attenuation factors must not be negative");
        else if (l.attenuation == glm::vec3(0.0f))
            d.error(a->pos(), "attenuation [0, 0, 0] divides the light by zero: give at least the constant term (e.g. [1, 0, 0])");
    }
    readFloat(r.optional("range"), l.range, d, 0.01f, 1e5f, "range");
    readFloat(r.optional("inner_angle"), l.innerAngleDegrees, d, 0.0f, 179.0f, "inner_angle");
    readFloat(r.optional("outer_angle"), l.outerAngleDegrees, d, 0.1f, 179.0f, "outer_angle");
    if (l.innerAngleDegrees > l.outerAngleDegrees) d.error(node.pos(), "inner_angle must not exceed outer_angle");
    if (const Node* n = r.optional("shadow")) l.shadow = readShadow(*n, d);
    if (l.shadow.cascades > 1 && l.type != LightType::Directional)
        d.error(node.pos(), "shadow cascades are for directional lights ('" + l.name + "' is not one)");
    return l;
}

MeshSpec readMesh(const Node& node, Diagnostics& d) {
    MeshSpec m;
    m.pos = node.pos();
    if (node.isScalar()) {
        if (auto e = readEnum<MeshKind>(node, "mesh type", d)) m.kind = *e;
        if (m.kind == MeshKind::Model) d.error(node.pos(), "a model mesh needs a file: {type: model, file: ...}");
        return m;
    }
    MapReader r(node, d, "mesh", {"type", "size", "cells", "growth", "radius", "height", "segments", "rings", "uv_scale", "file"});
    if (const Node* n = r.required("type"))
        if (auto e = readEnum<MeshKind>(*n, "mesh type", d)) m.kind = *e;
    if (const Node* n = r.optional("size")) {
        const bool read = m.kind == MeshKind::Box ? readVec3(n, m.boxSize, d) : readVec2(n, m.size, d);
        const glm::vec3 size = m.kind == MeshKind::Box ? m.boxSize : glm::vec3(m.size, 1.0f);
        // A zero or negative side makes a mesh with no area (or inside out): nothing drawn, and no message.
        if (read && !(glm::all(glm::greaterThanEqual(size, glm::vec3(1e-4f))) && glm::all(glm::lessThanEqual(size, glm::vec3(1e6f)))))
            d.error(n->pos(), "each side of a mesh's size must be between 1e-4 and 1e6");
    }
    if (const Node* n = r.optional("cells"))
        if (auto v = readFloats(*n, 2, d)) {
            m.cells = {static_cast<int>((*v)[0]), static_cast<int>((*v)[1])};
            if ((*v)[0] != std::floor((*v)[0]) || (*v)[1] != std::floor((*v)[1])) {
                std::ostringstream found;
                found << (*v)[0] << " x " << (*v)[1];
                d.error(n->pos(), "cells must be whole numbers, found " + found.str());
            } else if (m.cells.x < 1 || m.cells.y < 1 || m.cells.x > 1024 || m.cells.y > 1024)
                d.error(n->pos(), "cells must be between 1 and 1024 in each direction");
            // Each cell is a patch the GPU may subdivide 64 x 64 times: bounded so a frame stays bounded
            // (1024 x 1024 cells took 460 s for one 160x90 frame on llvmpipe).
            else if (static_cast<long>(m.cells.x) * m.cells.y > kMaxPatchCells)
                d.error(n->pos(), "a patch grid has at most " + std::to_string(kMaxPatchCells) + " cells (e.g. 256 x 256), found " +
                                      std::to_string(m.cells.x) + " x " + std::to_string(m.cells.y) +
                                      " (each cell is a patch the GPU subdivides up to 64 x 64 times; use a larger size per cell)");
        }
    readFloat(r.optional("growth"), m.growth, d, 1.0f, 2.0f, "growth");
    readFloat(r.optional("radius"), m.radius, d, 1e-4f, 1e5f, "radius");
    readFloat(r.optional("height"), m.height, d, 1e-4f, 1e5f, "height");
    readIntIn(r.optional("segments"), m.segments, d, 3, 1024, "segments");
    readIntIn(r.optional("rings"), m.rings, d, 2, 1024, "rings");
    readVec2(r.optional("uv_scale"), m.uvScale, d);
    if (const Node* n = r.optional("file"))
        if (auto s = readString(*n, d)) m.model = *s;
    if (m.kind == MeshKind::Model && m.model.empty()) d.error(node.pos(), "a model mesh needs 'file'");
    return m;
}

MaterialOverride readMaterialOverride(const Node& key, const Node& value, Diagnostics& d) {
    MaterialOverride m{key.text(), key.pos(), {}, {}};
    if (value.isScalar()) {
        if (auto s = readString(value, d)) m.file = *s;
        return m;
    }
    if (!value.isMap()) {
        d.error(value.pos(), "a material override is a material file or a mapping of parameter values");
        return m;
    }
    m.parameters = value;
    return m;
}

AnimationChoice readAnimationChoice(const Node& node, Diagnostics& d) {
    AnimationChoice a;
    a.pos = node.pos();
    if (!node.isMap()) {
        if (auto s = readString(node, d)) a.name = *s;
        return a;
    }
    MapReader r(node, d, "animation", {"name", "speed", "offset", "wrap", "weight"});
    if (const Node* n = r.required("name"))
        if (auto s = readString(*n, d)) a.name = *s;
    readFloat(r.optional("speed"), a.speed, d, -100.0f, 100.0f, "speed");
    readFloat(r.optional("offset"), a.offset, d, -1e6f, 1e6f, "offset");
    readFloat(r.optional("weight"), a.weight, d, 0.0f, 1000.0f, "weight");
    if (const Node* n = r.optional("wrap"))
        if (auto s = readString(*n, d)) {
            if (*s == "loop" || *s == "clamp") a.loop = *s == "loop";
            else d.error(n->pos(), "wrap is '" + *s + "' (expected loop or clamp)");
        }
    r.finish();
    return a;
}

ModelPlacement readModelPlacement(const Node& node, Diagnostics& d) {
    ModelPlacement m;
    m.pos = node.pos();
    if (node.isScalar()) {
        if (auto s = readString(node, d)) m.file = *s;
        return m;
    }
    MapReader r(node, d, "model", {"file", "materials", "animation", "lights", "variant", "scene"});
    if (const Node* n = r.required("file"))
        if (auto s = readString(*n, d)) {
            m.file = *s;
            m.pos = n->pos();
        }
    if (const Node* n = r.optional("materials")) {
        if (!n->isMap()) d.error(n->pos(), "materials must map the model's material names to a material file or parameter values");
        for (std::size_t i = 0; n->isMap() && i < n->size(); ++i) m.materials.push_back(readMaterialOverride(n->keys()[i], n->items()[i], d));
    }
    if (const Node* n = r.optional("animation")) {
        if (n->isSequence()) {
            for (std::size_t i = 0; i < n->size(); ++i) m.animations.push_back(readAnimationChoice(n->items()[i], d));
            if (m.animations.empty()) d.error(n->pos(), "animation is an empty list (name one or more, or none for the rest pose)");
        } else {
            m.animations.push_back(readAnimationChoice(*n, d));
        }
        float total = 0.0f;
        for (const AnimationChoice& a : m.animations) total += a.weight;
        if (m.animations.size() > 1 && total <= 0.0f) d.error(n->pos(), "the animations' weights add up to 0 (give one a weight above 0)");
    }
    if (const Node* n = r.optional("lights"))
        if (auto b = readBool(*n, d)) m.lights = *b;
    if (const Node* n = r.optional("scene"))
        if (auto s = readString(*n, d)) m.scene = *s;
    if (const Node* n = r.optional("variant"))
        if (auto s = readString(*n, d)) {
            m.variant = *s;
            m.variantPos = n->pos();
        }
    r.finish();
    return m;
}

Object readObject(const Node& node, std::size_t index, Diagnostics& d) {
    Object o;
    o.pos = node.pos();
    o.name = "object " + std::to_string(index);
    MapReader r(node, d, "object", {"name", "mesh", "material", "model", "transform", "queue", "cast_shadows"});
    if (const Node* n = r.optional("name"))
        if (auto s = readString(*n, d)) o.name = *s;
    if (const Node* n = r.optional("model")) {
        o.model = readModelPlacement(*n, d);
        for (const char* key : {"mesh", "material"})
            if (const Node* other = r.optional(key))
                d.error(other->pos(), std::string("an object with 'model' takes its meshes and materials from the model file; remove '") + key +
                                          "' (retune materials with model: {materials: {NAME: ...}})");
    } else {
        if (const Node* n = r.required("mesh")) o.mesh = readMesh(*n, d);
        if (const Node* n = r.required("material"))
            if (auto s = readString(*n, d)) {
                o.material = *s;
                o.materialPos = n->pos();
            }
    }
    if (const Node* n = r.optional("transform")) {
        MapReader t(*n, d, "transform", {"position", "rotation", "scale"});
        readVec3(t.optional("position"), o.transform.position, d);
        readVec3(t.optional("rotation"), o.transform.rotationDegrees, d);
        if (const Node* s = t.optional("scale")) {
            if (s->isScalar()) {
                float uniform = 1.0f;
                readFloat(s, uniform, d, 1e-6f, 1e6f, "scale");
                o.transform.scale = glm::vec3(uniform);
            } else {
                readVec3(s, o.transform.scale, d);
                const glm::vec3 a = glm::abs(o.transform.scale);
                if (a.x < 1e-6f || a.y < 1e-6f || a.z < 1e-6f || a.x > 1e6f || a.y > 1e6f || a.z > 1e6f)
                    d.error(s->pos(), "each scale component must be between 1e-6 and 1e6 in size (a zero flattens the object and its normals)");
            }
        }
    }
    if (const Node* n = r.optional("queue"))
        if (auto e = readEnum<Queue>(*n, "queue", d)) o.queue = *e;
    if (const Node* n = r.optional("cast_shadows"))
        if (auto b = readBool(*n, d)) o.castShadows = *b;
    if (!o.model && o.mesh.kind == MeshKind::Model && !o.mesh.model.empty()) o.model = effectModelPlacement(o.mesh.model, o.mesh.pos);
    return o;
}

Environment readEnvironment(const Node& node, Diagnostics& d) {
    Environment env;
    env.present = true;
    env.pos = node.pos();
    MapReader e(node, d, "environment", {"color", "intensity", "sky", "image", "rotation", "size", "fog"});
    if (!e.valid()) return env;
    readColor(e.optional("color"), env.color, d, "the environment's color");
    readFloat(e.optional("intensity"), env.intensity, d, 0.0f, 1e5f, "environment intensity");
    readFloat(e.optional("rotation"), env.rotationDegrees, d, -360.0f, 360.0f, "environment rotation (degrees)");
    if (const Node* n = e.optional("size"))
        if (auto v = readInt(*n, d)) {
            if (*v < 16 || *v > 1024 || (*v & (*v - 1)) != 0)
                d.error(n->pos(), "environment size must be a power of two from 16 to 1024, found " + n->text());
            else
                env.size = *v;
        }
    const Node* sky = e.optional("sky");
    const Node* image = e.optional("image");
    if (sky && image) d.error(image->pos(), "an environment is either a sky or an image, not both (remove 'sky' or 'image')");
    if (image) {
        if (auto path = readString(*image, d)) {
            env.source = EnvironmentSource::Image;
            env.image = *path;
            env.imagePos = image->pos();
        }
    }
    if (sky) {
        env.source = EnvironmentSource::Sky;
        if (sky->isScalar()) {
            if (auto on = readBool(*sky, d); on && !*on) env.source = EnvironmentSource::Uniform;
        } else {
            MapReader k(*sky, d, "sky", {"turbidity", "ground", "sun", "sun_disc"});
            readFloat(k.optional("turbidity"), env.sky.turbidity, d, 1.7f, 10.0f, "sky turbidity");
            readColor(k.optional("ground"), env.sky.ground, d, "the sky's ground albedo");
            if (const Node* sun = k.optional("sun"))
                if (auto name = readString(*sun, d)) {
                    env.sky.sun = *name;
                    env.sky.sunPos = sun->pos();
                }
            if (const Node* disc = k.optional("sun_disc"))
                if (auto on = readBool(*disc, d)) env.sky.sunDisc = *on;
            k.finish();
        }
    }
    if (const Node* fog = e.optional("fog")) {
        env.fog.pos = fog->pos();
        MapReader f(*fog, d, "fog", {"density", "height", "falloff", "color"});
        readFloat(f.optional("density"), env.fog.density, d, 0.0f, 10.0f, "fog density (per metre)");
        readFloat(f.optional("height"), env.fog.height, d, -1e5f, 1e5f, "fog height (m)");
        readFloat(f.optional("falloff"), env.fog.falloff, d, 0.0f, 1e5f, "fog falloff (m)");
        readColor(f.optional("color"), env.fog.color, d, "the fog's color");
        f.finish();
    }
    e.finish();
    return env;
}

}  // namespace

Result<SceneDesc> parseScene(const Node& root) {
    Diagnostics d;
    SceneDesc s;
    s.path = root.pos().file;
    MapReader r(root, d, "scene", {"schema", "description", "pipeline", "camera", "ambient", "environment", "lights", "objects"});
    if (!r.valid()) return d;
    readSchemaVersion(r.optional("schema"), root, "scene", kSceneSchemaVersion, d);
    (void)r.optional("description");
    if (const Node* n = r.required("pipeline"))
        if (auto p = readString(*n, d)) {
            s.pipeline = *p;
            s.pipelinePos = n->pos();
        }
    if (const Node* n = r.optional("camera")) s.camera = readCamera(*n, d);
    readColor(r.optional("ambient"), s.ambient, d, "ambient");
    if (const Node* n = r.optional("environment")) s.environment = readEnvironment(*n, d);
    if (const Node* n = r.optional("lights")) {
        if (!n->isSequence()) d.error(n->pos(), "lights must be a list");
        for (std::size_t i = 0; n->isSequence() && i < n->size(); ++i) {
            if (i == kMaxLights)
                d.error(n->items()[i].pos(), "too many lights: a scene holds at most " + std::to_string(kMaxLights) + ", this is light " +
                                                 std::to_string(i + 1));
            s.lights.push_back(readLight(n->items()[i], i, d));
        }
        std::size_t directional = 0;
        for (const Light& l : s.lights)
            if (l.type == LightType::Directional && ++directional == kMaxDirectionalLights + 1)
                d.error(l.pos, "too many directional lights: a scene holds at most " + std::to_string(kMaxDirectionalLights) +
                                   " (they light every pixel), '" + l.name + "' is directional light " + std::to_string(directional));
        int cascades = 0;
        for (const Light& l : s.lights)
            if (l.shadow.cascades > 1 && (cascades += l.shadow.cascades) > kMaxCascadeSlots)  // shadows can be switched on later
                d.error(l.pos, "too many shadow cascades: the directional lights of a scene share " + std::to_string(kMaxCascadeSlots) +
                                   ", '" + l.name + "' brings the total to " + std::to_string(cascades));
    }
    if (const Node* n = r.optional("objects")) {
        if (!n->isSequence()) d.error(n->pos(), "objects must be a list");
        if (n->isSequence() && n->size() > kMaxObjects)
            d.error(n->pos(), "too many objects: a scene holds at most " + std::to_string(kMaxObjects) + ", this list has " +
                                                       std::to_string(n->size()) + " (aliases count as the objects they repeat)");
        else
            for (std::size_t i = 0; n->isSequence() && i < n->size(); ++i) s.objects.push_back(readObject(n->items()[i], i, d));
    }
    if (!s.environment.sky.sun.empty() && (!s.sun() || s.sun()->name != s.environment.sky.sun))
        d.error(s.environment.sky.sunPos, "the sky follows the directional light '" + s.environment.sky.sun + "', which the scene does not have");
    r.finish();
    if (d.hasErrors()) return d;
    return Result<SceneDesc>(std::move(s), std::move(d));  // with its warnings
}

void validateScene(const SceneDesc& s, const asset::AssetRoots& roots, Diagnostics& d) {
    checkNamedFile(roots, s.pipeline, s.pipelinePos, "pipeline file", d);
    if (s.environment.source == EnvironmentSource::Image) checkNamedFile(roots, s.environment.image, s.environment.imagePos, "environment image", d);
    // Each file checked once (the check resolves links: syscalls), however many objects name it: 131 072 objects
    // sharing one material took 4 s of readlink before.
    std::unordered_set<std::string> found;
    const auto check = [&](const std::string& path, const SourcePos& pos, const char* what) {
        if (found.count(path) == 0 && checkNamedFile(roots, path, pos, what, d)) found.insert(path);
    };
    for (const Object& o : s.objects) {
        if (o.model) {
            if (!o.material.empty()) check(o.material, o.materialPos, "material file");
            check(o.model->file, o.model->pos, "model file");
            for (const MaterialOverride& m : o.model->materials)
                if (!m.file.empty()) check(m.file, m.pos, "material file");
            continue;
        }
        check(o.material, o.materialPos, "material file");
    }
}

bool isModelPath(const std::string& path) {
    std::string ext = std::filesystem::path(path).extension().string();
    for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const char* e : {".gltf", ".glb", ".obj", ".fbx", ".dae", ".ply", ".stl", ".3ds"})
        if (ext == e) return true;
    return false;
}

ModelPlacement effectModelPlacement(const std::string& file, const SourcePos& pos) {
    ModelPlacement m;
    m.file = file;
    m.pos = pos;
    m.animations = {AnimationChoice{"none", pos}};
    m.lights = false;
    return m;
}

SceneDesc modelViewerScene(const std::string& modelPath, int camera) {
    SceneDesc s;
    s.path = modelPath;
    s.pipeline = "data/pipelines/forward.pipeline.yaml";
    s.modelView.active = true;
    s.modelView.camera = camera;
    s.modelView.cameraGiven = camera >= 0;
    s.ambient = glm::vec3(0.0f);
    s.environment.present = true;
    s.environment.source = EnvironmentSource::Sky;
    s.environment.intensity = 0.3f;
    s.camera.focusDistance = -1.0f;
    Light sun;
    sun.name = "sun";
    sun.type = LightType::Directional;
    sun.direction = glm::normalize(glm::vec3(-0.45f, -0.75f, -0.5f));
    sun.color = glm::vec3(1.0f, 0.96f, 0.9f);
    sun.power = 3.0f;
    sun.shadow.enabled = true;
    sun.shadow.size = 2048;
    s.lights.push_back(sun);
    Object o;
    o.name = std::filesystem::path(modelPath).stem().string();
    o.pos = SourcePos{modelPath};
    o.model = ModelPlacement{};
    o.model->file = modelPath;
    o.model->pos = SourcePos{modelPath};
    s.objects.push_back(std::move(o));
    return s;
}

Result<SceneDesc> loadScene(const std::string& path, const asset::AssetRoots& roots, int camera) {
    if (isModelPath(path)) {
        Diagnostics d;
        if (!pathExists(roots.resolve(path))) {
            d.error(SourcePos{path}, "model file does not exist");
            return d;
        }
        return modelViewerScene(path, camera);
    }
    auto document = loadDocument(roots.resolve(path), path);
    if (!document) return std::move(document.diagnostics());
    auto scene = parseScene(*document);
    if (!scene) return scene;
    Diagnostics d;
    validateScene(*scene, roots, d);
    if (d.hasErrors()) return d;
    return scene;
}

}  // namespace tessera::describe
