// One name table per enum (tessera/core/enum_names.hpp): the published JSON Schemas list exactly the names the
// loaders accept, in the same order, so editors, the validator and the engine agree.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tessera/effect/effect_desc.hpp"
#include "tessera/render/pipeline_desc.hpp"
#include "tessera/scene/scene_desc.hpp"

namespace tessera {
namespace {

std::vector<std::string> schemaEnum(const std::string& file, const std::string& pointer) {
    std::ifstream in("schemas/" + file);  // tests run in the project root
    const nlohmann::json schema = nlohmann::json::parse(in);
    return schema.at(nlohmann::json::json_pointer(pointer + "/enum")).get<std::vector<std::string>>();
}

TEST(EnumTables, EffectSchemaListsTheLoadersNames) {
    EXPECT_EQ(schemaEnum("effect.schema.json", "/properties/kind"), enumNameList<effect::EffectKind>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/state/properties/cull"), enumNameList<gl::CullMode>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/state/properties/depth_test"), enumNameList<gl::DepthTest>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/state/properties/blend"), enumNameList<gl::BlendMode>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/sampler/properties/filter"), enumNameList<effect::Filter>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/sampler/properties/wrap"), enumNameList<effect::Wrap>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/parameter/properties/type"), enumNameList<effect::ParamType>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/parameter/properties/ui"), enumNameList<effect::UiHint>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/parameter/properties/bind"), enumNameList<effect::EngineBinding>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/axis/properties/type"), enumNameList<effect::AxisType>());
}

TEST(EnumTables, PipelineAndSceneSchemasListTheLoadersNames) {
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/properties/post_form"), enumNameList<render::PassDesc::Form>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/pass/properties/form"), enumNameList<render::PassDesc::Form>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/target/properties/format"), enumNameList<render::TargetFormat>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/pass/properties/type"), enumNameList<render::PassType>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/pass/properties/queue"), enumNameList<scene::Queue>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/shadow/anyOf/1/properties/method"), enumNameList<scene::CubeShadowMethod>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/light/properties/type"), enumNameList<scene::LightType>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/mesh/anyOf/1/properties/type"), enumNameList<scene::MeshKind>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/object/properties/queue"), enumNameList<scene::Queue>());
}

TEST(EnumTables, NamesRoundTrip) {
    EXPECT_EQ(enumName(scene::CubeShadowMethod::SixPass), "six_pass");
    EXPECT_EQ(enumFromName<scene::CubeShadowMethod>("six_pass"), scene::CubeShadowMethod::SixPass);
    EXPECT_FALSE(enumFromName<scene::CubeShadowMethod>("six-pass").has_value());
    EXPECT_EQ(std::string(effect::paramTypeKey(effect::ParamType::TextureCube)), "texture_cube");
}

}  // namespace
}  // namespace tessera
