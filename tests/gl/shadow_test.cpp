// Shadow tests: known answers per light type, the three cube methods give the same maps and image, and
// static caching re-renders a map only when its light or a caster in range changes.
#include <cstring>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

class Shadows : public GlTest {
protected:
    struct Frame {
        std::vector<float> hdr;
        int width = 0, height = 0;
        glm::mat4 viewProjection{1.0f};
        float at(glm::vec3 world, int channel) const {
            const glm::vec4 c = viewProjection * glm::vec4(world, 1.0f);
            const int x = static_cast<int>((c.x / c.w * 0.5f + 0.5f) * static_cast<float>(width));
            const int y = static_cast<int>((0.5f - c.y / c.w * 0.5f) * static_cast<float>(height));
            return hdr[static_cast<std::size_t>((y * width + x) * 4 + channel)];
        }
    };

    Frame renderKnown(describe::LightType type, render::CubeMethod method = render::CubeMethod::Geometry) {
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), "tests/data/scenes/shadow_known.scene.yaml", logger());
        EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        if (!renderer) return {};
        render::Renderer& r = **renderer;
        editLight(r, 0, [&](describe::Light& l) { l.type = type; });
        r.scene().setCubeMethod(method);  // lays the maps out again
        Frame f;
        f.width = 160;
        f.height = 120;
        render::FrameSettings settings{f.width, f.height};
        r.render(settings);
        f.hdr = r.frame().readTargetFloat("hdr", f.width, f.height);
        const describe::Camera& c = r.scene().desc().camera;
        f.viewProjection = c.projection(160.0f / 120.0f) * c.view();
        return f;
    }
};

TEST_F(Shadows, OccluderLeavesOnlyAmbientUnderItForEveryLightType) {
    // Floor albedo 0.9, ambient 0.1: a receiver that sees no light keeps exactly 0.09 in every channel.
    for (describe::LightType type : {describe::LightType::Directional, describe::LightType::Point, describe::LightType::Spot}) {
        const Frame f = renderKnown(type);
        ASSERT_FALSE(f.hdr.empty());
        const float shadowed = f.at({0.0f, 0.0f, 0.0f}, 0);
        const float lit = f.at({3.5f, 0.0f, 0.0f}, 0);
        EXPECT_NEAR(shadowed, 0.09f, 0.002f) << "light type " << static_cast<int>(type);
        EXPECT_GT(lit, 0.3f) << "light type " << static_cast<int>(type);
    }
}

TEST_F(Shadows, CubeMethodsGiveTheSameImage) {
    const Frame geometry = renderKnown(describe::LightType::Point, render::CubeMethod::Geometry);
    const Frame six = renderKnown(describe::LightType::Point, render::CubeMethod::SixPass);
    ASSERT_EQ(geometry.hdr.size(), six.hdr.size());
    std::vector<const Frame*> others{&six};
    Frame instanced;
    if (headless().device.viewportLayerArray) {
        instanced = renderKnown(describe::LightType::Point, render::CubeMethod::Instanced);
        others.push_back(&instanced);
    }
    for (const Frame* other : others) {
        double worst = 0.0;
        for (std::size_t i = 0; i < geometry.hdr.size(); ++i) worst = std::max(worst, double(std::abs(geometry.hdr[i] - other->hdr[i])));
        EXPECT_LT(worst, 1e-4) << "cube method differs from the layered geometry pass";
    }
}

TEST_F(Shadows, StaticCachingRendersAMapOnlyWhenItsLightOrACasterChanges) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "data/scenes/first.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    render::FrameSettings frame{64, 36};
    auto renders = [&] {
        int n = 0;
        for (const auto& s : r.scene().shadows().slots()) n += s.renders;
        return n;
    };
    r.render(frame);
    const int first = renders();
    EXPECT_EQ(first, 2);  // sun and lamp
    r.render(frame);
    r.render(frame);
    EXPECT_EQ(renders(), first) << "static scene: no shadow map re-rendered";
    editLight(r, 1, [&](describe::Light& l) { l.position.x += 0.5f; });  // the lamp moves: only its map is re-rendered
    r.render(frame);
    EXPECT_EQ(renders(), first + 1);
    editTransform(r, 1, [](describe::Transform& t) { t.position.y += 0.25f; });  // the ball moves: both maps see it
    r.render(frame);
    EXPECT_EQ(renders(), first + 3);
    r.scene().setShadowCaching(false);
    r.render(frame);
    EXPECT_EQ(renders(), first + 5);
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// Writes the displaced-caster scene (a heightmap disc raised to +amplitude over a floor, sun at 45 degrees)
// into a temporary folder and returns the scene path.
std::string writeDisplacedCaster(const std::string& folder) {
    namespace fs = std::filesystem;
    const fs::path dir = fs::temp_directory_path() / folder;
    fs::create_directories(dir);
    // A disc of radius 10 texels (2.5 m) at full height, the rest at zero.
    GlTest::writeHeightmap((dir / "bump.png").string(), 64, [](double u, double v) {
        const double dx = (u - 0.5) * 64.0, dy = (v - 0.5) * 64.0;
        return dx * dx + dy * dy < 10.0 * 10.0 ? 1.0 : 0.0;
    });
    std::ofstream(dir / "bump.material.yaml") << "schema: material/1\neffect: data/effects/terrain.effect.yaml\nparameters:\n  amplitude: 2.0\n"
                                                 "  terrainSize: [16.0, 16.0]\n  tessDistances: [1.0, 2.0, 32.0, 32.0]\n  heightMap: "
                                              << (dir / "bump.png").string() << "\n";
    std::ofstream(dir / "caster.scene.yaml")
        << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
           "camera: {position: [0.0, 20.0, 0.01], target: [0.0, 0.0, 0.0], fov: 60}\nambient: [0.1, 0.1, 0.1]\nlights:\n"
           "  - {name: sun, type: directional, direction: [1.0, -1.0, 0.0], color: [1, 1, 1], power: 2, shadow: {size: 1024, depth_bias: 0.01, pcf_radius: 0}}\n"
           "objects:\n"
           "  - {name: floor, mesh: {type: box, size: [20, 0.2, 20]}, material: data/materials/white_plastic.material.yaml, transform: {position: [0, -0.1, 0]}}\n"
           "  - {name: caster, mesh: {type: patch_grid, size: [16.0, 16.0], cells: [4, 4]}, material: "
        << (dir / "bump.material.yaml").string() << "}\n";
    return (dir / "caster.scene.yaml").string();
}

// A tessellated caster shadows where its displaced geometry is, not where its flat patch is: a heightmap
// raises a disc of the patch to +A and drops the rest to -A (below the floor). With the sun at 45 degrees the
// disc's shadow lands A further along x on the floor; the flat patch (at the floor's height) would cast none.
TEST_F(Shadows, DisplacedTessellatedCasterShadowsWhereItsGeometryIs) {
    const std::string scenePath = writeDisplacedCaster("tessera_displaced_caster");
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scenePath, logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::FrameSettings settings{160, 160};
    (*renderer)->render(settings);
    int w = 0, h = 0;
    const auto hdr = (*renderer)->frame().readTargetFloat("hdr", w, h);
    const describe::Camera& c = (*renderer)->scene().desc().camera;
    const glm::mat4 vp = c.projection(1.0f) * c.view();
    auto at = [&](glm::vec3 world) {
        const glm::vec4 p = vp * glm::vec4(world, 1.0f);
        const int x = static_cast<int>((p.x / p.w * 0.5f + 0.5f) * float(w)), y = static_cast<int>((0.5f - p.y / p.w * 0.5f) * float(h));
        return hdr[std::size_t((y * w + x) * 4)];
    };
    // The disc top is at y = +2, radius 2.5 m: its shadow is the disc moved 2 m along +x. The point x = +4.0
    // (1.5 m beyond the disc's edge, inside the moved disc) is seen by the camera and in shadow; a flat patch
    // would leave it lit. x = -4.0 is lit (nothing above it casts).
    EXPECT_NEAR(at({4.0f, 0.0f, 0.0f}), 0.09f, 0.005f) << "floor in the displaced disc's shadow";
    EXPECT_GT(at({-4.0f, 0.0f, 0.0f}), 0.5f) << "floor away from the disc is lit";
    EXPECT_GT(at({5.5f, 0.0f, 0.0f}), 0.5f) << "beyond the moved disc the floor is lit again";
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// The static cache follows everything that moves a caster's geometry: material values (the island's
// amplitude in the inspector), its effect's reload, its heightmap's reload, and light edits.
TEST_F(Shadows, EditingACastersAmplitudeReRendersItsShadow) {
    const std::string scenePath = writeDisplacedCaster("tessera_cache_caster");
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scenePath, logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    render::FrameSettings settings{160, 160};
    auto lit = [&](glm::vec3 world) {
        r.render(settings);
        int w = 0, h = 0;
        const auto hdr = r.frame().readTargetFloat("hdr", w, h);
        const describe::Camera& c = r.scene().desc().camera;
        const glm::vec4 p = c.projection(1.0f) * c.view() * glm::vec4(world, 1.0f);
        const int x = int((p.x / p.w * 0.5f + 0.5f) * float(w)), y = int((0.5f - p.y / p.w * 0.5f) * float(h));
        return hdr[std::size_t((y * w + x) * 4)] > 0.3f;
    };
    auto renders = [&] { return r.scene().shadows().slots()[0].renders; };
    EXPECT_FALSE(lit({4.0f, 0.0f, 0.0f})) << "amplitude 2: the disc's shadow lands 2 m along +x";
    const int first = renders();
    EXPECT_FALSE(lit({4.0f, 0.0f, 0.0f}));
    EXPECT_EQ(renders(), first) << "nothing changed: cached";
    effect::Material* caster = r.scene().objects()[1].material;
    ASSERT_TRUE(caster->set("amplitude", {1.0f}));
    EXPECT_TRUE(lit({4.0f, 0.0f, 0.0f})) << "amplitude 1: the shadow moved back to x < 3.5";
    EXPECT_EQ(renders(), first + 1);
    const Diagnostics reloaded = lib->reloadEffect("data/effects/terrain.effect.yaml");
    ASSERT_FALSE(reloaded.hasErrors()) << reloaded.str();
    (void)lit({4.0f, 0.0f, 0.0f});
    // The reload rebuilt the material from its file (amplitude 2 again): the map follows.
    EXPECT_EQ(renders(), first + 2) << "effect reload";
    EXPECT_FALSE(lit({4.0f, 0.0f, 0.0f}));
    Diagnostics d;
    const std::string heightmap = (std::filesystem::temp_directory_path() / "tessera_cache_caster" / "bump.png").string();
    writeHeightmap(heightmap, 64, [](double, double) { return 0.0; });  // flat: the disc is gone
    EXPECT_GE(lib->textures().reload(heightmap, d), 1) << d.str();
    EXPECT_TRUE(lit({4.0f, 0.0f, 0.0f})) << "heightmap reload: no disc, no shadow";
    EXPECT_EQ(renders(), first + 3);
    editLight(r, 0, [&](describe::Light& l) { l.shadow.slopeBias += 0.5f; });
    (void)lit({4.0f, 0.0f, 0.0f});
    EXPECT_EQ(renders(), first + 4) << "light edit";
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// The temple itself: editing the island's amplitude (as the inspector does) re-renders the sun's map, which
// the island is in, and leaves the cached maps alone when nothing changes.
TEST_F(Shadows, EditingTheIslandsAmplitudeReRendersTheSunsMap) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "data/scenes/temple.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    render::FrameSettings frame{64, 36};
    r.render(frame);
    ASSERT_EQ(r.scene().objects()[0].name, "island");
    const auto& sun = r.scene().shadows().slots()[0];
    ASSERT_EQ(r.scene().desc().lights[std::size_t(sun.lightIndex)].name, "sun");
    const int before = sun.renders;
    r.render(frame);
    EXPECT_EQ(sun.renders, before) << "nothing changed";
    ASSERT_TRUE(r.scene().objects()[0].material->set("amplitude", {5.0f}));
    r.render(frame);
    EXPECT_EQ(sun.renders, before + 1) << "the island moved";
}

}  // namespace
}  // namespace tessera::testing
