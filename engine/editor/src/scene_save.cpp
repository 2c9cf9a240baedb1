#include "tessera/editor/scene_save.hpp"

#include <algorithm>
#include <cctype>
#include <functional>

#include "tessera/core/text.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/yaml_edit.hpp"
#include "tessera/describe/yaml_patch.hpp"

namespace tessera::editor {

using describe::formatYamlNumber;
using describe::Light;
using describe::LightType;
using describe::Object;

std::string yamlVec3(const glm::vec3& v) {
    return "[" + formatYamlNumber(v.x) + ", " + formatYamlNumber(v.y) + ", " + formatYamlNumber(v.z) + "]";
}

std::string yamlString(const std::string& s) {
    // Plain: letters, digits and a few marks that YAML reads as text anywhere in a flow or block value,
    // not starting with something YAML reads otherwise, and not a word YAML reads as a bool or null.
    bool plain = !s.empty() && s.front() != ' ' && s.back() != ' ' && s.front() != '-' && s.front() != '.';
    for (const char c : s) plain = plain && (std::isalnum(static_cast<unsigned char>(c)) || c == ' ' || c == '_' || c == '-' || c == '.' || c == '/');
    static const char* kReserved[] = {"true", "false", "yes", "no", "on", "off", "null", "y", "n", "~"};
    std::string lower = s;
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    for (const char* word : kReserved) plain = plain && lower != word;
    plain = plain && !std::isdigit(static_cast<unsigned char>(s.front()));
    return plain ? s : describe::quotedString(s);
}

SceneOrigins SceneOrigins::identity(std::size_t objects, std::size_t fileLights, std::size_t modelLights) {
    SceneOrigins o;
    for (std::size_t i = 0; i < objects; ++i) o.objects.push_back(static_cast<int>(i));
    for (std::size_t i = 0; i < fileLights; ++i) o.lights.push_back(static_cast<int>(i));
    o.lights.insert(o.lights.end(), modelLights, kNotInFile);
    return o;
}

namespace {

std::string yamlScale(const glm::vec3& s) { return s.x == s.y && s.y == s.z ? formatYamlNumber(s.x) : yamlVec3(s); }

// A vector as the file writes it, with the components the edit did not change in their own text ("2.0" stays
// "2.0", not "2"; issue #38 defect 7): only a component whose value changed is written anew.
std::string keptVec3(const describe::Node* written, const glm::vec3& now, const glm::vec3& was) {
    if (!written || !written->isSequence() || written->size() != 3) return yamlVec3(now);
    std::string out = "[";
    for (int k = 0; k < 3; ++k) {
        const describe::Node& item = written->items()[static_cast<std::size_t>(k)];
        out += (k ? ", " : "") + (now[k] == was[k] && item.isScalar() ? item.text() : formatYamlNumber(now[k]));
    }
    return out + "]";
}
std::string yamlBool(bool b) { return b ? "true" : "false"; }

std::string meshText(const describe::MeshSpec& m) {
    std::string out = "{type: " + std::string(enumName(m.kind));
    switch (m.kind) {
        case describe::MeshKind::Sphere:
            out += ", radius: " + formatYamlNumber(m.radius) + ", segments: " + std::to_string(m.segments) + ", rings: " + std::to_string(m.rings);
            break;
        case describe::MeshKind::Box: out += ", size: " + yamlVec3(m.boxSize); break;
        case describe::MeshKind::Cylinder:
            out += ", radius: " + formatYamlNumber(m.radius) + ", height: " + formatYamlNumber(m.height) + ", segments: " + std::to_string(m.segments);
            break;
        case describe::MeshKind::PatchGrid:
            out += ", size: [" + formatYamlNumber(m.size.x) + ", " + formatYamlNumber(m.size.y) + "], cells: [" + std::to_string(m.cells.x) + ", " +
                   std::to_string(m.cells.y) + "]";
            if (m.growth != 1.0f) out += ", growth: " + formatYamlNumber(m.growth);
            break;
        case describe::MeshKind::Model: out += ", file: " + yamlString(m.model); break;
    }
    if (m.uvScale != glm::vec2(1.0f)) out += ", uv_scale: [" + formatYamlNumber(m.uvScale.x) + ", " + formatYamlNumber(m.uvScale.y) + "]";
    return out + "}";
}

std::string transformText(const describe::Transform& t) {
    return "{position: " + yamlVec3(t.position) + ", rotation: " + yamlVec3(t.rotationDegrees) + ", scale: " + yamlScale(t.scale) + "}";
}

std::vector<std::pair<std::string, std::string>> objectEntries(const Object& o) {
    std::vector<std::pair<std::string, std::string>> e{{"name", yamlString(o.name)}};
    if (!o.hasMaterial()) {
        std::string model = "{file: " + yamlString(o.model->file);
        if (!o.model->variant.empty()) model += ", variant: " + yamlString(o.model->variant);
        if (!o.model->scene.empty()) model += ", scene: " + yamlString(o.model->scene);
        e.emplace_back("model", model + "}");
    } else {
        e.emplace_back("mesh", meshText(o.mesh));
        e.emplace_back("material", yamlString(o.material));
    }
    e.emplace_back("transform", transformText(o.transform));
    if (!o.castShadows) e.emplace_back("cast_shadows", "false");
    if (o.queue != describe::Queue::Opaque) e.emplace_back("queue", std::string(enumName(o.queue)));
    return e;
}

std::string shadowText(const describe::ShadowSettings& s) {
    return "{enabled: " + yamlBool(s.enabled) + ", size: " + std::to_string(s.size) + ", depth_bias: " + formatYamlNumber(s.depthBias) +
           ", normal_bias: " + formatYamlNumber(s.normalBias) + ", slope_bias: " + formatYamlNumber(s.slopeBias) +
           ", pcf_radius: " + std::to_string(s.pcfRadius) + "}";
}

std::vector<std::pair<std::string, std::string>> lightEntries(const Light& l) {
    std::vector<std::pair<std::string, std::string>> e{{"name", yamlString(l.name)}, {"type", std::string(enumName(l.type))}};
    if (l.type != LightType::Directional) e.emplace_back("position", yamlVec3(l.position));
    if (l.type != LightType::Point) e.emplace_back("direction", yamlVec3(l.direction));
    e.emplace_back("color", yamlVec3(l.color));
    e.emplace_back("power", formatYamlNumber(l.power));
    if (l.type != LightType::Directional) {
        e.emplace_back("attenuation", yamlVec3(l.attenuation));
        e.emplace_back("range", formatYamlNumber(l.range));
    }
    if (l.type == LightType::Spot) {
        e.emplace_back("inner_angle", formatYamlNumber(l.innerAngleDegrees));
        e.emplace_back("outer_angle", formatYamlNumber(l.outerAngleDegrees));
    }
    if (l.shadow.enabled) e.emplace_back("shadow", shadowText(l.shadow));
    return e;
}

// Saved lists in the file's order after the edit: the kept items (file order), then the new ones.
template <class T>
struct Reordered {
    std::vector<const T*> items;     // as the patched file will list them
    std::vector<int> fileIndex;      // saved index -> index after removals (-1: removed)
    std::vector<std::size_t> removed;  // saved indices, descending
};

template <class T>
Reordered<T> reorder(const std::vector<T>& saved, const std::vector<T>& current, const std::vector<int>& origins, Diagnostics& d, const char* what) {
    Reordered<T> r;
    std::vector<const T*> bySaved(saved.size(), nullptr);
    std::vector<const T*> added;
    for (std::size_t i = 0; i < current.size(); ++i) {
        const int o = i < origins.size() ? origins[i] : kNew;
        if (o == kNotInFile) continue;
        if (o == kNew) added.push_back(&current[i]);
        else if (o >= 0 && static_cast<std::size_t>(o) < saved.size() && !bySaved[static_cast<std::size_t>(o)]) bySaved[static_cast<std::size_t>(o)] = &current[i];
        else d.error({}, std::string("the editor's record of ") + what + " " + std::to_string(i) + " names file item " + std::to_string(o) + ", which is not there (or twice)");
    }
    r.fileIndex.assign(saved.size(), -1);
    int next = 0;
    for (std::size_t i = 0; i < saved.size(); ++i) {
        if (bySaved[i]) {
            r.fileIndex[i] = next++;
            r.items.push_back(bySaved[i]);
        }
    }
    for (std::size_t i = saved.size(); i-- > 0;)
        if (!bySaved[i]) r.removed.push_back(i);
    r.items.insert(r.items.end(), added.begin(), added.end());
    return r;
}

// The fields saving writes, compared: empty when equal, else what differs.
std::string objectDifference(const Object& a, const Object& b) {
    if (a.name != b.name) return "name";
    if (a.material != b.material) return "material";
    if (a.transform.position != b.transform.position) return "position";
    if (a.transform.rotationDegrees != b.transform.rotationDegrees) return "rotation";
    if (a.transform.scale != b.transform.scale) return "scale";
    if (a.castShadows != b.castShadows) return "cast_shadows";
    if (a.queue != b.queue) return "queue";
    if (a.model.has_value() != b.model.has_value() || (!a.model && a.mesh.kind != b.mesh.kind)) return "mesh";
    if (a.model && a.model->variant != b.model->variant) return "variant";
    return {};
}

std::string lightDifference(const Light& a, const Light& b) {
    if (a.name != b.name) return "name";
    if (a.type != b.type) return "type";
    if (a.type != LightType::Directional && a.position != b.position) return "position";
    // The reader normalises directions: the same direction at another length is the same light.
    if (a.type != LightType::Point && glm::length(a.direction) > 0.0f && glm::length(b.direction) > 0.0f &&
        glm::any(glm::greaterThan(glm::abs(glm::normalize(a.direction) - glm::normalize(b.direction)), glm::vec3(1e-6f))))
        return "direction";
    if (a.color != b.color) return "color";
    if (a.power != b.power) return "power";
    if (a.type != LightType::Directional && (a.attenuation != b.attenuation || a.range != b.range)) return "attenuation or range";
    if (a.type == LightType::Spot && (a.innerAngleDegrees != b.innerAngleDegrees || a.outerAngleDegrees != b.outerAngleDegrees)) return "cone angles";
    const describe::ShadowSettings &s = a.shadow, &t = b.shadow;
    if (s.enabled != t.enabled) return "shadow";
    if (s.enabled && (s.size != t.size || s.depthBias != t.depthBias || s.normalBias != t.normalBias || s.slopeBias != t.slopeBias ||
                      s.pcfRadius != t.pcfRadius || s.legacyBias != t.legacyBias))
        return "shadow settings";
    return {};
}

}  // namespace

Result<std::string> modelViewSceneText(const describe::SceneDesc& live, const describe::Camera& view, const std::vector<std::size_t>& sceneLights,
                                       const std::vector<ModelOverride>& overrides, const std::string& displayPath) {
    Diagnostics d;
    const Object* model = nullptr;
    for (const Object& o : live.objects)
        if (o.model && !model) model = &o;
    if (!live.modelView.active || !model) {
        d.error({displayPath}, "only a model viewed on its own is saved as a new scene");
        return d;
    }
    std::string text = "schema: scene/1\n";
    text += "description: " + yamlString(model->model->file + " as viewed in the editor, its material edits as overrides (re-exporting the model keeps them)") + "\n";
    text += "pipeline: " + yamlString(live.pipeline) + "\n";
    text += "camera: {position: " + yamlVec3(view.position) + ", target: " + yamlVec3(view.target) + ", fov: " + formatYamlNumber(view.fovDegrees) +
            ", near: " + formatYamlNumber(view.nearPlane) + ", far: " + formatYamlNumber(view.farPlane) + "}\n";
    text += "ambient: " + yamlVec3(live.ambient) + "\n";
    const describe::Environment& env = live.environment;
    if (env.present) {
        std::string e = "{";
        if (env.source == describe::EnvironmentSource::Sky)
            e += "sky: {turbidity: " + formatYamlNumber(env.sky.turbidity) + ", ground: " + yamlVec3(env.sky.ground) + ", sun_disc: " + yamlBool(env.sky.sunDisc) + "}";
        else if (env.source == describe::EnvironmentSource::Image)
            e += "image: " + yamlString(env.image);
        else
            e += "color: " + yamlVec3(env.color);
        e += ", intensity: " + formatYamlNumber(env.intensity) + ", rotation: " + formatYamlNumber(env.rotationDegrees) + "}";
        text += "environment: " + e + "\n";
    }
    text += "lights:";
    if (sceneLights.empty()) text += " []";
    text += "\n";
    for (const std::size_t i : sceneLights) {
        if (i >= live.lights.size()) continue;
        std::string line;
        for (const auto& [key, value] : lightEntries(live.lights[i])) line += (line.empty() ? "" : ", ") + key + ": " + value;
        text += "  - {" + line + "}\n";
    }
    text += "objects:\n  - name: " + yamlString(model->name) + "\n    model:\n      file: " + yamlString(model->model->file) + "\n";
    if (!overrides.empty()) {
        text += "      materials:\n";
        for (const ModelOverride& o : overrides) {
            std::string values;
            for (const auto& [name, value] : o.values) values += (values.empty() ? "" : ", ") + name + ": " + value;
            text += "        " + yamlString(o.material) + ": {" + values + "}\n";
        }
    }
    text += "    transform: " + transformText(model->transform) + "\n";
    // Read back: it must be a scene, with the overrides as written.
    auto document = describe::parseDocument(displayPath, text);
    if (!document) return document.diagnostics();
    auto parsed = describe::parseScene(*document);
    if (!parsed) {
        d.error({displayPath}, "the scene written for the model would not load, so nothing is written:");
        d.append(parsed.diagnostics());
        return d;
    }
    if (parsed->objects.size() != 1 || !parsed->objects[0].model || parsed->objects[0].model->materials.size() != overrides.size()) {
        d.error({displayPath}, "the scene written for the model does not read back as its overrides; nothing is written");
        return d;
    }
    return text;
}

Result<std::string> patchScene(std::string_view text, const std::string& displayPath, const describe::SceneDesc& saved, const describe::SceneDesc& current,
                               const SceneOrigins& origins) {
    auto opened = describe::YamlEditor::open(displayPath, std::string(text));
    if (!opened) return opened.diagnostics();
    describe::YamlEditor e = opened.take();
    Diagnostics d;
    auto set = [&](const std::string& path, const std::string& value) { d.append(e.set(path, value)); };
    // A vector edit keeps the text of the components it did not change (the path is read before the edit).
    auto setVec3 = [&](const std::string& path, const glm::vec3& now, const glm::vec3& was) { set(path, keptVec3(e.find(path), now, was)); };

    const describe::Camera &c = current.camera, &c0 = saved.camera;
    if (c.position != c0.position) setVec3("camera.position", c.position, c0.position);
    if (c.target != c0.target) setVec3("camera.target", c.target, c0.target);
    if (c.fovDegrees != c0.fovDegrees) set("camera.fov", formatYamlNumber(c.fovDegrees));
    if (c.aperture != c0.aperture) set("camera.aperture", formatYamlNumber(c.aperture));
    if (current.ambient != saved.ambient) setVec3("ambient", current.ambient, saved.ambient);
    const describe::Environment &env = current.environment, &env0 = saved.environment;
    if (env.present && env0.present) {
        if (env.color != env0.color) setVec3("environment.color", env.color, env0.color);
        if (env.intensity != env0.intensity) set("environment.intensity", formatYamlNumber(env.intensity));
        if (env.rotationDegrees != env0.rotationDegrees) set("environment.rotation", formatYamlNumber(env.rotationDegrees));
        if (env.sky.turbidity != env0.sky.turbidity) set("environment.sky.turbidity", formatYamlNumber(env.sky.turbidity));
        if (env.fog.density != env0.fog.density) set("environment.fog.density", formatYamlNumber(env.fog.density));
        if (env.fog.height != env0.fog.height) set("environment.fog.height", formatYamlNumber(env.fog.height));
        if (env.fog.falloff != env0.fog.falloff) set("environment.fog.falloff", formatYamlNumber(env.fog.falloff));
        if (env.fog.color != env0.fog.color) setVec3("environment.fog.color", env.fog.color, env0.fog.color);
    }

    const Reordered<Object> objects = reorder(saved.objects, current.objects, origins.objects, d, "object");
    const Reordered<Light> lights = reorder(saved.lights, current.lights, origins.lights, d, "light");
    if (d.hasErrors()) return d;
    for (const std::size_t i : objects.removed) d.append(e.removeItem("objects", i));
    for (const std::size_t i : lights.removed) d.append(e.removeItem("lights", i));

    for (std::size_t i = 0; i < saved.objects.size(); ++i) {
        if (objects.fileIndex[i] < 0) continue;
        const Object& was = saved.objects[i];
        const Object& now = *objects.items[static_cast<std::size_t>(objects.fileIndex[i])];
        const std::string at = "objects[" + std::to_string(objects.fileIndex[i]) + "].";
        if (now.name != was.name) set(at + "name", yamlString(now.name));
        if (now.material != was.material && now.hasMaterial()) set(at + "material", yamlString(now.material));
        if (now.transform.position != was.transform.position) setVec3(at + "transform.position", now.transform.position, was.transform.position);
        if (now.transform.rotationDegrees != was.transform.rotationDegrees)
            setVec3(at + "transform.rotation", now.transform.rotationDegrees, was.transform.rotationDegrees);
        if (now.transform.scale != was.transform.scale) set(at + "transform.scale", yamlScale(now.transform.scale));
        if (now.castShadows != was.castShadows) set(at + "cast_shadows", yamlBool(now.castShadows));
        if (now.queue != was.queue) set(at + "queue", std::string(enumName(now.queue)));
        if (now.model && was.model && now.model->variant != was.model->variant) {
            // KHR_materials_variants: `model: {file, variant}` (a plain `model: file` becomes that mapping).
            const describe::Node* model = e.root().find("objects")->items()[static_cast<std::size_t>(objects.fileIndex[i])].find("model");
            if (model && model->isMap()) {
                set(at + "model.variant", yamlString(now.model->variant));
            } else {
                std::string text = "{file: " + yamlString(now.model->file);
                if (!now.model->variant.empty()) text += ", variant: " + yamlString(now.model->variant);
                set(at + "model", text + "}");
            }
        }
        if (objectDifference(now, was) == "mesh") d.error({displayPath}, "object '" + now.name + "': a changed mesh kind is not saved in place");
    }
    for (std::size_t i = 0; i < saved.lights.size(); ++i) {
        if (lights.fileIndex[i] < 0) continue;
        const Light& was = saved.lights[i];
        const Light& now = *lights.items[static_cast<std::size_t>(lights.fileIndex[i])];
        const std::string at = "lights[" + std::to_string(lights.fileIndex[i]) + "].";
        if (now.name != was.name) set(at + "name", yamlString(now.name));
        if (now.type != was.type) set(at + "type", std::string(enumName(now.type)));
        if (now.position != was.position) setVec3(at + "position", now.position, was.position);
        if (now.direction != was.direction) setVec3(at + "direction", now.direction, was.direction);
        if (now.color != was.color) setVec3(at + "color", now.color, was.color);
        if (now.power != was.power) set(at + "power", formatYamlNumber(now.power));
        if (now.attenuation != was.attenuation) setVec3(at + "attenuation", now.attenuation, was.attenuation);
        if (now.range != was.range) set(at + "range", formatYamlNumber(now.range));
        if (now.innerAngleDegrees != was.innerAngleDegrees) set(at + "inner_angle", formatYamlNumber(now.innerAngleDegrees));
        if (now.outerAngleDegrees != was.outerAngleDegrees) set(at + "outer_angle", formatYamlNumber(now.outerAngleDegrees));
        if (!lightDifference(now, was).starts_with("shadow")) continue;
        // `shadow: true` (or absent) becomes a mapping with everything; a mapping gets the changed keys.
        const describe::Node* shadow = e.root().find("lights")->items()[static_cast<std::size_t>(lights.fileIndex[i])].find("shadow");
        if (!shadow || !shadow->isMap()) {
            set(at + "shadow", shadowText(now.shadow));
            continue;
        }
        const describe::ShadowSettings &s = now.shadow, &s0 = was.shadow;
        if (s.enabled != s0.enabled) set(at + "shadow.enabled", yamlBool(s.enabled));
        if (s.size != s0.size) set(at + "shadow.size", std::to_string(s.size));
        if (s.depthBias != s0.depthBias) set(at + "shadow.depth_bias", formatYamlNumber(s.depthBias));
        if (s.normalBias != s0.normalBias) set(at + "shadow.normal_bias", formatYamlNumber(s.normalBias));
        if (s.slopeBias != s0.slopeBias) set(at + "shadow.slope_bias", formatYamlNumber(s.slopeBias));
        if (s.pcfRadius != s0.pcfRadius) set(at + "shadow.pcf_radius", std::to_string(s.pcfRadius));
    }
    // New items follow the kept ones.
    for (std::size_t i = saved.objects.size() - objects.removed.size(); i < objects.items.size(); ++i)
        d.append(e.appendItem("objects", objectEntries(*objects.items[i])));
    for (std::size_t i = saved.lights.size() - lights.removed.size(); i < lights.items.size(); ++i)
        d.append(e.appendItem("lights", lightEntries(*lights.items[i])));
    if (d.hasErrors()) return d;

    // Read back: the patched file must say exactly what the editor shows.
    auto reread = describe::parseScene(e.root());
    if (!reread) {
        d.error({displayPath}, "the saved scene would not load, so nothing is written:");
        d.append(reread.diagnostics());
        return d;
    }
    const describe::SceneDesc& p = *reread;
    auto mismatch = [&](const std::string& what) { d.error({displayPath}, "saving would not read back as edited (" + what + "); nothing is written"); };
    if (p.camera.position != c.position || p.camera.target != c.target || p.camera.fovDegrees != c.fovDegrees) mismatch("camera");
    if (p.ambient != current.ambient) mismatch("ambient");
    if (env.present && env0.present &&
        (p.environment.color != env.color || p.environment.intensity != env.intensity || p.environment.rotationDegrees != env.rotationDegrees ||
         p.environment.sky.turbidity != env.sky.turbidity || p.environment.fog.density != env.fog.density || p.environment.fog.height != env.fog.height ||
         p.environment.fog.falloff != env.fog.falloff || p.environment.fog.color != env.fog.color))
        mismatch("environment");
    if (p.objects.size() != objects.items.size()) mismatch(std::to_string(p.objects.size()) + " objects instead of " + std::to_string(objects.items.size()));
    else
        for (std::size_t i = 0; i < p.objects.size(); ++i)
            if (const std::string diff = objectDifference(p.objects[i], *objects.items[i]); !diff.empty()) mismatch("object '" + objects.items[i]->name + "': " + diff);
    if (p.lights.size() != lights.items.size()) mismatch(std::to_string(p.lights.size()) + " lights instead of " + std::to_string(lights.items.size()));
    else
        for (std::size_t i = 0; i < p.lights.size(); ++i)
            if (const std::string diff = lightDifference(p.lights[i], *lights.items[i]); !diff.empty()) mismatch("light '" + lights.items[i]->name + "': " + diff);
    if (d.hasErrors()) return d;
    return e.text();
}

Diagnostics saveScene(const std::string& path, const describe::SceneDesc& saved, const describe::SceneDesc& current, const SceneOrigins& origins) {
    Diagnostics d;
    std::string why;
    const auto text = readRegularFile(path, kMaxDescriptorBytes, why);
    if (!text) {
        d.error({path}, "cannot read the scene to save into: " + why);
        return d;
    }
    auto patched = patchScene(*text, path, saved, current, origins);
    if (!patched) return patched.diagnostics();
    if (*patched != *text && !writeFileAtomically(path, *patched)) d.error({path}, "cannot write the scene file");
    return d;
}

}  // namespace tessera::editor
