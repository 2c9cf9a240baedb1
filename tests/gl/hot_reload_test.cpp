// Hot reload end to end: files are saved the way editors save them (write a temporary, rename it over the
// file), the watcher reports them, the reloader rebuilds what depends on them, and the next frame shows it.
// Everything happens in a temporary asset root holding only this test's files (an effect with an include,
// a material, a texture, a scene and a pipeline), so the project's own data is never touched and edits to
// it cannot break these tests.
#include <chrono>
#include <filesystem>

#include "gl_fixture.hpp"
#include "tessera/asset/file_watcher.hpp"
#include "tessera/asset/hdr_image.hpp"
#include "tessera/core/text.hpp"
#include "tessera/render/hot_reload.hpp"
#if TESSERA_HAVE_UI
#include "tessera/ui/material_edits.hpp"
#endif

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;
using namespace std::chrono_literals;

constexpr auto kWait = 3000ms;  // for the watcher's settled batch on a busy machine (normally ~30 ms)
constexpr int kSize = 32;

const char* const kEffect = R"(schema: effect/1
description: Hot reload test - a flat colour from an include constant, a tint and a texture.
stages: {vertex: shaders/hot/hot.vert, fragment: shaders/hot/hot.frag}
state: {cull: none, depth_test: less}
passes:
  shadow: false
parameters:
  tint:    {type: color, default: [1, 1, 1]}
  tintMap: {type: texture2d, default: white, sampler: {filter: nearest, wrap: clamp}}
)";

const char* const kMaterial = R"(schema: material/1
effect: data/hot/hot.effect.yaml
parameters:
  tint: [1, 1, 1]   # the texture decides
  tintMap: data/hot/tint.png
)";

const char* const kScene = R"(schema: scene/1
pipeline: data/hot/flat.pipeline.yaml
camera: {position: [0, 0, 3], target: [0, 0, 0], fov: 60}
objects:
  - name: quad
    mesh: {type: box, size: [4.0, 4.0, 0.01]}
    material: data/hot/hot.material.yaml
)";

const char* const kPipeline = R"(schema: pipeline/1
targets:
  color: {format: rgba8, depth: true}
passes:
  - {type: scene, queue: opaque, target: color, clear: [0, 0, 0, 1]}
output: color
)";

std::string common(const std::string& base) { return "// Shared by both stages.\nconst vec3 kBase = vec3(" + base + ");\n"; }

// The box spans +-2 in x and y: scaled into clip space it covers the whole target, no camera involved.
const char* const kVertex = R"(#include "common.glsl"
layout(location = 0) in vec3 inPosition;
out vec2 uv;
void main() {
    uv = inPosition.xy * 0.25 + 0.5;
    gl_Position = vec4(inPosition.xy * 0.5, inPosition.z * 0.1, 1.0);
}
)";

std::string fragment(const std::string& expression) {
    return "#include \"common.glsl\"\n"
           "// tint comes from the engine's Material block (generated from the effect's parameters)\n"
           "uniform sampler2D tintMap;\n"
           "in vec2 uv;\n"
           "out vec4 fragColor;\n"
           "void main() {\n"
           "    fragColor = vec4(" + expression + ", 1.0);\n"  // line 7
           "}\n";
}
const std::string kGoodExpression = "kBase * tint * texture(tintMap, uv).rgb";

asset::ImageData solidImage(std::uint8_t r, std::uint8_t g, std::uint8_t b) {
    asset::ImageData image;
    image.width = image.height = 4;
    image.channels = 4;
    image.type = asset::PixelType::U8;
    for (int i = 0; i < 16; ++i) image.bytes.insert(image.bytes.end(), {r, g, b, 255});
    return image;
}

using Rgb = std::array<int, 3>;

class HotReload : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
        mRoot = fs::temp_directory_path() / "tessera_hot_reload" / info->name();
        fs::remove_all(mRoot);
        fs::create_directories(mRoot / "data" / "hot");
        fs::create_directories(mRoot / "shaders" / "hot");
        save("data/hot/hot.effect.yaml", kEffect);
        save("data/hot/hot.material.yaml", kMaterial);
        save("data/hot/hot.scene.yaml", kScene);
        save("data/hot/flat.pipeline.yaml", kPipeline);
        save("shaders/hot/common.glsl", common("1.0"));
        save("shaders/hot/hot.vert", kVertex);
        save("shaders/hot/hot.frag", fragment(kGoodExpression));
        ASSERT_TRUE(asset::writePng((mRoot / "data/hot/tint.png").string(), solidImage(255, 255, 255)));

        render::HotReloadOptions options{asset::AssetRoots(mRoot.string()), effect::capabilitiesOf(headless().device), "data/hot/hot.scene.yaml"};
        mReloader = std::make_unique<render::HotReloader>(std::move(options), mLog);
        ASSERT_TRUE(mReloader->load()) << problems();
        auto watcher = asset::FileWatcher::create(mReloader->watchFolders());
        ASSERT_TRUE(watcher.ok()) << watcher.diagnostics().str();
        mWatcher = watcher.take();
        ASSERT_EQ(mWatcher->watchedFolders(), 4u);
    }
    void TearDown() override {
        mWatcher.reset();
        mReloader.reset();
        GlTest::TearDown();
    }

    // Saved like an editor saves: a temporary next to the file, renamed over it.
    void save(const std::string& relative, const std::string& text) {
        ASSERT_TRUE(writeFileAtomically((mRoot / relative).string(), text)) << relative;
    }
    // Waits for the watcher's batch and applies it; false when no batch came.
    bool reload() {
        const asset::FileChanges changes = mWatcher->wait(kWait);
        if (changes.empty()) return false;
        (void)mReloader->apply(changes);
        return true;
    }
    Rgb centre() {
        render::Renderer* r = mReloader->renderer();
        if (!r) return {-1, -1, -1};
        render::FrameSettings frame{kSize, kSize};
        r->render(frame);
        mLastImage = r->readOutput();
        const std::size_t at = (static_cast<std::size_t>(kSize / 2) * kSize + kSize / 2) * 4;
        return {mLastImage.bytes[at], mLastImage.bytes[at + 1], mLastImage.bytes[at + 2]};
    }
    std::string problems() const {
        std::string all;
        for (const auto& [key, d] : mReloader->problems()) all += key + ":\n" + d.str();
        return all;
    }
    const Diagnostics* problem(const std::string& key) const {
        auto it = mReloader->problems().find(key);
        return it == mReloader->problems().end() ? nullptr : &it->second;
    }

    fs::path mRoot;
    std::vector<std::string> mLogged;
    Logger mLog{[this](LogLevel level, std::string_view m) {
                    if (level >= LogLevel::Error) mLogged.emplace_back(m);
                },
                LogLevel::Info};
    std::unique_ptr<render::HotReloader> mReloader;
    std::unique_ptr<asset::FileWatcher> mWatcher;
    asset::ImageData mLastImage;
};

// A fragment edit rebuilds what reads the fragment stage only: the shadow variants (the engine's depth
// fragments) keep their linked programs - no compile, no link, no first-draw JIT on the next frame.
TEST_F(HotReload, AFragmentEditReusesTheProgramsItDidNotChange) {
    for (const char* folder : {"shaders/engine", "shaders/include"})
        fs::copy(fs::current_path() / folder, mRoot / folder, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    // The 2D shadow variant (the engine's depth fragment); hot.vert does not write the cube variants' outputs.
    std::string shadowed = kEffect;
    shadowed.replace(shadowed.find("  shadow: false"), 15, "  shadow_cube: false\n  shadow_cube_instanced: false\n  shadow_cube_face: false");
    save("data/hot/hot.effect.yaml", shadowed);
    ASSERT_TRUE(reload());
    ASSERT_TRUE(mReloader->problems().empty()) << problems();
    effect::Effect& effect = mReloader->renderer()->scene().objects()[0].material->effect();
    const std::size_t variants = effect.compiledVariantCount();
    ASSERT_EQ(variants, 2u) << "forward and the 2D shadow variant";
    EXPECT_EQ(effect.reusedProgramCount(), 1u) << "the descriptor changed the passes, not the forward program's sources or state";
    const std::size_t before = mReloader->reusedPrograms();

    save("shaders/hot/hot.frag", fragment("vec3(0.0, 1.0, 0.0)"));
    ASSERT_TRUE(reload());
    ASSERT_TRUE(mReloader->problems().empty()) << problems();
    EXPECT_EQ(centre(), (Rgb{0, 255, 0}));
    EXPECT_EQ(mReloader->reusedPrograms() - before, variants - 1) << "every shadow variant reused, the forward one rebuilt";
    EXPECT_EQ(effect.reusedProgramCount(), variants - 1);

    // A state change is not a source change: the forward program is built again with it.
    std::string culled = shadowed;
    culled.replace(culled.find("cull: none"), 10, "cull: back");
    save("data/hot/hot.effect.yaml", culled);
    ASSERT_TRUE(reload());
    EXPECT_LT(effect.reusedProgramCount(), variants) << "forward's state changed: it cannot be the old program";
    const effect::CompiledProgram* forward = effect.compiled(describe::PassKind::Forward, {});
    ASSERT_NE(forward, nullptr);
    EXPECT_EQ(forward->raster.cullFace, static_cast<GLenum>(GL_BACK));
    EXPECT_EQ(centre(), (Rgb{0, 255, 0}));
}

TEST_F(HotReload, IncludeConstantChangeShowsInTheNextFrame) {
    EXPECT_EQ(centre(), (Rgb{255, 255, 255}));
    effect::Material* material = mReloader->renderer()->scene().objects()[0].material;
    save("shaders/hot/common.glsl", common("0.0, 0.0, 1.0"));
    ASSERT_TRUE(reload()) << "the watcher reported nothing";
    EXPECT_EQ(centre(), (Rgb{0, 0, 255}));
    EXPECT_TRUE(mReloader->problems().empty()) << problems();
    ASSERT_FALSE(mReloader->history().empty());
    EXPECT_EQ(mReloader->history().back().what, "effect data/hot/hot.effect.yaml");
    // Rebuilt in place: the render object's material is the same object, and no wholesale rebuild happened.
    EXPECT_EQ(mReloader->renderer()->scene().objects()[0].material, material);
    EXPECT_EQ(mReloader->generation(), 1u);
}

TEST_F(HotReload, BrokenShaderKeepsTheLastGoodProgramAndNamesFileAndLine) {
    save("shaders/hot/common.glsl", common("0.0, 1.0, 0.0"));
    ASSERT_TRUE(reload());
    ASSERT_EQ(centre(), (Rgb{0, 255, 0}));

    expectCompileErrors(true);
    save("shaders/hot/hot.frag", fragment("kBase * undefinedThing"));
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{0, 255, 0})) << "the last good program must keep drawing";
    const Diagnostics* d = problem("effect data/hot/hot.effect.yaml");
    ASSERT_NE(d, nullptr) << problems();
    EXPECT_TRUE(d->contains("shaders/hot/hot.frag:7:")) << d->str();
    EXPECT_TRUE(d->contains("undefinedThing")) << d->str();
    EXPECT_TRUE(d->contains("fragColor = vec4(kBase * undefinedThing, 1.0);")) << "the source line is shown\n" << d->str();
    EXPECT_FALSE(mReloader->history().back().ok);
    ASSERT_FALSE(mLogged.empty()) << "the failure is logged";
    EXPECT_NE(mLogged.back().find("shaders/hot/hot.frag:7:"), std::string::npos) << mLogged.back();

    // A broken include points into the include, not into the file that includes it.
    save("shaders/hot/hot.frag", fragment(kGoodExpression));
    save("shaders/hot/common.glsl", "// Shared by both stages.\nconst vec3 kBase = vec3(1.0, 0.0, missingInInclude);\n");
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{0, 255, 0}));
    d = problem("effect data/hot/hot.effect.yaml");
    ASSERT_NE(d, nullptr) << problems();
    EXPECT_TRUE(d->contains("shaders/hot/common.glsl:2:")) << d->str();
    expectCompileErrors(false);

    save("shaders/hot/common.glsl", common("1.0, 0.0, 0.0"));
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0})) << "fixing the file recovers";
    EXPECT_TRUE(mReloader->problems().empty()) << problems();
}

TEST_F(HotReload, TextureChangesInPlaceAndADeletedOneShowsTheFallback) {
    ASSERT_TRUE(asset::writePng((mRoot / "data/hot/tint.png").string(), solidImage(0, 255, 0)));
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{0, 255, 0}));
    EXPECT_EQ(mReloader->history().back().what, "texture data/hot/tint.png");

    fs::remove(mRoot / "data/hot/tint.png");
    ASSERT_TRUE(reload());
    (void)centre();
    // The magenta-and-black checker (filtered between its cells): no green left anywhere.
    int magenta = 0, green = 0;
    for (std::size_t i = 0; i < mLastImage.bytes.size(); i += 4) {
        magenta += mLastImage.bytes[i] == 255 && mLastImage.bytes[i + 1] == 0 && mLastImage.bytes[i + 2] == 255;
        green += mLastImage.bytes[i + 1] != 0;
    }
    EXPECT_GT(magenta, kSize * kSize / 8) << writeArtifact(mLastImage, "hot_reload_fallback");
    EXPECT_EQ(green, 0);
    const Diagnostics* d = problem("texture data/hot/tint.png");
    ASSERT_NE(d, nullptr) << problems();
    EXPECT_TRUE(d->contains("texture 'data/hot/tint.png' was deleted (showing the magenta fallback)")) << d->str();

    ASSERT_TRUE(asset::writePng((mRoot / "data/hot/tint.png").string(), solidImage(255, 255, 0)));
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{255, 255, 0}));
    EXPECT_TRUE(mReloader->problems().empty()) << problems();
}

TEST_F(HotReload, MaterialFileReloadsInPlace) {
    effect::Material* material = mReloader->renderer()->scene().objects()[0].material;
    save("data/hot/hot.material.yaml", "schema: material/1\neffect: data/hot/hot.effect.yaml\nparameters:\n  tint: [1, 0, 0]\n  tintMap: data/hot/tint.png\n");
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    EXPECT_EQ(mReloader->renderer()->scene().objects()[0].material, material);
    save("data/hot/hot.material.yaml", "schema: material/1\neffect: data/hot/hot.effect.yaml\nparameters:\n  tnt: [0, 1, 0]\n");
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    const Diagnostics* d = problem("material data/hot/hot.material.yaml");
    ASSERT_NE(d, nullptr) << problems();
    EXPECT_TRUE(d->contains("data/hot/hot.material.yaml:4:3: error: effect 'data/hot/hot.effect.yaml' has no parameter 'tnt' (did you mean 'tint'?)"))
        << d->str();
}

TEST_F(HotReload, AnEditedEnvironmentImageRelightsTheScene) {
    // The environment's engine programs come from the project (this root holds only the test's files).
    const fs::path project = fs::current_path();
    for (const char* folder : {"data/effects/engine", "shaders/engine", "shaders/include"}) {
        fs::create_directories((mRoot / folder).parent_path());
        fs::copy(project / folder, mRoot / folder, fs::copy_options::recursive | fs::copy_options::overwrite_existing);
    }
    auto writeHdr = [&](float radiance) {
        asset::ImageData image = asset::ImageData::allocate(32, 16, 3, asset::PixelType::F32);
        for (int y = 0; y < 16; ++y)
            for (int x = 0; x < 32; ++x)
                for (int c = 0; c < 3; ++c) image.setSample(x, y, c, radiance);
        const std::vector<std::uint8_t> bytes = asset::encodeHdr(image);
        ASSERT_TRUE(writeFileAtomically((mRoot / "data/hot/sky.hdr").string(), std::string(bytes.begin(), bytes.end())));
    };
    writeHdr(1.0f);
    std::string scene = kScene;
    scene.insert(scene.find("objects:"), "environment: {image: data/hot/sky.hdr, size: 16}\n");
    save("data/hot/hot.scene.yaml", scene);
    ASSERT_TRUE(reload());
    ASSERT_NE(mReloader->renderer(), nullptr) << problems();
    const float uniform = render::irradianceShOfUniform(glm::vec3(1.0f))[0].x;
    EXPECT_NEAR(mReloader->renderer()->scene().environment().irradianceSh()[0].x, uniform, 0.01f * uniform) << problems();
    // Saving the image (not the scene) relights it: a quarter of the radiance, a quarter of the irradiance.
    writeHdr(0.25f);
    ASSERT_TRUE(reload());
    EXPECT_NEAR(mReloader->renderer()->scene().environment().irradianceSh()[0].x, 0.25f * uniform, 0.01f * uniform) << problems();
    EXPECT_NE(mReloader->history().back().what.find("sky.hdr changed"), std::string::npos) << mReloader->history().back().what;
}

TEST_F(HotReload, SceneFileRebuildsTheRendererAndKeepsTheCamera) {
    editCamera(*mReloader->renderer(), [&](describe::Camera& c) { c.position = {1.0f, 2.0f, 3.0f}; });
    std::string scene = kScene;
    scene.replace(scene.find("[4.0, 4.0, 0.01]"), 16, "[1.0, 1.0, 0.01]");  // a quarter of the target, centred
    save("data/hot/hot.scene.yaml", scene);
    ASSERT_TRUE(reload());
    EXPECT_EQ(mReloader->generation(), 2u);
    EXPECT_EQ(centre(), (Rgb{255, 255, 255}));
    EXPECT_EQ(mLastImage.bytes[0], 0) << "the corner is background now";
    EXPECT_EQ(mReloader->renderer()->scene().desc().camera.position, glm::vec3(1.0f, 2.0f, 3.0f));

    save("data/hot/hot.scene.yaml", "schema: scene/1\npipeline: data/hot/flat.pipeline.yaml\nobjects:\n  - name: quad\n    mesh: {type: bx}\n");
    ASSERT_TRUE(reload());
    EXPECT_EQ(mReloader->generation(), 2u) << "a broken scene must not replace the live one";
    EXPECT_EQ(centre(), (Rgb{255, 255, 255}));
    ASSERT_NE(problem("scene"), nullptr);
    EXPECT_TRUE(problem("scene")->contains("data/hot/hot.scene.yaml:5:")) << problems();

    save("data/hot/hot.scene.yaml", kScene);
    ASSERT_TRUE(reload());
    EXPECT_EQ(mReloader->generation(), 3u);
    EXPECT_TRUE(mReloader->problems().empty()) << problems();
    EXPECT_EQ(mReloader->renderer()->scene().desc().camera.position, glm::vec3(1.0f, 2.0f, 3.0f));
}

// Live GL objects, counted by asking GL about every name up to a bound past the highest one in use (Mesa
// hands out names in increasing order). Programs and shaders share one namespace.
int liveGlObjects() {
    GLuint probe[6] = {};
    glCreateBuffers(1, &probe[0]);
    glCreateTextures(GL_TEXTURE_2D, 1, &probe[1]);
    glCreateVertexArrays(1, &probe[2]);
    glCreateFramebuffers(1, &probe[3]);
    glCreateSamplers(1, &probe[4]);
    probe[5] = glCreateProgram();
    GLuint bound = 0;
    for (GLuint p : probe) bound = std::max(bound, p);
    glDeleteBuffers(1, &probe[0]);
    glDeleteTextures(1, &probe[1]);
    glDeleteVertexArrays(1, &probe[2]);
    glDeleteFramebuffers(1, &probe[3]);
    glDeleteSamplers(1, &probe[4]);
    glDeleteProgram(probe[5]);
    bound = std::max<GLuint>(bound + 4096, 65536);
    int live = 0;
    for (GLuint id = 1; id < bound; ++id)
        live += glIsBuffer(id) + glIsTexture(id) + glIsVertexArray(id) + glIsFramebuffer(id) + glIsSampler(id) + glIsProgram(id) + glIsShader(id);
    return live;
}

TEST_F(HotReload, TwoHundredRapidMixedSavesNeitherCrashNorLeak) {
    ASSERT_EQ(centre(), (Rgb{255, 255, 255}));
    const int before = liveGlObjects();
    ASSERT_GT(before, 10) << "the probe must see the objects that exist (targets, buffers, programs)";
    const std::uint64_t reloadsBefore = mReloader->reloads();
    expectCompileErrors(true);
    const std::string fragPath = (mRoot / "shaders/hot/hot.frag").string();
    for (int i = 0; i < 200; ++i) {
        // Good and broken saves in an irregular pattern, some of them half-written lines.
        const int kind = (i * 7 + i / 3) % 5;
        const std::string expression = kind == 0   ? "kBase * tint"
                                       : kind == 1 ? "kBase * (tint"
                                       : kind == 2 ? kGoodExpression
                                       : kind == 3 ? "vec3(" + std::to_string(i % 2) + ")"
                                                   : "kBase * nothing" + std::to_string(i);
        save("shaders/hot/hot.frag", fragment(expression));
        // Most saves land inside one debounce window and coalesce; every tenth is also applied directly,
        // as if each save had been its own batch, so many rebuilds really run.
        (void)mReloader->poll(*mWatcher);
        if (i % 10 == 0) (void)mReloader->apply({{{fragPath, asset::FileEvent::Changed}}, false});
        (void)centre();
    }
    expectCompileErrors(false);
    save("shaders/hot/hot.frag", fragment(kGoodExpression));
    for (auto changes = mWatcher->wait(kWait); !changes.empty(); changes = mWatcher->wait(300ms)) (void)mReloader->apply(changes);
    EXPECT_EQ(centre(), (Rgb{255, 255, 255}));
    EXPECT_TRUE(mReloader->problems().empty()) << problems();
    EXPECT_GE(mReloader->reloads() - reloadsBefore, 20u);
    EXPECT_EQ(liveGlObjects(), before) << "GL objects leaked or were lost across the reloads";
}

#if TESSERA_HAVE_UI
// The inspector's unsaved edits survive rebuilds, and an explicit save rewrites only the edited value's text.
TEST_F(HotReload, InspectorEditsSurviveReloadsAndSaveRewritesOnlyTheirValues) {
    const std::string key = "data/hot/hot.material.yaml";
    ui::MaterialEdits edits;
    effect::Material* material = mReloader->renderer()->scene().objects()[0].material;
    ASSERT_TRUE(material->set("tint", {1.0f, 0.0f, 1.0f}));
    edits.record(key, *material, {"tint"});
    ASSERT_EQ(centre(), (Rgb{255, 0, 255}));

    save("shaders/hot/common.glsl", common("1.0, 1.0, 1.0 "));  // a shader edit: swapped in place, values kept
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{255, 0, 255}));

    std::string scene = kScene;  // a scene edit: a new library, materials re-read from their files
    save("data/hot/hot.scene.yaml", scene.replace(scene.find("fov: 60"), 7, "fov: 50"));
    ASSERT_TRUE(reload());
    ASSERT_EQ(mReloader->generation(), 2u);
    EXPECT_EQ(centre(), (Rgb{255, 255, 255})) << "the file's value, until the edits are put back";
    edits.reapply(*mReloader->library());
    EXPECT_EQ(centre(), (Rgb{255, 0, 255}));

    const Diagnostics d = edits.save(key, *mReloader->library());
    ASSERT_FALSE(d.hasErrors()) << d.str();
    EXPECT_EQ(edits.count(key), 0u);
    std::string expected = kMaterial;
    expected.replace(expected.find("[1, 1, 1]"), 9, "[1, 0, 1]");
    EXPECT_EQ(readTextFile((mRoot / key).string()).value_or(""), expected) << "only the value text changes; the comment stays";
    ASSERT_TRUE(reload());  // the engine sees its own save like any other
    EXPECT_EQ(centre(), (Rgb{255, 0, 255}));
    EXPECT_TRUE(mReloader->problems().empty()) << problems();
}

// An image dropped on a texture slot (ui::assignTexture): the frame shows it, undo and redo swap it back and
// forth, a file that does not load changes nothing, and saving writes the path into the material's file.
TEST_F(HotReload, ADroppedTextureIsUsedUndoneAndSaved) {
    const std::string key = "data/hot/hot.material.yaml";
    ui::MaterialEdits edits;
    editor::EditHistory history;
    ASSERT_TRUE(asset::writePng((mRoot / "data/hot/red.png").string(), solidImage(255, 0, 0)));
    ASSERT_EQ(centre(), (Rgb{255, 255, 255}));
    Diagnostics d = ui::assignTexture(*mReloader, key, "tintMap", (mRoot / "data/hot/red.png").string(), edits, history);
    ASSERT_FALSE(d.hasErrors()) << d.str();
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    EXPECT_EQ(edits.count(key), 1u);
    EXPECT_TRUE(history.dirty(key));
    ASSERT_TRUE(history.undo());
    EXPECT_EQ(centre(), (Rgb{255, 255, 255}));
    ASSERT_TRUE(history.redo());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    // A scene edit makes a new library: the edit is put back on it, and undo works on the new one.
    std::string scene = kScene;
    save("data/hot/hot.scene.yaml", scene.replace(scene.find("fov: 60"), 7, "fov: 59"));
    ASSERT_TRUE(reload());
    edits.reapply(*mReloader->library());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    ASSERT_TRUE(history.undo());
    EXPECT_EQ(centre(), (Rgb{255, 255, 255})) << "undo must reach the material of the library there is now";
    ASSERT_TRUE(history.redo());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    // Not an image, and outside the project: refused, the red one stays.
    ASSERT_TRUE(writeFileAtomically((mRoot / "data/hot/notes.png").string(), "not a png"));
    d = ui::assignTexture(*mReloader, key, "tintMap", (mRoot / "data/hot/notes.png").string(), edits, history);
    EXPECT_TRUE(d.hasErrors());
    EXPECT_TRUE(ui::assignTexture(*mReloader, key, "tintMap", "/tmp/elsewhere.png", edits, history).hasErrors());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
    EXPECT_EQ(history.size(), 1u);
    // Saved: the path goes into the file, the comment stays, and the engine reloads it as it is drawn.
    d = edits.save(key, *mReloader->library());
    ASSERT_FALSE(d.hasErrors()) << d.str();
    std::string expected = kMaterial;
    expected.replace(expected.find("data/hot/tint.png"), 17, "data/hot/red.png");
    EXPECT_EQ(readTextFile((mRoot / key).string()).value_or(""), expected);
    ASSERT_TRUE(reload());
    EXPECT_EQ(centre(), (Rgb{255, 0, 0}));
}

// "Save as": a variant that extends the original with the edited values only, or a whole copy; both load back
// to the material as it draws, and neither writes over a file.
TEST_F(HotReload, SaveAsWritesAVariantOrACopyThatDrawsTheSame) {
    const std::string key = "data/hot/hot.material.yaml";
    effect::Material* material = mReloader->renderer()->scene().objects()[0].material;
    ASSERT_TRUE(material->set("tint", {0.0f, 1.0f, 1.0f}));
    effect::Library& library = *mReloader->library();
    Diagnostics d = ui::saveMaterialAs(library, key, "data/hot/cyan.material.yaml", true);
    ASSERT_FALSE(d.hasErrors()) << d.str();
    EXPECT_EQ(readTextFile((mRoot / "data/hot/cyan.material.yaml").string()).value_or(""),
              "schema: material/1\nextends: hot.material.yaml\ndescription: \"A variant of data/hot/hot.material.yaml, saved from the editor.\"\n"
              "parameters:\n  tint: [0, 1, 1]\n");
    d = ui::saveMaterialAs(library, key, "data/hot/copy.material.yaml", false);
    ASSERT_FALSE(d.hasErrors()) << d.str();
    const std::string copy = readTextFile((mRoot / "data/hot/copy.material.yaml").string()).value_or("");
    EXPECT_NE(copy.find("effect: data/hot/hot.effect.yaml\n"), std::string::npos) << copy;
    EXPECT_NE(copy.find("  tint: [0, 1, 1]\n"), std::string::npos) << copy;
    EXPECT_NE(copy.find("  tintMap: data/hot/tint.png\n"), std::string::npos) << copy;
    // Each loads as the edited original draws: the same effect, values and texture.
    for (const char* path : {"data/hot/cyan.material.yaml", "data/hot/copy.material.yaml"}) {
        auto loaded = library.material(path);
        ASSERT_TRUE(loaded) << loaded.diagnostics().str();
        EXPECT_EQ(&(*loaded)->effect(), &material->effect()) << path;
        EXPECT_EQ((*loaded)->value("tint"), material->value("tint")) << path;
        EXPECT_EQ((*loaded)->texturePath("tintMap"), material->texturePath("tintMap")) << path;
    }
    // A base that leaves a value to the effect's default: the variant writes only what the edit changed, not the
    // defaults (issue #38 defect 4: 14 values for 2 changed, so it stopped following its base).
    save("data/hot/sparse.material.yaml", "schema: material/1\neffect: data/hot/hot.effect.yaml\nparameters:\n  tint: [1, 0, 0]\n");
    auto sparse = library.material("data/hot/sparse.material.yaml");
    ASSERT_TRUE(sparse) << sparse.diagnostics().str();
    ASSERT_TRUE((*sparse)->set("tint", {0.5f, 0.0f, 0.0f}));
    d = ui::saveMaterialAs(library, "data/hot/sparse.material.yaml", "data/hot/sparse_variant.material.yaml", true);
    ASSERT_FALSE(d.hasErrors()) << d.str();
    EXPECT_EQ(readTextFile((mRoot / "data/hot/sparse_variant.material.yaml").string()).value_or(""),
              "schema: material/1\nextends: sparse.material.yaml\ndescription: \"A variant of data/hot/sparse.material.yaml, saved from the editor.\"\n"
              "parameters:\n  tint: [0.5, 0, 0]\n");
    // Never over a file, never outside the project, never without the suffix.
    EXPECT_TRUE(ui::saveMaterialAs(library, key, "data/hot/cyan.material.yaml", true).hasErrors());
    EXPECT_TRUE(ui::saveMaterialAs(library, key, "/tmp/tessera_outside.material.yaml", false).hasErrors());
    EXPECT_TRUE(ui::saveMaterialAs(library, key, "data/hot/cyan.yaml", false).hasErrors());
}
#endif

}  // namespace
}  // namespace tessera::testing
