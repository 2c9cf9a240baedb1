// One name table per enum (tessera/core/enum_names.hpp): the published JSON Schemas list exactly the names the
// loaders accept, in the same order, so editors, the validator and the engine agree.
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tessera/describe/effect_desc.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera {
namespace {

std::vector<std::string> schemaEnum(const std::string& file, const std::string& pointer) {
    std::ifstream in("schemas/" + file);  // tests run in the project root
    const nlohmann::json schema = nlohmann::json::parse(in);
    return schema.at(nlohmann::json::json_pointer(pointer + "/enum")).get<std::vector<std::string>>();
}

TEST(EnumTables, EffectSchemaListsTheLoadersNames) {
    EXPECT_EQ(schemaEnum("effect.schema.json", "/properties/kind"), enumNameList<describe::EffectKind>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/state/properties/cull"), enumNameList<describe::CullMode>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/state/properties/depth_test"), enumNameList<describe::DepthTest>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/state/properties/blend"), enumNameList<describe::BlendMode>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/sampler/properties/filter"), enumNameList<describe::Filter>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/sampler/properties/wrap"), enumNameList<describe::Wrap>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/parameter/properties/type"), enumNameList<describe::ParamType>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/parameter/properties/ui"), enumNameList<describe::UiHint>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/parameter/properties/bind"), enumNameList<describe::EngineBinding>());
    EXPECT_EQ(schemaEnum("effect.schema.json", "/$defs/axis/properties/type"), enumNameList<describe::AxisType>());
}

TEST(EnumTables, PipelineAndSceneSchemasListTheLoadersNames) {
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/properties/post_form"), enumNameList<describe::PassDesc::Form>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/pass/properties/form"), enumNameList<describe::PassDesc::Form>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/target/properties/format"), enumNameList<describe::TargetFormat>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/pass/properties/type"), enumNameList<describe::PassType>());
    EXPECT_EQ(schemaEnum("pipeline.schema.json", "/$defs/pass/properties/queue"), enumNameList<describe::Queue>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/shadow/anyOf/1/properties/method"), enumNameList<describe::CubeShadowMethod>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/light/properties/type"), enumNameList<describe::LightType>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/mesh/anyOf/1/properties/type"), enumNameList<describe::MeshKind>());
    EXPECT_EQ(schemaEnum("scene.schema.json", "/$defs/object/properties/queue"), enumNameList<describe::Queue>());
}

TEST(EnumTables, NamesRoundTrip) {
    EXPECT_EQ(enumName(describe::CubeShadowMethod::SixPass), "six_pass");
    EXPECT_EQ(enumFromName<describe::CubeShadowMethod>("six_pass"), describe::CubeShadowMethod::SixPass);
    EXPECT_FALSE(enumFromName<describe::CubeShadowMethod>("six-pass").has_value());
    EXPECT_EQ(std::string(describe::paramTypeKey(describe::ParamType::TextureCube)), "texture_cube");
}

}  // namespace
}  // namespace tessera
