// Ambient occlusion (data/effects/ao.effect.yaml) against an independent answer: a floor meeting a wall at a
// right angle, and for every pixel on either the cosine-weighted share of its hemisphere that reaches farther
// than the effect's radius without meeting the other plane, integrated on the CPU over 128 x 256 directions. The
// far floor is seen at grazing angles, where a screen-space method most easily shadows a flat plane by itself.
#include <cmath>
#include <cstdio>

#include "gl_fixture.hpp"
#include "ray_caster.hpp"
#include "tessera/describe/effect_parser.hpp"

namespace tessera::testing {
namespace {

class AmbientOcclusion : public GlTest {};

constexpr double kPi = 3.14159265358979;

// The open share of the hemisphere above `p` (normal `n`, +y on the floor, +x on the wall) within `radius`: the
// other plane (the wall x = 0 for a floor point, the floor y = 0 for a wall point) blocks a direction when the ray
// meets it nearer than the radius. Cosine-weighted by sampling sin^2 of the polar angle uniformly.
double openShare(const glm::dvec3& p, bool onFloor, double radius) {
    const int nu = 128, nv = 256;
    int open = 0;
    for (int i = 0; i < nu; ++i)
        for (int j = 0; j < nv; ++j) {
            const double sinA = std::sqrt((i + 0.5) / nu), cosA = std::sqrt(1.0 - sinA * sinA), phi = 2.0 * kPi * (j + 0.5) / nv;
            // Local frame: the normal, then two tangents.
            const glm::dvec3 w = onFloor ? glm::dvec3(sinA * std::cos(phi), cosA, sinA * std::sin(phi)) : glm::dvec3(cosA, sinA * std::cos(phi), sinA * std::sin(phi));
            const double along = onFloor ? w.x : w.y, height = onFloor ? p.x : p.y;
            const bool blocked = along < 0.0 && height / -along < radius;
            open += blocked ? 0 : 1;
        }
    return double(open) / double(nu * nv);
}

TEST_F(AmbientOcclusion, CornerMatchesTheHemisphereIntegralAndFlatGroundStaysOpen) {
    const int w = 240, h = 135;
    const std::string scenePath = "tests/data/scenes/ao_corner.scene.yaml";
    const std::vector<float> ao = renderTargetFloat(scenePath, "ao", w, h);
    ASSERT_EQ(ao.size(), std::size_t(w * h * 4));
    auto scene = describe::loadScene(scenePath, roots());
    ASSERT_TRUE(scene.ok()) << scene.diagnostics().str();
    auto effect = describe::loadEffect("data/effects/ao.effect.yaml", roots());
    ASSERT_TRUE(effect.ok()) << effect.diagnostics().str();
    double radius = 0.0;
    for (const describe::ParameterDesc& p : effect->parameters)
        if (p.name == "radius") radius = p.defaultValue[0];
    ASSERT_GT(radius, 0.0);
    const describe::Camera& cam = scene->camera;
    const glm::dmat4 inverse = glm::inverse(glm::dmat4(cam.projection(float(w) / float(h))) * glm::dmat4(cam.view()));
    int near = 0, open = 0, grazing = 0, openWrong = 0;
    double sumError = 0.0, worst = 0.0, deepest = 1.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 o, d;
            pixelRay(inverse, x + 0.5, y + 0.5, w, h, o, d);
            const double tFloor = d.y < 0.0 ? -o.y / d.y : 1e30, tWall = d.x < 0.0 ? -o.x / d.x : 1e30;
            const bool onFloor = tFloor < tWall;
            const double t = std::min(tFloor, tWall);
            if (t > 60.0) continue;
            const glm::dvec3 p = o + d * t;
            if ((!onFloor && p.y < 0.0) || std::abs(p.z) > 15.0) continue;  // the boxes end 20 m out: keep clear of their ends
            // Keep away from the seam itself (a pixel there mixes both planes) and from the screen's edges (what
            // lies off screen is unknown to a screen-space method).
            const double distance = onFloor ? p.x : p.y;
            if (distance < 0.04 || x < 12 || y < 12 || x >= w - 12 || y >= h - 12) continue;
            const double gpu = ao[std::size_t((y * w + x) * 4)];
            if (distance >= radius) {
                ++open;
                const double cosine = std::abs(onFloor ? d.y : d.x);
                grazing += cosine < 0.2 ? 1 : 0;
                openWrong += gpu < 0.98 ? 1 : 0;
                continue;
            }
            const double cpu = openShare(p, onFloor, radius);
            const double error = std::abs(gpu - cpu);
            sumError += error;
            worst = std::max(worst, error);
            deepest = std::min(deepest, cpu);
            ++near;
        }
    std::printf("ambient occlusion: %d pixels within the radius of the corner, mean error %.4f, worst %.4f (most occluded %.3f open); "
                "%d open pixels (%d at grazing angles), %d darkened below 0.98\n",
                near, near ? sumError / near : 0.0, worst, deepest, open, grazing, openWrong);
    EXPECT_GT(near, 1500);
    EXPECT_LT(deepest, 0.6);  // the comparison reaches into the corner
    EXPECT_LT(sumError / std::max(near, 1), 0.03);
    // The worst pixels (measured 0.147) are far up the wall at 18 m, where the 1 m radius spans 6 pixels and 8 taps
    // cross the floor's few pixels, and pixels on the seam itself, which cover both planes.
    EXPECT_LT(worst, 0.15);
    EXPECT_GT(grazing, 500);
    EXPECT_EQ(openWrong, 0);
}

TEST_F(AmbientOcclusion, ComputeAndFragmentFormsAgree) {
    const std::string scenePath = "tests/data/scenes/ao_corner.scene.yaml";
    const std::vector<float> fragment = renderTargetFloat(scenePath, "ao", 160, 90);
    const std::vector<float> compute = renderTargetFloat(scenePath, "ao", 160, 90, [](render::Renderer& r) { r.frame().setComputePost(true); });
    ASSERT_EQ(fragment.size(), compute.size());
    double worst = 0.0;
    for (std::size_t i = 0; i < fragment.size(); ++i) worst = std::max(worst, double(std::abs(fragment[i] - compute[i])));
    EXPECT_LT(worst, 1e-5);
}

}  // namespace
}  // namespace tessera::testing
