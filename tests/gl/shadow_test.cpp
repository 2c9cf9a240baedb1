// Shadow tests: known answers per light type, the three cube methods give the same maps and image, and
// static caching re-renders a map only when its light or a caster in range changes.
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

    Frame renderKnown(scene::LightType type, render::CubeMethod method = render::CubeMethod::Geometry) {
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, "tests/data/scenes/shadow_known.scene.yaml", logger());
        EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        if (!renderer) return {};
        render::Renderer& r = **renderer;
        r.scene().lights[0].type = type;
        r.shadows().setDefaultCubeMethod(method);
        r.shadows().configure(r.scene(), headless().device.viewportLayerArray);
        Frame f;
        f.width = 160;
        f.height = 120;
        render::FrameSettings settings{f.width, f.height};
        r.render(settings);
        f.hdr = r.readTargetFloat("hdr", f.width, f.height);
        const scene::Camera& c = r.scene().camera;
        f.viewProjection = c.projection(160.0f / 120.0f) * c.view();
        return f;
    }
};

TEST_F(Shadows, OccluderLeavesOnlyAmbientUnderItForEveryLightType) {
    // Floor albedo 0.9, ambient 0.1: a receiver that sees no light keeps exactly 0.09 in every channel.
    for (scene::LightType type : {scene::LightType::Directional, scene::LightType::Point, scene::LightType::Spot}) {
        const Frame f = renderKnown(type);
        ASSERT_FALSE(f.hdr.empty());
        const float shadowed = f.at({0.0f, 0.0f, 0.0f}, 0);
        const float lit = f.at({3.5f, 0.0f, 0.0f}, 0);
        EXPECT_NEAR(shadowed, 0.09f, 0.002f) << "light type " << static_cast<int>(type);
        EXPECT_GT(lit, 0.3f) << "light type " << static_cast<int>(type);
    }
}

TEST_F(Shadows, CubeMethodsGiveTheSameImage) {
    const Frame geometry = renderKnown(scene::LightType::Point, render::CubeMethod::Geometry);
    const Frame six = renderKnown(scene::LightType::Point, render::CubeMethod::SixPass);
    ASSERT_EQ(geometry.hdr.size(), six.hdr.size());
    std::vector<const Frame*> others{&six};
    Frame instanced;
    if (headless().device.viewportLayerArray) {
        instanced = renderKnown(scene::LightType::Point, render::CubeMethod::Instanced);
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
    auto renderer = render::Renderer::create(*lib, "data/scenes/first.scene.yaml", logger());
    ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    render::FrameSettings frame{64, 36};
    auto renders = [&] {
        int n = 0;
        for (const auto& s : r.shadows().slots()) n += s.renders;
        return n;
    };
    r.render(frame);
    const int first = renders();
    EXPECT_EQ(first, 2);  // sun and lamp
    r.render(frame);
    r.render(frame);
    EXPECT_EQ(renders(), first) << "static scene: no shadow map re-rendered";
    r.scene().lights[1].position.x += 0.5f;  // the lamp moves: only its map is re-rendered
    r.render(frame);
    EXPECT_EQ(renders(), first + 1);
    r.objects()[1].model[3][1] += 0.25f;  // the ball moves: both maps see it
    r.render(frame);
    EXPECT_EQ(renders(), first + 3);
    r.shadows().setCaching(false);
    r.render(frame);
    EXPECT_EQ(renders(), first + 5);
}

}  // namespace
}  // namespace tessera::testing
