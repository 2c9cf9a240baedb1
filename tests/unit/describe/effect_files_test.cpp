// The project's own effect files parse and validate; YAML and JSON spellings of one effect are equal.
#include <filesystem>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/effect_parser.hpp"

namespace tessera::describe {
namespace {

using test::document;

asset::AssetRoots projectRoots() { return asset::AssetRoots(std::filesystem::current_path().string()); }

TEST(EffectFiles, EveryShippedEffectLoadsAndValidates) {
    const auto roots = projectRoots();
    int count = 0;
    for (const auto& entry : std::filesystem::directory_iterator(roots.resolve("data/effects"))) {
        if (entry.path().extension() != ".yaml") continue;
        const std::string path = "data/effects/" + entry.path().filename().string();
        auto effect = loadEffect(path, roots);
        EXPECT_TRUE(effect) << path << ":\n" << effect.diagnostics().str();
        if (!effect) continue;
        EXPECT_TRUE(effect.diagnostics().empty()) << effect.diagnostics().str();
        EXPECT_EQ(effect->path, path);
        for (PassKind pass : variantsOf(*effect)) {
            auto variant = resolveVariant(*effect, pass);
            EXPECT_TRUE(variant) << path << " " << passKey(pass) << ": " << variant.diagnostics().str();
        }
        ++count;
    }
    EXPECT_GE(count, 3);  // lit, terrain, tonemap at least: a wrong working directory must not pass silently
}

TEST(EffectFiles, LitValues) {
    auto effect = loadEffect("data/effects/lit.effect.yaml", projectRoots());
    ASSERT_TRUE(effect) << effect.diagnostics().str();
    EXPECT_EQ(effect->kind, EffectKind::Surface);
    EXPECT_EQ(effect->stages[static_cast<std::size_t>(Stage::Fragment)]->path, "shaders/surface/lit.frag");
    EXPECT_EQ(effect->state.cull, describe::CullMode::Back);
    const ParameterDesc* smoothness = effect->parameter("smoothness");
    ASSERT_NE(smoothness, nullptr);
    EXPECT_EQ(smoothness->type, ParamType::Float);
    EXPECT_EQ(smoothness->defaultValue, std::vector<float>{0.5f});
    EXPECT_TRUE(smoothness->hasRange);
    EXPECT_EQ(smoothness->rangeMax, 1.0f);
    const ParameterDesc* colorMap = effect->parameter("colorMap");
    ASSERT_NE(colorMap, nullptr);
    EXPECT_EQ(colorMap->type, ParamType::Texture2D);
    EXPECT_TRUE(colorMap->srgb);
    EXPECT_EQ(colorMap->texture, "white");
    // Every pass but compute (post effects only) and gbuffer (the effects that declare it: this one lights itself).
    EXPECT_EQ(variantsOf(*effect).size(), kPassKindCount - 2);
}

TEST(EffectFiles, TerrainIsTessellatedAndTonemapIsPost) {
    auto terrain = loadEffect("data/effects/terrain.effect.yaml", projectRoots());
    ASSERT_TRUE(terrain) << terrain.diagnostics().str();
    EXPECT_TRUE(terrain->tessellated());
    EXPECT_EQ(terrain->patchVertices, 4);
    const ParameterDesc* height = terrain->parameter("heightMap");
    ASSERT_NE(height, nullptr);
    EXPECT_EQ(height->sampler.filter, Filter::Linear);
    EXPECT_EQ(height->sampler.wrap, Wrap::Clamp);

    auto tonemap = loadEffect("data/effects/tonemap.effect.yaml", projectRoots());
    ASSERT_TRUE(tonemap) << tonemap.diagnostics().str();
    EXPECT_EQ(tonemap->kind, EffectKind::Post);
    EXPECT_EQ(variantsOf(*tonemap), (std::vector<PassKind>{PassKind::Forward, PassKind::Compute}));  // fragment and compute forms
    EXPECT_EQ(tonemap->state.depthTest, describe::DepthTest::Off);
    EXPECT_FALSE(tonemap->state.depthWrite);
}

const char* const kYaml = R"(schema: effect/1
animated: true
stages:
  vertex: shaders/a.vert
  tess_control: shaders/a.tesc
  tess_evaluation: shaders/a.tese
  fragment: shaders/a.frag
patch_vertices: 3
defines: {QUALITY: 2, FAST: true}
state: {cull: front, depth_test: lequal, blend: premultiplied, polygon_offset: [1.5, 2], wireframe: yes}
parameters:
  gain: {type: float, default: 0.25, range: [0, 4], ui: slider, description: "how much"}
  tint: {type: color, default: [1, 0.5, 0]}
  mode: {type: int, default: 2, define: MODE}
  albedo: {type: texture2d, default: black, srgb: true, sampler: {filter: nearest, wrap: mirror, anisotropy: 4}}
passes:
  shadow: {defines: {SHADOW_SOFT: 1}, state: {cull: none}}
  shadow_cube_face: false
)";

const char* const kJson = R"({
  "schema": "effect/1",
  "animated": true,
  "stages": {"vertex": "shaders/a.vert", "tess_control": "shaders/a.tesc",
             "tess_evaluation": "shaders/a.tese", "fragment": "shaders/a.frag"},
  "patch_vertices": 3,
  "defines": {"QUALITY": 2, "FAST": true},
  "state": {"cull": "front", "depth_test": "lequal", "blend": "premultiplied", "polygon_offset": [1.5, 2], "wireframe": true},
  "parameters": {
    "gain": {"type": "float", "default": 0.25, "range": [0, 4], "ui": "slider", "description": "how much"},
    "tint": {"type": "color", "default": [1, 0.5, 0]},
    "mode": {"type": "int", "default": 2, "define": "MODE"},
    "albedo": {"type": "texture2d", "default": "black", "srgb": true,
               "sampler": {"filter": "nearest", "wrap": "mirror", "anisotropy": 4}}
  },
  "passes": {"shadow": {"defines": {"SHADOW_SOFT": 1}, "state": {"cull": "none"}}, "shadow_cube_face": false}
}
)";

void expectSameStages(const StageSet& a, const StageSet& b) {
    for (std::size_t s = 0; s < kStageCount; ++s) {
        ASSERT_EQ(a[s].has_value(), b[s].has_value()) << stageKey(static_cast<Stage>(s));
        if (a[s]) {
            EXPECT_EQ(a[s]->path, b[s]->path);
        }
    }
}

void expectSameDefines(const std::vector<Define>& a, const std::vector<Define>& b) {
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) {
        EXPECT_EQ(a[i].name, b[i].name);
        EXPECT_EQ(a[i].value, b[i].value);
    }
}

TEST(EffectFiles, YamlAndJsonGiveEqualDescriptions) {
    auto yaml = readEffect(document("e.effect.yaml", kYaml));
    auto json = readEffect(document("e.effect.json", kJson));
    ASSERT_TRUE(yaml) << yaml.diagnostics().str();
    ASSERT_TRUE(json) << json.diagnostics().str();
    const EffectDesc& y = *yaml;
    const EffectDesc& j = *json;
    // Spot checks that the descriptions are the rich ones written above, not two empty ones.
    EXPECT_EQ(y.patchVertices, 3);
    EXPECT_EQ(y.state.blend, describe::BlendMode::Premultiplied);
    ASSERT_EQ(y.parameters.size(), 4u);

    EXPECT_EQ(y.kind, j.kind);
    EXPECT_EQ(y.animated, j.animated);
    expectSameStages(y.stages, j.stages);
    EXPECT_EQ(y.patchVertices, j.patchVertices);
    expectSameDefines(y.defines, j.defines);
    EXPECT_EQ(y.defines[1].value, "1");  // true becomes 1 in both
    EXPECT_TRUE(y.state == j.state);
    ASSERT_EQ(y.parameters.size(), j.parameters.size());
    for (std::size_t i = 0; i < y.parameters.size(); ++i) {
        const ParameterDesc& a = y.parameters[i];
        const ParameterDesc& b = j.parameters[i];
        SCOPED_TRACE(a.name);
        EXPECT_EQ(a.name, b.name);
        EXPECT_EQ(a.type, b.type);
        EXPECT_EQ(a.defaultValue, b.defaultValue);
        EXPECT_EQ(a.hasRange, b.hasRange);
        EXPECT_EQ(a.rangeMin, b.rangeMin);
        EXPECT_EQ(a.rangeMax, b.rangeMax);
        EXPECT_EQ(a.ui, b.ui);
        EXPECT_EQ(a.description, b.description);
        EXPECT_EQ(a.define, b.define);
        EXPECT_EQ(a.texture, b.texture);
        EXPECT_EQ(a.srgb, b.srgb);
        EXPECT_EQ(a.sampler.filter, b.sampler.filter);
        EXPECT_EQ(a.sampler.wrap, b.sampler.wrap);
        EXPECT_EQ(a.sampler.anisotropy, b.sampler.anisotropy);
    }
    for (std::size_t p = 0; p < kPassKindCount; ++p) {
        SCOPED_TRACE(passKey(static_cast<PassKind>(p)));
        ASSERT_EQ(y.passes[p].has_value(), j.passes[p].has_value());
        if (!y.passes[p]) continue;
        EXPECT_EQ(y.passes[p]->disabled, j.passes[p]->disabled);
        expectSameStages(y.passes[p]->stages, j.passes[p]->stages);
        expectSameDefines(y.passes[p]->defines, j.passes[p]->defines);
        ASSERT_EQ(y.passes[p]->state.has_value(), j.passes[p]->state.has_value());
        if (y.passes[p]->state) {
            EXPECT_TRUE(*y.passes[p]->state == *j.passes[p]->state);
        }
    }
    EXPECT_EQ(variantsOf(y), variantsOf(j));
}

}  // namespace
}  // namespace tessera::describe
