// Scene descriptors: lights, objects, meshes, each error with its message and position.
#include <cmath>
#include <filesystem>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::describe {
namespace {

using test::document;
using test::failureOf;
using test::firstError;

// Two lines; lights and objects start on line 3.
const std::string kHeader = "schema: scene/1\npipeline: p.pipeline.yaml\n";

Diagnostics errorsOf(const std::string& text) { return failureOf(parseScene(document("s.scene.yaml", text))); }

std::string lights(int count, const std::string& type = "point") {
    std::string out = "lights:\n";
    for (int i = 0; i < count; ++i) out += "  - {type: " + type + ", position: [" + std::to_string(i) + ", 1, 0]}\n";
    return out;
}

// A camera that composes a frame (glTF's aspectRatio) keeps all of it in any view: in a narrower view the point at the
// frame's side edge, tan(xfov / 2) = aspectRatio tan(yfov / 2) off the axis at unit distance, lands on the view's side edge;
// in a wider one the vertical field is the camera's own. Orthographic: xmag = aspectRatio ymag the same way.
TEST(SceneDesc, ACamerasAspectRatioKeepsItsFrameWhole) {
    Camera c;
    c.fovDegrees = 40.0f;
    c.aspectRatio = 2.0f;
    c.nearPlane = 0.1f;
    c.farPlane = 100.0f;
    const float halfY = std::tan(glm::radians(20.0f)), halfX = 2.0f * halfY;
    auto ndc = [](const glm::mat4& p, glm::vec3 v) {
        const glm::vec4 clip = p * glm::vec4(v, 1.0f);
        return glm::vec2(clip) / clip.w;
    };
    for (float aspect : {1.0f, 0.5f, 1.5f}) {  // narrower than the frame: its sides fit exactly
        const glm::vec2 edge = ndc(c.projection(aspect), {halfX, 0.0f, -1.0f});
        EXPECT_NEAR(edge.x, 1.0f, 1e-5f) << "view aspect " << aspect;
        EXPECT_LT(ndc(c.projection(aspect), {0.0f, halfY, -1.0f}).y, 1.0f) << "the frame's top is inside the view";
    }
    for (float aspect : {2.0f, 3.0f}) {  // as wide or wider: the top edge is the camera's yfov
        EXPECT_NEAR(ndc(c.projection(aspect), {0.0f, halfY, -1.0f}).y, 1.0f, 1e-5f) << "view aspect " << aspect;
        EXPECT_LE(ndc(c.projection(aspect), {halfX, 0.0f, -1.0f}).x, 1.0f + 1e-5f);
        EXPECT_FLOAT_EQ(c.fovYDegrees(aspect), 40.0f);
    }
    c.aspectRatio = 0.0f;  // none: the vertical field whatever the view
    EXPECT_NEAR(ndc(c.projection(0.5f), {0.0f, halfY, -1.0f}).y, 1.0f, 1e-5f);
    c.orthographic = true;
    c.orthoHalfHeight = 1.5f;
    c.aspectRatio = 2.0f;  // xmag 3, ymag 1.5
    EXPECT_NEAR(ndc(c.projection(1.0f), {3.0f, 0.0f, -1.0f}).x, 1.0f, 1e-5f);
    EXPECT_NEAR(ndc(c.projection(2.5f), {0.0f, 1.5f, -1.0f}).y, 1.0f, 1e-5f);
}

TEST(SceneDesc, ThousandsOfLightsAreAllowed) {
    auto scene = parseScene(document("s.scene.yaml", kHeader + lights(static_cast<int>(kMaxLights))));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    ASSERT_EQ(scene->lights.size(), kMaxLights);
    EXPECT_EQ(scene->lights[1023].position, glm::vec3(1023, 1, 0));
    EXPECT_EQ(scene->lights[1023].name, "light 1023");
    EXPECT_EQ(scene->lights[1023].pos.str(), "s.scene.yaml:1027:5");
}

TEST(SceneDesc, ALightBeyondTheLimitIsAnError) {
    const auto d = errorsOf(kHeader + lights(static_cast<int>(kMaxLights) + 1));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "s.scene.yaml:4100:5: error: too many lights: a scene holds at most 4096, this is light 4097");
}

TEST(SceneDesc, ANinthDirectionalLightIsAnError) {
    ASSERT_TRUE(parseScene(document("s.scene.yaml", kHeader + lights(8, "directional"))));
    const auto d = errorsOf(kHeader + lights(9, "directional"));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d),
              "s.scene.yaml:12:5: error: too many directional lights: a scene holds at most 8 (they light every pixel), 'light 8' is directional light 9");
}

TEST(SceneDesc, MissingPipelineAndSchema) {
    const auto d = errorsOf("objects: []\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "s.scene.yaml:1:1: error: missing 'schema: scene/1' (every file names its schema version)");
    EXPECT_EQ(d.items()[1].str(), "s.scene.yaml:1:1: error: scene is missing the required key 'pipeline'");
}

TEST(SceneDesc, LightTypeIsRequiredAndChecked) {
    const auto d = errorsOf(kHeader + "lights:\n  - {position: [0, 1, 0]}\n  - {type: sun}\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "s.scene.yaml:4:5: error: light is missing the required key 'type'");
    EXPECT_EQ(d.items()[1].str(), "s.scene.yaml:5:12: error: unknown light type 'sun' (expected: directional, point, spot)");
}

// Hostile input #18: negative colours rendered wrong (a PBR scene black or magenta) and validated as fine.
TEST(SceneDesc, NegativeOrNonFiniteColoursAreErrorsWhereTheyAreWritten) {
    const auto d = errorsOf(kHeader + "ambient: [0.1, -0.2, 0.1]\n"
                                      "environment: {color: [-1, 0, 0], sky: {ground: [0.3, -0.3, 0.3]}, fog: {density: 0.001, color: [1, 1, -5]}}\n"
                                      "lights:\n  - {type: point, color: [1, .nan, 1]}\n  - {type: point, color: [-0.5, 1, 1]}\n");
    EXPECT_TRUE(d.contains("s.scene.yaml:3:10: error: ambient is a colour in linear RGB: three numbers from 0 to 1e6 (above 1 for HDR), found [0.1, -0.2, 0.1]")) << d.str();
    EXPECT_TRUE(d.contains("s.scene.yaml:4:22: error: the environment's color is a colour")) << d.str();
    EXPECT_TRUE(d.contains("the sky's ground albedo is a colour")) << d.str();
    EXPECT_TRUE(d.contains("the fog's color is a colour")) << d.str();
    EXPECT_TRUE(d.contains("s.scene.yaml:6:")) << "a NaN colour component is an error: " << d.str();
    EXPECT_TRUE(d.contains("s.scene.yaml:7:26: error: a light's color is a colour in linear RGB: three numbers from 0 to 1e6 (above 1 for HDR), found [-0.5, 1, 1]")) << d.str();
    // HDR colours above 1 stay fine.
    auto fine = parseScene(document("s.scene.yaml", kHeader + "ambient: [0, 0, 0]\nlights:\n  - {type: point, color: [40, 20, 0]}\n"));
    ASSERT_TRUE(fine) << fine.diagnostics().str();
    EXPECT_EQ(fine->lights[0].color, glm::vec3(40, 20, 0));
}

TEST(SceneDesc, UnknownLightKeySuggestsTheNearest) {
    const auto d = errorsOf(kHeader + "lights:\n  - type: point\n    colour: [1, 0, 0]\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "s.scene.yaml:5:5: error: unknown key 'colour' in light (did you mean 'color'?)");
}

TEST(SceneDesc, OutOfRangeValuesNameTheLimits) {
    const auto d = errorsOf(kHeader + "lights:\n  - {type: spot, shadow: {size: 9000, pcf_radius: 5}}\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "s.scene.yaml:4:33: error: shadow size must be between 16 and 8192");
    EXPECT_EQ(d.items()[1].str(), "s.scene.yaml:4:51: error: pcf_radius must be between 0 and 4");
}

TEST(SceneDesc, SpotInnerAngleBeyondOuter) {
    const auto d = errorsOf(kHeader + "lights:\n  - {type: spot, inner_angle: 40, outer_angle: 30}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "s.scene.yaml:4:5: error: inner_angle must not exceed outer_angle");
}

TEST(SceneDesc, ZeroDirection) {
    const auto d = errorsOf(kHeader + "lights:\n  - {type: directional, direction: [0, 0, 0]}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "s.scene.yaml:4:5: error: light direction must not be zero");
}

TEST(SceneDesc, ObjectsNeedMeshAndMaterial) {
    const auto d = errorsOf(kHeader + "objects:\n  - name: a\n    mesh: cube\n");
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "s.scene.yaml:5:11: error: unknown mesh type 'cube' (expected: patch_grid, sphere, box, cylinder, model)");
    EXPECT_EQ(d.items()[1].str(), "s.scene.yaml:4:5: error: object is missing the required key 'material'");
}

TEST(SceneDesc, ModelMeshNeedsAFile) {
    const auto d = errorsOf(kHeader + "objects:\n  - {mesh: {type: model}, material: m.yaml}\n");
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(firstError(d), "s.scene.yaml:4:12: error: a model mesh needs 'file'");
}

TEST(SceneDesc, ModelObjectsPlaceAWholeFileWithRetunes) {
    auto scene = parseScene(document("s.scene.yaml", kHeader +
                                                         "objects:\n"
                                                         "  - {name: a, model: x.glb}\n"
                                                         "  - name: b\n"
                                                         "    model:\n"
                                                         "      file: y.gltf\n"
                                                         "      animation: none\n"
                                                         "      lights: false\n"
                                                         "      materials:\n"
                                                         "        Tire: data/materials/rubber.material.yaml\n"
                                                         "        Body: {roughnessFactor: 0.2, baseColorFactor: [1, 0, 0, 1], baseColorTexture: t.png}\n"));
    ASSERT_TRUE(scene.ok()) << scene.diagnostics().str();
    ASSERT_EQ(scene->objects.size(), 2u);
    ASSERT_TRUE(scene->objects[0].model.has_value());
    EXPECT_EQ(scene->objects[0].model->file, "x.glb");
    EXPECT_TRUE(scene->objects[0].model->animations.empty());
    const ModelPlacement& b = *scene->objects[1].model;
    EXPECT_EQ(b.file, "y.gltf");
    ASSERT_EQ(b.animations.size(), 1u);
    EXPECT_EQ(b.animations[0].name, "none");
    EXPECT_FALSE(b.lights);
    ASSERT_EQ(b.materials.size(), 2u);
    EXPECT_EQ(b.materials[0].name, "Tire");
    EXPECT_EQ(b.materials[0].file, "data/materials/rubber.material.yaml");
    EXPECT_EQ(b.materials[0].pos.line, 11);
    // Kept as written: typed against the PBR effect when the model loads (tests/gl: ModelRetunes...).
    ASSERT_TRUE(b.materials[1].parameters.isMap());
    ASSERT_EQ(b.materials[1].parameters.size(), 3u);
    EXPECT_EQ(b.materials[1].parameters.keys()[0].text(), "roughnessFactor");
    EXPECT_TRUE(b.materials[1].parameters.items()[1].isSequence());
    EXPECT_EQ(b.materials[1].parameters.items()[2].text(), "t.png");
}

TEST(SceneDesc, ModelObjectErrors) {
    auto d = errorsOf(kHeader + "objects:\n  - {model: x.glb, material: m.yaml}\n");
    EXPECT_NE(firstError(d).find("an object with 'model' takes its meshes and materials from the model file; remove 'material'"), std::string::npos) << d.str();
    d = errorsOf(kHeader + "objects:\n  - {model: {materials: {}}}\n");
    EXPECT_NE(firstError(d).find("model is missing the required key 'file'"), std::string::npos) << d.str();
    d = errorsOf(kHeader + "objects:\n  - {model: {file: x.glb, materials: [a]}}\n");
    EXPECT_NE(firstError(d).find("materials must map the model's material names"), std::string::npos) << d.str();
    d = errorsOf(kHeader + "objects:\n  - {model: {file: x.glb, animaton: 0}}\n");
    EXPECT_NE(firstError(d).find("did you mean 'animation'"), std::string::npos) << d.str();
}

TEST(SceneDesc, AModelFileIsAScene) {
    EXPECT_TRUE(isModelPath("a/b.GLB"));
    EXPECT_TRUE(isModelPath("x.gltf"));
    EXPECT_FALSE(isModelPath("x.scene.yaml"));
    const SceneDesc s = modelViewerScene("m/car.glb", 2);
    EXPECT_TRUE(s.modelView.active);
    EXPECT_EQ(s.modelView.camera, 2);
    EXPECT_TRUE(s.modelView.cameraGiven);
    EXPECT_EQ(s.pipeline, "data/pipelines/forward.pipeline.yaml");
    EXPECT_EQ(s.environment.source, EnvironmentSource::Sky);
    ASSERT_EQ(s.lights.size(), 1u);
    EXPECT_EQ(s.lights[0].type, LightType::Directional);
    ASSERT_EQ(s.objects.size(), 1u);
    EXPECT_EQ(s.objects[0].name, "car");
    EXPECT_EQ(s.objects[0].model->file, "m/car.glb");
    auto missing = loadScene("no/such.glb", asset::AssetRoots("."));
    ASSERT_FALSE(missing.ok());
    EXPECT_EQ(firstError(missing.diagnostics()), "no/such.glb: error: model file does not exist");
}

TEST(SceneDesc, ObjectValuesAndDefaults) {
    auto scene = parseScene(document("s.scene.yaml", kHeader +
                                                         "objects:\n"
                                                         "  - mesh: {type: box, size: [1, 2, 3]}\n"
                                                         "    material: m.material.yaml\n"
                                                         "    transform: {position: [1, 2, 3], rotation: [0, 90, 0], scale: 2}\n"
                                                         "    queue: transparent\n"
                                                         "    cast_shadows: false\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    ASSERT_EQ(scene->objects.size(), 1u);
    const Object& o = scene->objects[0];
    EXPECT_EQ(o.name, "object 0");
    EXPECT_EQ(o.mesh.kind, MeshKind::Box);
    EXPECT_EQ(o.mesh.boxSize, glm::vec3(1, 2, 3));
    EXPECT_EQ(o.material, "m.material.yaml");
    EXPECT_EQ(o.materialPos.str(), "s.scene.yaml:5:15");
    EXPECT_EQ(o.transform.scale, glm::vec3(2.0f));
    EXPECT_EQ(o.queue, Queue::Transparent);
    EXPECT_FALSE(o.castShadows);
    const glm::vec4 moved = o.transform.matrix() * glm::vec4(1, 0, 0, 1);  // +X turned 90 degrees about Y is -Z
    EXPECT_NEAR(moved.x, 1.0f, 1e-5f);
    EXPECT_NEAR(moved.y, 2.0f, 1e-5f);
    EXPECT_NEAR(moved.z, 3.0f - 2.0f, 1e-5f);
}

TEST(SceneDesc, FirstSceneLoadsFromTheProject) {
    const asset::AssetRoots roots(std::filesystem::current_path().string());
    auto scene = loadScene("data/scenes/first.scene.yaml", roots);
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    EXPECT_EQ(scene->pipeline, "data/pipelines/forward.pipeline.yaml");
    ASSERT_EQ(scene->lights.size(), 2u);
    EXPECT_EQ(scene->lights[0].type, LightType::Directional);
    EXPECT_NEAR(glm::length(scene->lights[0].direction), 1.0f, 1e-6f);
    EXPECT_TRUE(scene->lights[0].shadow.enabled);
    EXPECT_EQ(scene->lights[1].shadow.size, 256);
    ASSERT_EQ(scene->objects.size(), 2u);
    EXPECT_EQ(scene->objects[0].mesh.kind, MeshKind::PatchGrid);
    EXPECT_EQ(scene->objects[0].mesh.cells, glm::ivec2(8, 8));
    EXPECT_EQ(scene->objects[1].mesh.segments, 48);
}

TEST(SceneDesc, ValidateNamesMissingFiles) {
    auto scene = parseScene(document("s.scene.yaml", kHeader + "objects:\n  - {mesh: sphere, material: data/materials/none.material.yaml}\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    Diagnostics d;
    validateScene(*scene, asset::AssetRoots(std::filesystem::current_path().string()), d);
    ASSERT_EQ(d.size(), 2u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "s.scene.yaml:2:11: error: pipeline file 'p.pipeline.yaml' does not exist");
    EXPECT_EQ(d.items()[1].str(), "s.scene.yaml:4:30: error: material file 'data/materials/none.material.yaml' does not exist");
}

// Issue #20: a mesh of no area drew nothing and said nothing.
TEST(SceneDesc, AMeshSizeOfZeroOrLessIsAnError) {
    for (const char* mesh : {"{type: patch_grid, size: [0, 0], cells: [2, 2]}", "{type: patch_grid, size: [4, -1]}", "{type: box, size: [1, 0, 1]}"}) {
        const auto d = errorsOf(kHeader + "objects:\n  - {mesh: " + mesh + ", material: m.material.yaml}\n");
        ASSERT_EQ(d.size(), 1u) << mesh << "\n" << d.str();
        EXPECT_NE(d.items()[0].message.find("each side of a mesh's size must be between 1e-4 and 1e6"), std::string::npos) << d.str();
        EXPECT_EQ(d.items()[0].pos.line, 4) << d.str();
    }
}

// Issue #20: a scene names files inside the asset roots only, unless a folder is allowed on purpose.
TEST(SceneDesc, PathsOutsideTheAssetRootsAreErrorsUntilAllowed) {
    auto scene = parseScene(document("s.scene.yaml", "schema: scene/1\npipeline: /etc/passwd\n"
                                                     "objects:\n  - {mesh: sphere, material: ../../outside.material.yaml}\n"
                                                     "  - {model: {file: /usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf}}\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    const std::string root = std::filesystem::current_path().string();
    asset::AssetRoots roots(root);
    Diagnostics d;
    validateScene(*scene, roots, d);
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].str(), "s.scene.yaml:2:11: error: pipeline file '/etc/passwd' is outside the asset roots (searched the project root " + root +
                                      "); allow its folder on purpose with --allow-root DIR");
    EXPECT_EQ(d.items()[1].pos.str(), "s.scene.yaml:4:30");
    EXPECT_NE(d.items()[1].message.find("material file '../../outside.material.yaml' is outside the asset roots"), std::string::npos) << d.str();
    EXPECT_NE(d.items()[2].message.find("model file '/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured.gltf' is outside"), std::string::npos) << d.str();
    // Allowed on purpose: the model is found; a folder that merely starts with an allowed one's name is not inside it.
    roots.allow("/usr/share/assimp/models");
    roots.allow("/et");
    Diagnostics allowed;
    validateScene(*scene, roots, allowed);
    ASSERT_EQ(allowed.size(), 2u) << allowed.str();
    EXPECT_NE(allowed.items()[0].message.find("searched the project root " + root + ", /usr/share/assimp/models, /et)"), std::string::npos) << allowed.str();
}

}  // namespace
}  // namespace tessera::describe

namespace tessera::describe {
namespace {

TEST(SceneDesc, ShadowBiasInMetresTexelsAndCascades) {
    auto scene = parseScene(document("s.scene.yaml", kHeader +
                                                         "lights:\n"
                                                         "  - {type: directional, shadow: {depth_bias: 0.02, normal_bias: 0.5, slope_bias: 2, cascades: 3, "
                                                         "distance: 80, split: 0.6, blend: 0.2}}\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    const ShadowSettings& s = scene->lights[0].shadow;
    EXPECT_TRUE(s.enabled);
    EXPECT_FLOAT_EQ(s.depthBias, 0.02f);
    EXPECT_FLOAT_EQ(s.normalBias, 0.5f);
    EXPECT_FLOAT_EQ(s.slopeBias, 2.0f);
    EXPECT_FLOAT_EQ(s.legacyBias, -1.0f);
    EXPECT_EQ(s.cascades, 3);
    EXPECT_FLOAT_EQ(s.cascadeDistance, 80.0f);
    EXPECT_FLOAT_EQ(s.cascadeSplit, 0.6f);
    EXPECT_FLOAT_EQ(s.cascadeBlend, 0.2f);
}

TEST(SceneDesc, OldShadowBiasLoadsWithAWarning) {
    auto scene = parseScene(document("s.scene.yaml", kHeader + "lights:\n  - {type: point, shadow: {size: 512, bias: 0.002}}\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    EXPECT_FLOAT_EQ(scene->lights[0].shadow.legacyBias, 0.002f);
    const std::string text = scene.diagnostics().str();
    EXPECT_NE(text.find("s.scene.yaml:4:45: warning: shadow 'bias' is in light-space depth units"), std::string::npos) << text;
}

TEST(SceneDesc, ShadowBiasErrors) {
    EXPECT_EQ(firstError(errorsOf(kHeader + "lights:\n  - {type: point, shadow: {bias: 0.002, depth_bias: 0.01}}\n")),
              "s.scene.yaml:4:34: error: shadow: give depth_bias (metres) or the old bias, not both");
    EXPECT_EQ(firstError(errorsOf(kHeader + "lights:\n  - {type: spot, shadow: {cascades: 2}}\n")),
              "s.scene.yaml:4:5: error: shadow cascades are for directional lights ('light 0' is not one)");
    std::string many = kHeader + "lights:\n";
    for (int i = 0; i < 3; ++i) many += "  - {type: directional, shadow: {cascades: 4}}\n";
    EXPECT_EQ(firstError(errorsOf(many)),
              "s.scene.yaml:6:5: error: too many shadow cascades: the directional lights of a scene share 8, 'light 2' brings the total to 12");
}

TEST(SceneDesc, EnvironmentKinds) {
    auto sky = parseScene(document("s.scene.yaml", kHeader +
                                                       "environment: {sky: {turbidity: 4, ground: [0.1, 0.2, 0.3], sun: key, sun_disc: false}, intensity: 2, size: 256}\n"
                                                       "lights:\n  - {name: fill, type: directional, direction: [0, -1, 0]}\n"
                                                       "  - {name: key, type: directional, direction: [1, -1, 0]}\n"));
    ASSERT_TRUE(sky) << sky.diagnostics().str();
    EXPECT_EQ(sky->environment.source, EnvironmentSource::Sky);
    EXPECT_EQ(sky->environment.sky.turbidity, 4.0f);
    EXPECT_EQ(sky->environment.sky.ground, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FALSE(sky->environment.sky.sunDisc);
    EXPECT_EQ(sky->environment.size, 256);
    ASSERT_NE(sky->sun(), nullptr);
    EXPECT_EQ(sky->sun()->name, "key") << "the sky follows the light it names, not the first";
    EXPECT_NEAR(sky->sunDirection().y, 0.7071f, 1e-4f);
    auto image = parseScene(document("s.scene.yaml", kHeader + "environment: {image: e.hdr, rotation: 90}\n"));
    ASSERT_TRUE(image) << image.diagnostics().str();
    EXPECT_EQ(image->environment.source, EnvironmentSource::Image);
    EXPECT_EQ(image->environment.image, "e.hdr");
    EXPECT_EQ(image->environment.imagePos.str(), "s.scene.yaml:3:22");
    EXPECT_EQ(image->environment.rotationDegrees, 90.0f);
    auto off = parseScene(document("s.scene.yaml", kHeader + "environment: {sky: false, color: [1, 0, 0]}\n"));
    ASSERT_TRUE(off) << off.diagnostics().str();
    EXPECT_EQ(off->environment.source, EnvironmentSource::Uniform);
    EXPECT_EQ(off->sun(), nullptr);
    EXPECT_EQ(off->environment.fog.density, 0.0f) << "no fog unless asked for";
    auto fog = parseScene(document("s.scene.yaml", kHeader + "environment: {sky: true, fog: {density: 0.001, height: 2, falloff: 50, color: [1, 0.9, 0.8]}}\n"));
    ASSERT_TRUE(fog) << fog.diagnostics().str();
    EXPECT_EQ(fog->environment.fog.density, 0.001f);
    EXPECT_EQ(fog->environment.fog.height, 2.0f);
    EXPECT_EQ(fog->environment.fog.falloff, 50.0f);
    EXPECT_EQ(fog->environment.fog.color, glm::vec3(1.0f, 0.9f, 0.8f));
}

TEST(SceneDesc, EnvironmentErrors) {
    EXPECT_EQ(firstError(errorsOf(kHeader + "environment: {sky: true, image: e.hdr}\n")),
              "s.scene.yaml:3:33: error: an environment is either a sky or an image, not both (remove 'sky' or 'image')");
    EXPECT_EQ(firstError(errorsOf(kHeader + "environment: {image: e.hdr, size: 100}\n")),
              "s.scene.yaml:3:35: error: environment size must be a power of two from 16 to 1024, found 100");
    EXPECT_EQ(firstError(errorsOf(kHeader + "environment: {sky: {sun: moon}}\n")),
              "s.scene.yaml:3:26: error: the sky follows the directional light 'moon', which the scene does not have");
    EXPECT_EQ(firstError(errorsOf(kHeader + "environment: {sky: {turbidity: 20}}\n")).substr(0, 59),
              "s.scene.yaml:3:32: error: sky turbidity must be between 1.7");
    EXPECT_NE(firstError(errorsOf(kHeader + "environment: {sky: {haze: 2}}\n")).find("unknown key 'haze'"), std::string::npos);
    EXPECT_EQ(firstError(errorsOf(kHeader + "environment: {fog: {density: -1}}\n")).substr(0, 63),
              "s.scene.yaml:3:30: error: fog density (per metre) must be betwe");
    EXPECT_NE(firstError(errorsOf(kHeader + "environment: {fog: {thickness: 2}}\n")).find("unknown key 'thickness'"), std::string::npos);
}

TEST(SceneDesc, NumbersBeyondAFloatAreErrorsNotInfinity) {
    // Issue #20: 1e39 is a finite double, but infinity once stored as the float the renderer uses.
    EXPECT_EQ(firstError(errorsOf(kHeader + "ambient: [1e39, 0, 0]\n")), "s.scene.yaml:3:11: error: number 1e39 is outside the range of a 32-bit float (about 3.4e38)");
    EXPECT_EQ(firstError(errorsOf(kHeader + "objects:\n  - {name: o, mesh: {type: sphere}, material: m.material.yaml, transform: {scale: [1e39, 1, 1]}}\n")).substr(0, 28),
              "s.scene.yaml:4:84: error: nu");
}

TEST(SceneDesc, PatchGridCellsAreWholeAndBounded) {
    auto d = errorsOf(kHeader + "objects:\n  - {mesh: {type: patch_grid, cells: [1.9, 1.9]}, material: m.yaml}\n");
    EXPECT_EQ(firstError(d), "s.scene.yaml:4:38: error: cells must be whole numbers, found 1.9 x 1.9");
    d = errorsOf(kHeader + "objects:\n  - {mesh: {type: patch_grid, cells: [1024, 1024]}, material: m.yaml}\n");
    EXPECT_NE(firstError(d).find("a patch grid has at most 65536 cells (e.g. 256 x 256), found 1024 x 1024"), std::string::npos) << d.str();
    auto ok = parseScene(document("s.scene.yaml", kHeader + "objects:\n  - {mesh: {type: patch_grid, cells: [256, 256]}, material: m.yaml}\n"));
    EXPECT_TRUE(ok.ok()) << ok.diagnostics().str();
}

TEST(SceneDesc, DegenerateCamerasLightsAndScalesAreErrors) {
    // Issue #20: each of these rendered a blank or white frame with exit code 0.
    EXPECT_EQ(firstError(errorsOf(kHeader + "camera: {position: [1, 2, 3], target: [1, 2, 3]}\n")),
              "s.scene.yaml:3:9: error: the camera's target is its position: it looks nowhere");
    EXPECT_NE(firstError(errorsOf(kHeader + "camera: {near: 100, far: 10}\n")).find("must be nearer than its far plane"), std::string::npos);
    EXPECT_NE(firstError(errorsOf(kHeader + "camera: {near: 5, far: 5}\n")).find("must be nearer than its far plane"), std::string::npos);
    EXPECT_EQ(firstError(errorsOf(kHeader + "lights:\n  - {type: point, position: [0, 1, 0], attenuation: [0, 0, 0]}\n")),
              "s.scene.yaml:4:53: error: attenuation [0, 0, 0] divides the light by zero: give at least the constant term (e.g. [1, 0, 0])");
    EXPECT_NE(firstError(errorsOf(kHeader + "objects:\n  - {name: o, mesh: {type: sphere}, material: m.material.yaml, transform: {scale: [0, 0, 0]}}\n"))
                  .find("each scale component must be between 1e-6 and 1e6"),
              std::string::npos);
}

TEST(SceneDesc, ACameraLookingStraightDownHasAView) {
    auto scene = parseScene(document("s.scene.yaml", kHeader + "camera: {position: [0, 20, 0], target: [0, 0.5, 0]}\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    const glm::mat4 view = scene->camera.view();
    for (int c = 0; c < 4; ++c)
        for (int r = 0; r < 4; ++r) EXPECT_TRUE(std::isfinite(view[c][r])) << c << "," << r;
    // The target sits on the view axis, 19.5 in front.
    const glm::vec4 target = view * glm::vec4(0, 0.5f, 0, 1);
    EXPECT_NEAR(target.x, 0.0f, 1e-5f);
    EXPECT_NEAR(target.y, 0.0f, 1e-5f);
    EXPECT_NEAR(target.z, -19.5f, 1e-4f);
}

TEST(SceneDesc, ObjectsBeyondTheLimitAreAnErrorInBoundedTime) {
    // Issue #39 case 7: one object repeated by aliases under every size limit.
    std::string text = kHeader + "objects:\n  - &o {mesh: box, material: m.material.yaml}\n";
    text.reserve(text.size() + 8 * (kMaxObjects + 1));
    for (std::size_t i = 1; i <= kMaxObjects; ++i) text += "  - *o\n";
    const auto d = errorsOf(text);
    ASSERT_EQ(d.size(), 1u) << d.str().substr(0, 2000);
    EXPECT_EQ(firstError(d), std::string("s.scene.yaml:4:3: error: too many objects: a scene holds at most ") +
                                 std::to_string(kMaxObjects) + ", this list has " + std::to_string(kMaxObjects + 1) +
                                 " (aliases count as the objects they repeat)");
    // At the limit the same list is a scene.
    text.resize(text.size() - std::string("  - *o\n").size());
    auto scene = parseScene(document("s.scene.yaml", text));
    ASSERT_TRUE(scene) << scene.diagnostics().str().substr(0, 2000);
    EXPECT_EQ(scene->objects.size(), kMaxObjects);
}

TEST(SceneDesc, BothSpellingsOfAModelArePlacements) {
    // One way to place a model: `model:` (its own materials) and the seed's `mesh: {type: model}` with a material,
    // read as a placement of the same file that keeps the material (no animation, no lights).
    auto scene = parseScene(document("s.scene.yaml", kHeader + "objects:\n"
                                                               "  - {name: a, model: {file: m.glb, animation: walk}}\n"
                                                               "  - {name: b, mesh: {type: model, file: m.obj}, material: stone.material.yaml}\n"
                                                               "  - {name: c, mesh: {type: sphere}, material: stone.material.yaml}\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    const Object& a = scene->objects[0];
    const Object& b = scene->objects[1];
    const Object& c = scene->objects[2];
    ASSERT_TRUE(a.model && b.model);
    EXPECT_FALSE(c.model);
    EXPECT_EQ(a.model->file, "m.glb");
    ASSERT_EQ(a.model->animations.size(), 1u);
    EXPECT_EQ(a.model->animations[0].name, "walk");
    EXPECT_TRUE(a.model->lights);
    EXPECT_FALSE(a.hasMaterial());
    EXPECT_EQ(b.model->file, "m.obj");
    EXPECT_EQ(b.model->pos.str(), "s.scene.yaml:5:21") << "errors of the model point at its mesh";
    ASSERT_EQ(b.model->animations.size(), 1u);
    EXPECT_EQ(b.model->animations[0].name, "none");
    EXPECT_FALSE(b.model->lights);
    EXPECT_TRUE(b.hasMaterial());
    EXPECT_EQ(b.material, "stone.material.yaml");
    EXPECT_EQ(b.mesh.kind, MeshKind::Model) << "the spelling is kept for saving";
    EXPECT_TRUE(c.hasMaterial());
}

}  // namespace
}  // namespace tessera::describe

namespace tessera::describe {
namespace {

// `animation:` takes a name, one animation with its controls, or a list blended by weight; bad controls are errors
// with positions.
TEST(SceneDesc, AnimationChoicesWithSpeedOffsetWrapAndWeight) {
    auto scene = parseScene(document("s.scene.yaml", kHeader + "objects:\n"
                                                               "  - {name: a, model: {file: m.glb, animation: {name: walk, speed: 1.5, offset: 0.25, wrap: clamp}}}\n"
                                                               "  - name: b\n"
                                                               "    model:\n"
                                                               "      file: m.glb\n"
                                                               "      animation:\n"
                                                               "        - {name: walk, weight: 0.75}\n"
                                                               "        - wave\n"));
    ASSERT_TRUE(scene) << scene.diagnostics().str();
    const ModelPlacement& a = *scene->objects[0].model;
    ASSERT_EQ(a.animations.size(), 1u);
    EXPECT_EQ(a.animations[0].name, "walk");
    EXPECT_FLOAT_EQ(a.animations[0].speed, 1.5f);
    EXPECT_FLOAT_EQ(a.animations[0].offset, 0.25f);
    EXPECT_FALSE(a.animations[0].loop);
    const ModelPlacement& b = *scene->objects[1].model;
    ASSERT_EQ(b.animations.size(), 2u);
    EXPECT_FLOAT_EQ(b.animations[0].weight, 0.75f);
    EXPECT_TRUE(b.animations[0].loop);
    EXPECT_EQ(b.animations[1].name, "wave");
    EXPECT_FLOAT_EQ(b.animations[1].weight, 1.0f);
    EXPECT_EQ(b.animations[1].pos.line, 10);

    for (const auto& [text, message] : std::vector<std::pair<std::string, std::string>>{
             {"{name: walk, wrap: bounce}", "wrap is 'bounce' (expected loop or clamp)"},
             {"{name: walk, speed: 1000}", "speed"},
             {"{name: walk, weight: -1}", "weight"},
             {"{speed: 2}", "name"},
             {"[]", "animation is an empty list"},
             {"[{name: a, weight: 0}, {name: b, weight: 0}]", "weights add up to 0"}}) {
        auto bad = parseScene(document("s.scene.yaml", kHeader + "objects:\n  - {name: a, model: {file: m.glb, animation: " + text + "}}\n"));
        EXPECT_FALSE(bad) << text;
        EXPECT_NE(bad.diagnostics().str().find(message), std::string::npos) << text << ": " << bad.diagnostics().str();
        EXPECT_NE(bad.diagnostics().str().find("s.scene.yaml:"), std::string::npos) << "with a position";
    }
}

}  // namespace
}  // namespace tessera::describe
