// Foundation GL tests: every data effect compiles every variant, the layered cube stage fills all six faces,
// the first scene matches its golden, and shader/contract errors point at the right files and lines.
#include <filesystem>
#include <stddef.h>

#include <fstream>
#include "gl_fixture.hpp"
#include "tessera/core/text.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;
using describe::PassKind;

class Foundation : public GlTest {};

TEST_F(Foundation, EveryDataEffectCompilesEveryVariant) {
    int effects = 0;
    for (const auto& entry : fs::recursive_directory_iterator(fs::current_path() / "data" / "effects")) {
        const std::string path = fs::relative(entry.path(), fs::current_path()).string();
        if (!endsWith(path, ".effect.yaml") && !endsWith(path, ".effect.json")) continue;
        ++effects;
        auto lib = freshLibrary();
        auto fx = lib->effect(path);
        ASSERT_TRUE(fx.ok()) << fx.diagnostics().str();
        EXPECT_FALSE(fx.diagnostics().hasErrors()) << fx.diagnostics().str();
        // Built with the effect: every variant but those built when first drawn (the motion pass's), compiled below.
        std::size_t expected = 0;
        for (PassKind pass : describe::variantsOf((*fx)->desc()))
            expected += (pass == PassKind::ShadowCubeInstanced && !headless().device.viewportLayerArray) || describe::isBuiltOnDemand(pass) ? 0 : 1;
        EXPECT_EQ((*fx)->compiledVariantCount(), expected) << path;
        for (PassKind pass : describe::variantsOf((*fx)->desc())) {
            if (pass == PassKind::ShadowCubeInstanced && !headless().device.viewportLayerArray) continue;
            Diagnostics d;
            EXPECT_NE((*fx)->program(pass, {}, d), nullptr) << path << " " << describe::passKey(pass) << "\n" << d.str();
        }
    }
    EXPECT_GE(effects, 3);
}

std::vector<float> readCubeFace(const gl::Texture& cubes, int layer, int size) {
    std::vector<float> depth(static_cast<std::size_t>(size * size));
    glGetTextureSubImage(cubes.id(), 0, 0, 0, layer, size, size, 1, GL_DEPTH_COMPONENT, GL_FLOAT, static_cast<GLsizei>(depth.size() * 4),
                         depth.data());
    return depth;
}

void checkSixFaces(render::Renderer& r) {
    const int size = 64;
    for (int face = 0; face < 6; ++face) {
        const auto depth = readCubeFace(r.scene().shadows().mapsCube(), face, size);
        // The box on this face's axis is centred in it: its near side is 2.5 units away, range 10.
        const float center = depth[static_cast<std::size_t>((size / 2) * size + size / 2)];
        const float corner = depth[0];
        EXPECT_NEAR(center, 0.25f, 0.02f) << "face " << face;
        EXPECT_EQ(corner, 1.0f) << "face " << face << " should be empty at its corner";
    }
}

// The compute form's output image is declared by the engine with the format of the target it writes (no
// define): each format is its own program, and a format GLSL does not know fails at its build, not silently.
TEST_F(Foundation, ComputeOutputImageIsDeclaredWithTheTargetsFormat) {
    auto lib = freshLibrary();
    auto wide = lib->passMaterial("test#wide", "data/effects/bloom_down.effect.yaml", {}, "rgba16f");
    auto narrow = lib->passMaterial("test#narrow", "data/effects/bloom_down.effect.yaml", {}, "rgba8");
    ASSERT_TRUE(wide.ok()) << wide.diagnostics().str();
    ASSERT_TRUE(narrow.ok()) << narrow.diagnostics().str();
    const effect::CompiledProgram* a = (*wide)->drawProgram(PassKind::Compute);
    const effect::CompiledProgram* b = (*narrow)->drawProgram(PassKind::Compute);
    ASSERT_NE(a, nullptr);
    ASSERT_NE(b, nullptr);
    EXPECT_NE(a, b);
    EXPECT_NE(a->sourceHash, b->sourceHash);
    EXPECT_GE(a->interface.uniform("tessera_output") ? a->interface.uniform("tessera_output")->location : -1, 0);
    // The fragment form has no output image: one program whatever the target's format.
    EXPECT_EQ((*wide)->drawProgram(PassKind::Forward), (*narrow)->drawProgram(PassKind::Forward));
    expectCompileErrors(true);
    auto wrong = lib->passMaterial("test#wrong", "data/effects/bloom_down.effect.yaml", {}, "rgba9");
    expectCompileErrors(false);
    EXPECT_FALSE(wrong.ok());
}

TEST_F(Foundation, LayeredGeometryStageFillsAllSixCubeFaces) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "tests/data/scenes/cube_faces.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::FrameSettings frame{160, 90};
    (*renderer)->render(frame);
    ASSERT_EQ((*renderer)->scene().shadows().slots().size(), 1u);
    EXPECT_TRUE((*renderer)->scene().shadows().slots()[0].cube);
    checkSixFaces(**renderer);
}

TEST_F(Foundation, FirstSceneMatchesGolden) {
    const asset::ImageData image = renderScene("data/scenes/first.scene.yaml", 320, 180);
    ASSERT_EQ(image.width, 320);
    writeArtifact(image, "first");
    expectMatchesGolden(image, "first");
    // Control: the sun turned by about 2 degrees moves shading and the sphere's shadow.
    expectRejectedByGolden(renderScene("data/scenes/first.scene.yaml", 320, 180, 0.0f,
                                       [](render::Renderer& r) { editLight(r, 0, [&](describe::Light& l) { l.direction = glm::normalize(r.scene().desc().lights[0].direction + glm::vec3(0.035f, 0.0f, 0.0f)); }); },
                                       true),
                           "first");
}

TEST_F(Foundation, PerturbedFirstSceneFailsTheGoldenComparison) {
    // The comparison must be able to fail: move the sun a little and expect a mismatch.
    const asset::ImageData image = renderScene("data/scenes/first.scene.yaml", 320, 180, 0.0f, [](render::Renderer& r) {
        editLight(r, 0, [&](describe::Light& l) { l.direction = glm::normalize(r.scene().desc().lights[0].direction + glm::vec3(0.15f, 0.0f, 0.0f)); });
    });
    auto golden = asset::loadImage((fs::current_path() / "tests/golden/first.png").string(), 4);
    ASSERT_TRUE(golden.ok());
    const tools::CompareResult r = tools::compareImages(*golden, image, 3);
    EXPECT_FALSE(r.passes(0.999)) << r.str();
}

TEST_F(Foundation, CompileErrorInIncludedFileNamesThatFileAndLine) {
    expectCompileErrors(true);
    auto lib = freshLibrary();
    auto fx = lib->effect("tests/data/effects/include_error.effect.yaml");
    expectCompileErrors(false);
    ASSERT_FALSE(fx.ok());
    const Diagnostic& first = fx.diagnostics().items().front();
    EXPECT_EQ(first.pos.file, "tests/data/shaders/include_error/helper.glsl");
    EXPECT_EQ(first.pos.line, 4);
    EXPECT_EQ(first.sourceLine, "    float broken = c;");
    EXPECT_NE(first.str().find("tests/data/shaders/include_error/helper.glsl:4:"), std::string::npos) << first.str();
}

TEST_F(Foundation, ContractCheckReportsUndeclaredTypeMismatchAndUnused) {
    auto lib = freshLibrary();
    auto fx = lib->effect("tests/data/effects/contract.effect.yaml");
    ASSERT_FALSE(fx.ok());
    const Diagnostics& d = fx.diagnostics();
    // Undeclared sampler: at its GLSL declaration, with the effect's position as related.
    EXPECT_TRUE(d.contains("tests/data/shaders/contract.frag:2:19: error: the program uses sampler2D 'undeclaredMap', which the effect does not declare in 'parameters'"))
        << d.str();
    // Type mismatch: at the descriptor, with the GLSL position as related. (Numeric parameters cannot mismatch:
    // the engine declares the Material block from them.)
    EXPECT_TRUE(d.contains("tests/data/effects/contract.effect.yaml:9:3: error: parameter 'colorMap' is declared as texture2d but the program declares it as samplerCube (see tests/data/shaders/contract.frag:1:21)"))
        << d.str();
    EXPECT_TRUE(d.contains("tests/data/effects/contract.effect.yaml:10:3: warning: parameter 'unusedMap' is declared but the forward program does not use it"))
        << d.str();
}

// The Material block comes from the descriptor; a shader that still declares it gets one clear error at its line.
TEST_F(Foundation, AHandWrittenMaterialBlockIsAnErrorAtItsLine) {
    auto lib = freshLibrary();
    auto fx = lib->effect("tests/data/effects/handwritten_block.effect.yaml");
    ASSERT_FALSE(fx.ok());
    EXPECT_TRUE(fx.diagnostics().contains("tests/data/shaders/handwritten_block.frag:2:24: error: the engine declares the Material block from the "
                                          "effect's parameters: remove this declaration"))
        << fx.diagnostics().str();
}

// The generated block: members in declaration order at std140 offsets computed by the engine, which the
// driver's reflection confirms (Effect::buildLayout reports any disagreement as an error).
TEST_F(Foundation, GeneratedMaterialBlockMatchesTheDriversLayout) {
    for (const char* path : {"data/effects/lit.effect.yaml", "data/effects/ocean.effect.yaml", "data/effects/terrain.effect.yaml"}) {
        auto fx = library().effect(path);
        ASSERT_TRUE(fx.ok()) << fx.diagnostics().str();
        Diagnostics d;
        const effect::CompiledProgram* p = (*fx)->program(PassKind::Forward, {}, d);
        ASSERT_NE(p, nullptr) << d.str();
        const effect::BlockInfo* block = p->interface.block("Material");
        ASSERT_NE(block, nullptr) << path;
        EXPECT_EQ(block->dataSize, (*fx)->materialBlockSize()) << path;
        int checked = 0;
        for (const effect::ParameterSlot& slot : (*fx)->slots()) {
            const effect::UniformInfo* u = p->interface.uniform(slot.name);
            if (slot.offset < 0 || !u) continue;
            EXPECT_EQ(u->offset, slot.offset) << path << " " << slot.name;
            if (slot.arraySize > 0) {
                EXPECT_EQ(u->arrayStride, slot.arrayStride) << path << " " << slot.name;
            }
            ++checked;
        }
        EXPECT_GE(checked, 5) << path;
    }
}

TEST_F(Foundation, EngineBlockLayoutsMatchReflection) {
    auto fx = library().effect("data/effects/lit.effect.yaml");
    ASSERT_TRUE(fx.ok()) << fx.diagnostics().str();
    Diagnostics d;
    const effect::CompiledProgram* p = (*fx)->program(PassKind::Forward, {}, d);
    ASSERT_NE(p, nullptr);
    auto offset = [&](const std::string& name) {
        const effect::UniformInfo* u = p->interface.uniform(name);
        return u ? u->offset : -1;
    };
    EXPECT_EQ(offset("Frame.cameraViewProjection"), static_cast<GLint>(offsetof(render::FrameBlock, cameraViewProjection)));
    EXPECT_EQ(offset("Frame.cameraPosition"), static_cast<GLint>(offsetof(render::FrameBlock, cameraPosition)));
    EXPECT_EQ(offset("Frame.clip"), static_cast<GLint>(offsetof(render::FrameBlock, clip)));
    EXPECT_EQ(offset("Frame.previousViewProjection"), static_cast<GLint>(offsetof(render::FrameBlock, previousViewProjection)));
    EXPECT_EQ(offset("Frame.temporal"), static_cast<GLint>(offsetof(render::FrameBlock, temporal)));
    EXPECT_EQ(offset("Lights.count"), static_cast<GLint>(offsetof(render::LightsBlock, count)));
    EXPECT_EQ(offset("Lights.ambient"), static_cast<GLint>(offsetof(render::LightsBlock, ambient)));
    EXPECT_EQ(offset("Lights.directional"), static_cast<GLint>(offsetof(render::LightsBlock, directional)));
    EXPECT_EQ(offset("Lights.clusterInverseProjection"), static_cast<GLint>(offsetof(render::LightsBlock, clusterInverseProjection)));
    EXPECT_EQ(offset("Lights.cascades[0].matrix"), static_cast<GLint>(offsetof(render::LightsBlock, cascades)));
    EXPECT_EQ(offset("Lights.sunRadiance"), static_cast<GLint>(offsetof(render::LightsBlock, sunRadiance)));
    // The light list (std430 storage buffer): LightData's stride and members.
    const GLuint program = p->program.id();
    auto bufferVariable = [&](const char* name, GLenum property) {
        const GLuint index = glGetProgramResourceIndex(program, GL_BUFFER_VARIABLE, name);
        GLint value = -1;
        if (index != GL_INVALID_INDEX) glGetProgramResourceiv(program, GL_BUFFER_VARIABLE, index, 1, &property, 1, nullptr, &value);
        return value;
    };
    EXPECT_EQ(bufferVariable("tessera_lightItems[0].shadowMatrix", GL_OFFSET), static_cast<GLint>(offsetof(render::LightData, shadowMatrix)));
    EXPECT_EQ(bufferVariable("tessera_lightItems[0].shadowBias", GL_OFFSET), static_cast<GLint>(offsetof(render::LightData, shadowBias)));
    EXPECT_EQ(bufferVariable("tessera_lightItems[0].positionType", GL_TOP_LEVEL_ARRAY_STRIDE), static_cast<GLint>(sizeof(render::LightData)));
    EXPECT_EQ(p->interface.block("Lights")->dataSize, static_cast<GLint>(sizeof(render::LightsBlock)));
    EXPECT_EQ(p->interface.block("Frame")->dataSize, static_cast<GLint>(sizeof(render::FrameBlock)));
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// A compile-time switch edited in the inspector builds its variants at once (edit time) and reports their
// problems; the draw path never compiles, and a switch that does not build leaves the last good one drawing.
TEST_F(Foundation, SwitchEditsBuildTheirVariantsAtOnceAndKeepTheLastGoodOne) {
    auto lib = freshLibrary();
    auto made = lib->passMaterial("test#switch", "tests/data/effects/switch.effect.yaml", {}, {});
    ASSERT_TRUE(made.ok()) << made.diagnostics().str();
    effect::Material& m = **made;
    const effect::CompiledProgram* good = m.drawProgram(PassKind::Forward);
    ASSERT_NE(good, nullptr);
    expectCompileErrors(true);
    ASSERT_TRUE(m.set("broken", {1.0f}));  // the new permutation is compiled here, at edit time
    expectCompileErrors(false);
    EXPECT_TRUE(m.switchDiagnostics().hasErrors());
    EXPECT_NE(m.switchDiagnostics().str().find("tests/data/shaders/switch.frag:4:"), std::string::npos) << m.switchDiagnostics().str();
    EXPECT_EQ(m.drawProgram(PassKind::Forward), good) << "the last good permutation keeps drawing";
    ASSERT_TRUE(m.set("broken", {0.0f}));
    EXPECT_FALSE(m.switchDiagnostics().hasErrors()) << m.switchDiagnostics().str();
    EXPECT_EQ(m.drawProgram(PassKind::Forward), good);
}

// Issue #20: a camera looking straight down rendered only the clear colour (lookAt with a parallel up).
TEST_F(Foundation, ACameraLookingStraightDownSeesTheFloor) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_top_view";
    std::filesystem::create_directories(folder);
    const std::string scene = (folder / "top.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr_blend.pipeline.yaml\n"
                            "camera: {position: [0, 20, 0], target: [0, 0.5, 0]}\nambient: [0, 0, 0]\nobjects:\n"
                            "  - {name: floor, mesh: {type: box, size: [40, 1, 40]}, material: tests/data/materials/pbr_white.material.yaml}\n";
    const auto hdr = renderTargetFloat(scene, "hdr", 32, 32);
    ASSERT_EQ(hdr.size(), 32u * 32u * 4u);
    // No light, no environment: the floor is black where the clear colour is (0.2, 0.4, 0.6).
    int floor = 0;
    for (std::size_t i = 0; i < hdr.size(); i += 4) floor += hdr[i + 2] < 0.01f;
    EXPECT_EQ(floor, 32 * 32) << "the floor fills the view";
}

}  // namespace
}  // namespace tessera::testing
