// Quality presets (FrameRenderer::setQuality, `quality:` in the pipeline): the shipped forward pipeline's `low`
// turns depth of field off and tessellates the terrain by screen-space edge length; "high" puts the files'
// own settings back, to the very frame; an unknown preset changes nothing.
#include "gl_fixture.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::testing {
namespace {

class Quality : public GlTest {};

TEST_F(Quality, LowChangesWhatItSaysAndHighGivesTheVeryFrameBack) {
    auto created = render::Renderer::create(library(), state(), "data/scenes/first.scene.yaml", logger());
    ASSERT_TRUE(created) << created.diagnostics().str();
    render::Renderer& r = **created;
    auto frame = [&] {
        r.render({160, 90});
        return r.readOutput();
    };
    effect::Material* terrain = nullptr;
    for (const render::RenderObject& o : r.scene().objects())
        if (o.material->effect().path() == "data/effects/terrain.effect.yaml") terrain = o.material;
    ASSERT_NE(terrain, nullptr);
    ASSERT_EQ(terrain->value("tessEdgePixels"), std::vector<float>{12.0f});
    ASSERT_EQ(terrain->value("detail"), std::vector<float>{1.0f});
    ASSERT_EQ(r.frame().pipeline().target("hdr")->samples, 4);
    ASSERT_TRUE(r.frame().pipeline().switchOn("dof"));
    ASSERT_TRUE(r.frame().pipeline().switchOn("ao"));
    const asset::ImageData high = frame();
    EXPECT_EQ(r.frame().quality(), "high");

    const Diagnostics d = r.setQuality("low");
    EXPECT_TRUE(d.empty()) << d.str();
    EXPECT_EQ(r.frame().quality(), "low");
    EXPECT_FALSE(r.frame().pipeline().switchOn("dof"));
    EXPECT_FALSE(r.frame().pipeline().switchOn("ao"));
    EXPECT_EQ(r.frame().pipeline().target("hdr")->samples, 1);
    EXPECT_EQ(terrain->value("tessMode"), std::vector<float>{1.0f});
    EXPECT_EQ(terrain->value("tessEdgePixels"), std::vector<float>{16.0f});
    EXPECT_EQ(terrain->value("detail"), std::vector<float>{0.0f});
    const asset::ImageData low = frame();
    EXPECT_NE(low.bytes, high.bytes);

    EXPECT_TRUE(r.setQuality("ultra").hasErrors());
    EXPECT_EQ(r.frame().quality(), "low") << "an unknown preset changes nothing";
    EXPECT_EQ(frame().bytes, low.bytes);

    // medium: FXAA instead of MSAA, nothing else.
    EXPECT_TRUE(r.setQuality("medium").empty());
    EXPECT_EQ(r.frame().pipeline().target("hdr")->samples, 1);
    EXPECT_TRUE(r.frame().pipeline().switchOn("fxaa"));
    EXPECT_TRUE(r.frame().pipeline().switchOn("dof"));
    EXPECT_TRUE(r.frame().pipeline().switchOn("ao"));
    EXPECT_EQ(terrain->value("detail"), std::vector<float>{1.0f});
    EXPECT_NE(frame().bytes, high.bytes);

    EXPECT_TRUE(r.setQuality("high").empty());
    EXPECT_FALSE(r.frame().pipeline().switchOn("fxaa"));
    EXPECT_TRUE(r.frame().pipeline().switchOn("dof"));
    EXPECT_EQ(r.frame().pipeline().target("hdr")->samples, 4);
    EXPECT_EQ(terrain->value("tessEdgePixels"), std::vector<float>{12.0f});
    EXPECT_EQ(terrain->value("detail"), std::vector<float>{1.0f});
    EXPECT_EQ(frame().bytes, high.bytes) << "high must be the files' own frame again";
}

}  // namespace
}  // namespace tessera::testing
