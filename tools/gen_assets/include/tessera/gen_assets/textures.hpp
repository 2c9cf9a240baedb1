#pragma once
// Procedural textures for the demo content. Every function is pure and deterministic (fixed seeds).
//
// Conventions shared with the engine: ImageData is top row first, but uv follows OpenGL and every DCC tool
// (v = 0 is the bottom row; effect::TextureCache flips rows on upload), so +V runs up the image.
// Tangent-space normal maps store n * 0.5 + 0.5 with R along +U, G along +V (up: "OpenGL style", green up)
// and B along the surface normal, which is what `mat3(T, B, N) * n` with Vertex::tangent (+U) and
// Vertex::bitangent (+V) in shaders/surface/lit.frag expects.
#include <vector>

#include "tessera/asset/image_data.hpp"

namespace tessera::gen_assets {

// 16-bit grey island heightmap: 0..1 with the sea at 0.5 (the terrain uses height = (2h - 1) * amplitude).
// A radial falloff keeps every edge pixel below 0.5 and the centre above it.
[[nodiscard]] asset::ImageData generateIslandHeight(int size);
// RGB colour keyed to the heightmap (and its slope): darker sand under water, beach, grass, rock, bare peaks.
[[nodiscard]] asset::ImageData generateIslandColor(const asset::ImageData& height);

// Tangent-space normal map (RGB8) from a tiling height field of size x size values in 0..1. `strength`
// scales the slopes (height units per texel).
[[nodiscard]] asset::ImageData normalMapFromHeight(const std::vector<float>& height, int size, float strength);

struct BrickTextures {
    asset::ImageData color;             // RGB
    asset::ImageData normal;            // RGB, tangent space
    asset::ImageData ambientOcclusion;  // grey
    asset::ImageData roughness;         // grey
};
[[nodiscard]] BrickTextures generateBrick(int size);

struct SurfaceTextures {
    asset::ImageData color;      // RGB
    asset::ImageData roughness;  // grey (empty for stone)
    asset::ImageData normal;     // RGB tangent space (empty for metal and wood)
};
// Brushed metal: streaks along U in both colour and roughness.
[[nodiscard]] SurfaceTextures generateMetal(int size);
// Wood: growth rings running along U, wobbling, with fine grain.
[[nodiscard]] SurfaceTextures generateWood(int size);
// Tiling detail for the terrain, one material per channel around a mean of about 0.5 (the terrain multiplies
// its colour by twice the value): R grass clumps and blades, G cracked rock, B rippled sand; the normal map is
// the rock's relief.
[[nodiscard]] SurfaceTextures generateTerrainDetail(int size);
// Limestone ashlar for the temple: courses of blocks with chipped edges and a rough face.
[[nodiscard]] SurfaceTextures generateStone(int size);
// Golden baked dough with darker swirl grooves that follow the pastry mesh's ridges (see pastry.hpp).
[[nodiscard]] asset::ImageData generatePastryColor(int size);

// A size x size RGB image of one colour (fallback textures).
[[nodiscard]] asset::ImageData generateSolid(int size, float red, float green, float blue);

}  // namespace tessera::gen_assets

namespace tessera::gen_assets {

// An equirectangular HDR environment (RGB F32, width x width/2; u: longitude from -Z through +X, v: from +Y
// down, as shaders/include/tessera/cubemap.glsl reads it): a blue sky brightening to a warm horizon, a
// darker ground, a soft rectangular light panel and a small sun disc of radiance 40 (the hard case for
// prefiltering: a source much brighter and smaller than the lobe).
[[nodiscard]] asset::ImageData generateEnvironmentHdr(int width);

}  // namespace tessera::gen_assets
