#include "scene_gen.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>

#include "tessera/describe/scene_desc.hpp"

namespace tessera::tools {

namespace {

constexpr std::array<const char*, 4> kMeshes = {
    "{type: sphere, radius: 0.6, segments: 16, rings: 8}",
    "{type: box, size: [1.0, 1.2, 1.0]}",
    "{type: cylinder, radius: 0.5, height: 1.4, segments: 16}",
    "{type: sphere, radius: 0.45, segments: 24, rings: 12}",
};
constexpr std::array<const char*, 5> kMaterials = {
    "data/materials/red_plastic.material.yaml", "data/materials/white_plastic.material.yaml", "data/materials/brushed_metal.material.yaml",
    "data/materials/wood.material.yaml", "data/materials/stone.material.yaml",
};
constexpr std::array<const char*, 5> kPbrMaterials = {
    "data/materials/pbr/dielectric_r40.material.yaml", "data/materials/pbr/gold_r40.material.yaml", "data/materials/pbr/brushed_steel.material.yaml",
    "data/materials/pbr/brick.material.yaml", "data/materials/pbr/dielectric_r80.material.yaml",
};

std::string number(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.3f", static_cast<double>(v));
    return buffer;
}

bool parseInt(const std::string& text, int low, int high, int& out) {
    char* end = nullptr;
    const long v = std::strtol(text.c_str(), &end, 10);
    if (text.empty() || *end != '\0' || v < low || v > high) return false;
    out = static_cast<int>(v);
    return true;
}

}  // namespace

std::string generateScene(const SceneGenOptions& o) {
    const int n = std::max(0, o.objects);
    const int side = std::max(1, static_cast<int>(std::ceil(std::sqrt(static_cast<double>(n)))));
    const float half = 0.5f * o.spacing * static_cast<float>(side);
    const bool pbr = o.surface == SceneGenOptions::Surface::Pbr;
    std::mt19937 random(o.seed);
    std::uniform_real_distribution<float> unit(0.0f, 1.0f);

    std::string s;
    s += "schema: scene/1\n";
    s += "description: Generated - " + std::to_string(n) + " objects (" + std::to_string(std::min<int>(o.meshes, kMeshes.size())) + " meshes, " +
         std::to_string(std::min<int>(o.materials, kMaterials.size())) + " materials) " + (o.layout == SceneGenOptions::Layout::Grid ? "on a grid" : "scattered") +
         (o.sun ? ", a sun and a lamp" : ", a lamp") + (o.extraLights > 0 ? " and " + std::to_string(o.extraLights) + " small lights" : std::string()) + ".\n";
    s += "pipeline: " + o.pipeline + "\n";
    if (o.view == SceneGenOptions::View::Overview) {
        const float d = std::max(6.0f, half * 1.9f);
        s += "camera: {position: [0.0, " + number(d * 0.9f) + ", " + number(d * 1.1f) + "], target: [0.0, 0.0, 0.0], fov: 55, near: 0.1, far: " +
             number(d * 4.0f) + ", focus_range: " + number(d * 3.0f) + "}\n";
    } else {
        s += "camera: {position: [0.0, 1.7, " + number(half * 0.5f) + "], target: [0.0, 1.2, " + number(-half) + "], fov: 60, near: 0.1, far: " +
             number(half * 3.0f + 10.0f) + ", focus_range: " + number(half * 3.0f + 10.0f) + "}\n";
    }
    s += "ambient: [0.06, 0.07, 0.08]\n";
    s += "lights:\n";
    if (o.sun) {
        s += "  - {name: sun, type: directional, direction: [-0.45, -1.0, -0.3], color: [1.0, 0.95, 0.85], power: 2.0";
        s += o.shadows ? ", shadow: {size: 1024, depth_bias: 0.01, pcf_radius: 1}}\n" : "}\n";
    }
    s += "  - {name: lamp, type: point, position: [1.0, 3.0, 1.0], color: [1.0, 0.7, 0.4], power: 6.0, attenuation: [1.0, 0.2, 0.1], range: 12.0";
    s += o.shadows ? ", shadow: {size: 256, depth_bias: 0.01}}\n" : "}\n";
    // Scaled ranges keep the lights reaching one point about constant from 64 lights on (range ~ 1/sqrt(N)).
    const float rangeScale = o.scaledLightRanges && o.extraLights > 64 ? std::sqrt(64.0f / static_cast<float>(o.extraLights)) : 1.0f;
    for (int i = 0; i < o.extraLights; ++i) {
        // Small lights of random colour and range over the floor; one in four a spot pointing down, the first
        // `shadowedLights` with shadows (the pipeline's budget decides which get a map).
        const float x = (unit(random) * 2.0f - 1.0f) * half, z = (unit(random) * 2.0f - 1.0f) * half;
        const float y = 0.8f + 1.4f * unit(random);
        s += "  - {name: light " + std::to_string(i) + ", position: [" + number(x) + ", " + number(y) + ", " + number(z) + "], color: [" +
             number(0.3f + 0.7f * unit(random)) + ", " + number(0.3f + 0.7f * unit(random)) + ", " + number(0.3f + 0.7f * unit(random)) +
             "], power: 2.0, attenuation: [1.0, 0.5, 0.5], range: " + number((2.0f + 3.0f * unit(random)) * rangeScale);
        if (i % 4 == 3)
            s += ", type: spot, direction: [" + number(unit(random) - 0.5f) + ", -1.0, " + number(unit(random) - 0.5f) + "], inner_angle: 40, outer_angle: 80";
        else
            s += ", type: point";
        s += i < o.shadowedLights ? ", shadow: {size: 256, depth_bias: 0.01}}\n" : "}\n";
    }
    s += "objects:\n";
    s += "  - {name: ground, mesh: {type: box, size: [" + number(2.0f * half + 4.0f) + ", 0.2, " + number(2.0f * half + 4.0f) +
         "]}, material: " + (pbr ? "data/materials/pbr/dielectric_r80.material.yaml" : "data/materials/stone.material.yaml") +
         ", transform: {position: [0.0, -0.1, 0.0]}}\n";
    const int meshes = std::clamp(o.meshes, 1, static_cast<int>(kMeshes.size()));
    const int materials = std::clamp(o.materials, 1, static_cast<int>(kMaterials.size()));
    std::array<bool, kMeshes.size()> meshWritten{};
    std::array<bool, kMaterials.size()> materialWritten{};
    for (int i = 0; i < n; ++i) {
        float x, z;
        if (o.layout == SceneGenOptions::Layout::Grid) {
            x = (static_cast<float>(i % side) + 0.5f) * o.spacing - half;
            z = (static_cast<float>(i / side) + 0.5f) * o.spacing - half;
        } else {
            x = (unit(random) * 2.0f - 1.0f) * half;
            z = (unit(random) * 2.0f - 1.0f) * half;
        }
        const float yaw = o.layout == SceneGenOptions::Layout::Grid ? 0.0f : 360.0f * unit(random);
        // Each mesh and material is written once, as a YAML anchor, and named by alias after that: 100 000 objects
        // stay well inside the descriptor size limit (about 90 bytes an object on a grid).
        if (!o.model.empty()) {
            // A crowd: every placement plays the file's first animation from its own offset (no two share a pose).
            s += "  - {name: o" + std::to_string(i) + ", model: {file: " + o.model + ", animation: {name: \"0\", offset: " + number(0.137f * static_cast<float>(i)) +
                 "}}, transform: {position: [" + number(x) + ", 0.0, " + number(z) + "]" + (yaw != 0.0f ? ", rotation: [0.0, " + number(yaw) + ", 0.0]" : "") + "}}\n";
            continue;
        }
        const std::size_t mesh = static_cast<std::size_t>(i % meshes), material = static_cast<std::size_t>((i / meshes) % materials);
        const std::string meshAnchor = "m" + std::to_string(mesh), materialAnchor = "k" + std::to_string(material);
        s += "  - {name: o" + std::to_string(i) + ", mesh: " + (meshWritten[mesh] ? "*" + meshAnchor : "&" + meshAnchor + " " + kMeshes[mesh]) +
             ", material: " + (materialWritten[material] ? "*" + materialAnchor : "&" + materialAnchor + " " + (pbr ? kPbrMaterials : kMaterials)[material]) +
             ", transform: {position: [" + number(x) + ", 0.7, " + number(z) + "]" + (yaw != 0.0f ? ", rotation: [0.0, " + number(yaw) + ", 0.0]" : "") + "}}\n";
        meshWritten[mesh] = materialWritten[material] = true;
    }
    return s;
}

bool setSceneGenOption(SceneGenOptions& o, const std::string& key, const std::string& value) {
    if (key == "objects") return parseInt(value, 0, 10'000'000, o.objects);
    if (key == "meshes") return parseInt(value, 1, static_cast<int>(kMeshes.size()), o.meshes);
    if (key == "materials") return parseInt(value, 1, static_cast<int>(kMaterials.size()), o.materials);
    if (key == "surface" && (value == "seed" || value == "pbr")) {
        o.surface = value == "pbr" ? SceneGenOptions::Surface::Pbr : SceneGenOptions::Surface::Seed;
        return true;
    }
    if (key == "lights") return parseInt(value, 0, static_cast<int>(describe::kMaxLights) - 2, o.extraLights);
    if (key == "shadowed_lights") return parseInt(value, 0, static_cast<int>(describe::kMaxLights) - 2, o.shadowedLights);
    if (key == "light_ranges" && (value == "fixed" || value == "scaled")) {
        o.scaledLightRanges = value == "scaled";
        return true;
    }
    if (key == "model") {
        o.model = value;
        return !value.empty();
    }
    if (key == "seed") {
        int seed = 0;
        if (!parseInt(value, 0, 2'000'000'000, seed)) return false;
        o.seed = static_cast<std::uint32_t>(seed);
        return true;
    }
    if (key == "layout" && (value == "grid" || value == "scatter")) {
        o.layout = value == "grid" ? SceneGenOptions::Layout::Grid : SceneGenOptions::Layout::Scatter;
        return true;
    }
    if (key == "view" && (value == "overview" || value == "inside")) {
        o.view = value == "overview" ? SceneGenOptions::View::Overview : SceneGenOptions::View::Inside;
        return true;
    }
    if ((key == "shadows" || key == "sun") && (value == "on" || value == "off")) {
        (key == "shadows" ? o.shadows : o.sun) = value == "on";
        return true;
    }
    if (key == "spacing") {
        char* end = nullptr;
        const float v = std::strtof(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !(v >= 0.5f && v <= 100.0f)) return false;
        o.spacing = v;
        return true;
    }
    if (key == "pipeline" && !value.empty()) {
        o.pipeline = value;
        return true;
    }
    return false;
}

}  // namespace tessera::tools
