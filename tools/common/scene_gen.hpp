#pragma once
// Generated scenes for benchmarks and tests: N objects from a few meshes and materials, on a grid or
// scattered over a ground, lit by a sun and a point light with shadows (and optionally many small lights).
// The same options always give the same text (a fixed-seed generator, no clock, no locale).
#include <cstdint>
#include <string>

namespace tessera::tools {

struct SceneGenOptions {
    int objects = 1000;
    enum class Layout { Grid, Scatter } layout = Layout::Grid;
    enum class View { Overview, Inside } view = View::Overview;  // the whole field in view, or a camera at eye height inside it
    int meshes = 2;               // distinct meshes (sphere, box, cylinder, ... cycled)
    int materials = 3;            // distinct materials (cycled)
    enum class Surface { Seed, Pbr } surface = Surface::Seed;  // the seed material (data/effects/lit) or glTF PBR (data/effects/pbr), ground too
    int extraLights = 0;          // small point and spot lights of random colour and range, added to the sun and the lamp
    int shadowedLights = 0;       // how many of them cast shadows
    bool scaledLightRanges = false;  // ranges shrink as 1/sqrt(lights) beyond 64 (about as many reach each point)
    bool shadows = true;          // the sun and the lamp cast shadows
    bool sun = true;              // off: point and spot lights only (no directional light, no 2D shadow map)
    float spacing = 2.0f;         // metres between grid neighbours (scatter: the same density)
    std::uint32_t seed = 1;
    std::string model;            // set: every object places this model file (its own materials) instead of a mesh, playing its first
                                  // animation from an offset of its own
    std::string pipeline = "data/pipelines/forward.pipeline.yaml";
};

// A scene/1 document (YAML). Materials and pipeline are named relative to the project root.
[[nodiscard]] std::string generateScene(const SceneGenOptions& options);
// Parses one `key=value` into the options (objects, layout, view, meshes, materials, surface, lights, shadows, sun,
// spacing, seed, pipeline, model); false for an unknown key or a value out of range.
[[nodiscard]] bool setSceneGenOption(SceneGenOptions& options, const std::string& key, const std::string& value);

}  // namespace tessera::tools
