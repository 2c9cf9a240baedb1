// Picking (FrameRenderer::requestPick / pickResult): the object under a pixel, against an answer computed on the
// CPU from the scene's own numbers - each object's centre projected with glm, and for the ball every pixel of
// its screen square against a ray cast at the analytic sphere (its silhouette, the hardest pixels, included
// up to a 3% band where the 48 x 24 mesh and the sphere differ).
#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

constexpr int kWidth = 160, kHeight = 90;

class Picking : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        mLibrary = freshLibrary();
        auto renderer = render::Renderer::create(*mLibrary, state(), "tests/data/scenes/aa_edges.scene.yaml", logger());
        ASSERT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        mRenderer = renderer.take();
        mRenderer->render({kWidth, kHeight});
    }
    void TearDown() override {
        mRenderer.reset();
        mLibrary.reset();
        GlTest::TearDown();
    }
    std::string pick(int x, int y) {
        mRenderer->requestPick(x, y);
        const std::optional<int> picked = mRenderer->pickResult(true);
        if (!picked) return "<no answer>";
        if (*picked < 0) return "<nothing>";
        return mRenderer->scene().desc().objects[static_cast<std::size_t>(*picked)].name;
    }
    // The camera as the scene file gives it, built here with glm (not the engine's Camera).
    glm::mat4 viewProjection() const {
        return glm::perspective(glm::radians(45.0f), static_cast<float>(kWidth) / kHeight, 0.1f, 500.0f) *
               glm::lookAt(glm::vec3(0.0f, 1.2f, 5.0f), glm::vec3(0.0f, 0.6f, 0.0f), glm::vec3(0, 1, 0));
    }
    glm::ivec2 pixelOf(const glm::vec3& p) const {
        const glm::vec4 c = viewProjection() * glm::vec4(p, 1.0f);
        const glm::vec2 ndc = glm::vec2(c) / c.w;
        return {static_cast<int>(std::floor((ndc.x * 0.5f + 0.5f) * kWidth)), static_cast<int>(std::floor((0.5f - ndc.y * 0.5f) * kHeight))};
    }

    std::unique_ptr<effect::Library> mLibrary;
    std::unique_ptr<render::Renderer> mRenderer;
};

TEST_F(Picking, EachObjectsCentrePixelPicksThatObject) {
    EXPECT_EQ(pick(pixelOf({1.1f, 0.7f, 0.2f}).x, pixelOf({1.1f, 0.7f, 0.2f}).y), "ball");
    EXPECT_EQ(pick(pixelOf({-1.2f, 0.7f, 0.0f}).x, pixelOf({-1.2f, 0.7f, 0.0f}).y), "box");
    // The rod is 6 cm thick: about 1.5 pixels at this size.
    EXPECT_EQ(pick(pixelOf({0.0f, 0.8f, 0.5f}).x, pixelOf({0.0f, 0.8f, 0.5f}).y), "rod");
    EXPECT_EQ(pick(2, 2), "backdrop");
    EXPECT_EQ(pick(-1, 10), "<nothing>");
    EXPECT_EQ(pick(kWidth, 10), "<nothing>");
    // Looking away from everything: no object's box meets the ray, nothing is drawn for it.
    editCamera(*mRenderer, [&](describe::Camera& c) { c.target = glm::vec3(0.0f, 1.2f, 50.0f); });
    mRenderer->render({kWidth, kHeight});
    EXPECT_EQ(pick(80, 45), "<nothing>");
    EXPECT_EQ(mRenderer->frame().pickCandidates(), 0);
}

TEST_F(Picking, TheBallsPixelsMatchARayCastAtTheSphereSilhouetteIncluded) {
    const glm::vec3 centre(1.1f, 0.7f, 0.2f);
    const float radius = 0.6f;
    const glm::mat4 inverse = glm::inverse(viewProjection());
    // The rod's axis: a 2.5 m cylinder along +Y turned 60 degrees about Z, centred at (0, 0.8, 0.5).
    const glm::vec3 rodCentre(0.0f, 0.8f, 0.5f);
    const glm::vec3 rodAxis = glm::vec3(glm::rotate(glm::mat4(1.0f), glm::radians(60.0f), {0, 0, 1}) * glm::vec4(0, 1, 0, 0));
    const glm::ivec2 c = pixelOf(centre);
    int inside = 0, outside = 0, wrong = 0;
    std::string report;
    for (int y = c.y - 18; y <= c.y + 18; ++y)
        for (int x = c.x - 18; x <= c.x + 18; ++x) {
            const float nx = (static_cast<float>(x) + 0.5f) / kWidth * 2.0f - 1.0f, ny = 1.0f - (static_cast<float>(y) + 0.5f) / kHeight * 2.0f;
            glm::vec4 a = inverse * glm::vec4(nx, ny, -1, 1), b = inverse * glm::vec4(nx, ny, 1, 1);
            const glm::vec3 o = glm::vec3(a) / a.w, d = glm::normalize(glm::vec3(b) / b.w - o);
            // Closest approach of the pixel's ray to the sphere's centre, and to the rod's axis.
            const float along = glm::dot(centre - o, d);
            const float miss = glm::length(o + d * along - centre);
            const glm::vec3 w0 = o - rodCentre;
            const float bd = glm::dot(d, rodAxis), dd = glm::dot(d, w0), ed = glm::dot(rodAxis, w0);
            const float s = std::clamp((ed - bd * dd) / (1.0f - bd * bd), -1.25f, 1.25f);
            const glm::vec3 onRod = rodCentre + rodAxis * s;
            const float rodMiss = glm::length(glm::cross(onRod - o, d));
            if (rodMiss < 0.12f) continue;  // the rod may cover the ball here
            std::string expected;
            if (miss < radius * 0.97f) expected = "ball";
            else if (miss > radius * 1.03f) expected = "not the ball";
            else continue;  // where the mesh's facets and the sphere differ
            const std::string got = pick(x, y);
            const bool ok = expected == "ball" ? got == "ball" : got != "ball";
            (expected == "ball" ? inside : outside) += 1;
            if (!ok) {
                ++wrong;
                if (report.size() < 400) report += "(" + std::to_string(x) + "," + std::to_string(y) + ") " + got + "; ";
            }
        }
    EXPECT_GT(inside, 300);
    EXPECT_GT(outside, 300);
    EXPECT_EQ(wrong, 0) << report;
}

}  // namespace
}  // namespace tessera::testing
