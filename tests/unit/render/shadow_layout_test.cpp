// The shadow layout's rules without a GL context (render/shadow_layout.hpp): the 2D/cube choice at its limit,
// which light edits must lay the maps out again (the cone dragged across the limit among them: the editor's own
// rule of 90 degrees missed 95 -> 105, issue #34), cascade splits against their closed forms, and the budget's
// choice of lights against a ranking computed here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "tessera/render/shadow_layout.hpp"

namespace tessera::render {
namespace {

using describe::Light;
using describe::LightType;

Light spot(float outerDegrees) {
    Light l;
    l.type = LightType::Spot;
    l.innerAngleDegrees = std::min(20.0f, outerDegrees);
    l.outerAngleDegrees = outerDegrees;
    l.shadow.enabled = true;
    return l;
}

TEST(ShadowLayout, SpotsWiderThanTheLimitAndEveryPointLightUseCubeMaps) {
    EXPECT_FALSE(usesCubeMap(spot(kMaxSpot2DAngle)));
    EXPECT_TRUE(usesCubeMap(spot(std::nextafter(kMaxSpot2DAngle, 180.0f))));
    EXPECT_FALSE(usesCubeMap(spot(95.0f)));
    EXPECT_TRUE(usesCubeMap(spot(105.0f)));
    Light point;
    point.type = LightType::Point;
    point.outerAngleDegrees = 10.0f;  // a point light's cone means nothing
    EXPECT_TRUE(usesCubeMap(point));
    Light sun;
    sun.type = LightType::Directional;
    EXPECT_FALSE(usesCubeMap(sun));
    EXPECT_EQ(shadowPoolFor(sun), ShadowPool::Own);
    EXPECT_EQ(shadowPoolFor(spot(40.0f)), ShadowPool::Spot2D);
    EXPECT_EQ(shadowPoolFor(spot(120.0f)), ShadowPool::Cube);
    EXPECT_EQ(shadowPoolFor(point), ShadowPool::Cube);
}

TEST(ShadowLayout, AConeDraggedAcrossTheLimitLaysTheMapsOutAgainAndOneWithinItDoesNot) {
    EXPECT_TRUE(shadowLayoutChanged(spot(95.0f), spot(105.0f)));
    EXPECT_TRUE(shadowLayoutChanged(spot(105.0f), spot(95.0f)));
    EXPECT_FALSE(shadowLayoutChanged(spot(85.0f), spot(95.0f)));  // both 2D (the editor's old 90-degree rule said otherwise)
    EXPECT_FALSE(shadowLayoutChanged(spot(110.0f), spot(170.0f)));
    Light unshadowed = spot(95.0f), wide = spot(105.0f);
    unshadowed.shadow.enabled = wide.shadow.enabled = false;
    EXPECT_FALSE(shadowLayoutChanged(unshadowed, wide)) << "no map either way";
}

TEST(ShadowLayout, ShadowsSwitchedSizesAndCascadeCountsLayTheMapsOutAgain) {
    Light a = spot(40.0f), b = a;
    b.shadow.enabled = false;
    EXPECT_TRUE(shadowLayoutChanged(a, b));
    EXPECT_TRUE(shadowLayoutChanged(b, a));
    b = a;
    b.shadow.size = 512;
    EXPECT_TRUE(shadowLayoutChanged(a, b));
    b = a;
    b.color = glm::vec3(0.2f);
    b.position = glm::vec3(3.0f);
    b.shadow.depthBias = 0.1f;
    b.shadow.pcfRadius = 3;
    EXPECT_FALSE(shadowLayoutChanged(a, b)) << "values the maps are drawn with, not laid out by";
    Light sun;
    sun.type = LightType::Directional;
    sun.shadow.enabled = true;
    Light cascaded = sun;
    cascaded.shadow.cascades = 4;
    EXPECT_TRUE(shadowLayoutChanged(sun, cascaded));
    b = a;
    b.shadow.cascades = 4;  // a spot has no cascades
    EXPECT_FALSE(shadowLayoutChanged(a, b));
    Light point = a;
    point.type = LightType::Point;
    EXPECT_TRUE(shadowLayoutChanged(a, point));
    sun.shadow.enabled = a.shadow.enabled;
    EXPECT_TRUE(shadowLayoutChanged(a, sun));
}

TEST(ShadowLayout, CascadeSplitsAreTheUniformAndLogarithmicSplitsBlended) {
    const float near = 0.1f, far = 200.0f;
    for (int count = 1; count <= describe::kMaxCascades; ++count)
        for (float lambda : {0.0f, 0.5f, 0.75f, 1.0f}) {
            const auto s = cascadeSplits(count, near, far, lambda);
            EXPECT_EQ(s[0], near);
            EXPECT_EQ(s[static_cast<std::size_t>(count)], far);
            for (int i = 1; i < count; ++i) {
                const double f = double(i) / count;
                const double uniform = near + (far - near) * f, logarithmic = near * std::pow(double(far) / near, f);
                EXPECT_NEAR(s[static_cast<std::size_t>(i)], lambda * logarithmic + (1.0 - lambda) * uniform, 1e-3 * far) << count << " " << lambda;
                EXPECT_GT(s[static_cast<std::size_t>(i)], s[static_cast<std::size_t>(i - 1)]);
            }
        }
}

// A camera at the origin looking down -z, 90 degrees wide, 0.1 to 100 m.
struct View {
    glm::vec3 eye{0.0f};
    glm::mat4 viewProjection = glm::perspective(glm::radians(90.0f), 1.0f, 0.1f, 100.0f) * glm::lookAt(glm::vec3(0.0f), glm::vec3(0, 0, -1), glm::vec3(0, 1, 0));
};

Light pointAt(glm::vec3 p, float range) {
    Light l;
    l.type = LightType::Point;
    l.position = p;
    l.range = range;
    l.shadow.enabled = true;
    return l;
}

TEST(ShadowLayout, TheBudgetShadowsTheLightsCoveringMostOfTheViewInTheirPools) {
    describe::SceneDesc scene;
    scene.lights = {
        pointAt({0, 0, -10}, 2.0f),    // 0: (2/10)^2 = 0.04
        pointAt({0, 0, -4}, 2.0f),     // 1: 0.25
        pointAt({0, 0, 30}, 5.0f),     // 2: behind the camera, out of reach of the view
        pointAt({0, 0, -1}, 3.0f),     // 3: the camera inside its range: 2 - 1/3
        spot(40.0f),                   // 4: a spot at the origin, range 50: 2 - 0
        pointAt({1, 0, -10}, 2.0f),    // 5: the same score as 0 but later in the scene (sqrt(101) away: slightly less)
    };
    scene.lights[4].position = glm::vec3(0.0f);
    Light unshadowed = pointAt({0, 0, -2}, 10.0f);
    unshadowed.shadow.enabled = false;
    scene.lights.push_back(unshadowed);  // 6: wants nothing
    Light sun;
    sun.type = LightType::Directional;
    sun.shadow.enabled = true;
    scene.lights.push_back(sun);         // 7: has its own map
    const View v;
    EXPECT_EQ(lightsWantingShadowMaps(scene), 6);
    EXPECT_EQ(chooseShadowedLights(scene, v.viewProjection, v.eye, 16, 16, 16), (std::vector<int>{4, 3, 1, 0, 5}));
    EXPECT_EQ(chooseShadowedLights(scene, v.viewProjection, v.eye, 2, 16, 16), (std::vector<int>{4, 3}));
    EXPECT_EQ(chooseShadowedLights(scene, v.viewProjection, v.eye, 16, 0, 16), (std::vector<int>{3, 1, 0, 5})) << "no 2D slot for the spot";
    EXPECT_EQ(chooseShadowedLights(scene, v.viewProjection, v.eye, 16, 1, 2), (std::vector<int>{4, 3, 1}));
}

TEST(ShadowLayout, TheBudgetRanksRandomLightsAsTheDocumentedScoreDoes) {
    std::mt19937 rng(5);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    describe::SceneDesc scene;
    for (int i = 0; i < 200; ++i) scene.lights.push_back(pointAt({20.0f * u(rng), 20.0f * u(rng), -40.0f * (u(rng) + 1.0f)}, 1.0f + 4.0f * (u(rng) + 1.0f)));
    const View v;
    const std::vector<int> chosen = chooseShadowedLights(scene, v.viewProjection, v.eye, 16, 16, 16);
    ASSERT_EQ(chosen.size(), 16u);
    // The score computed here in double precision, every light the view could reach.
    auto score = [&](int i) {
        const Light& l = scene.lights[static_cast<std::size_t>(i)];
        const double d = glm::length(glm::dvec3(l.position)), r = l.range;
        return d <= r ? 2.0 - d / r : (r / d) * (r / d);
    };
    for (std::size_t k = 1; k < chosen.size(); ++k) EXPECT_GE(score(chosen[k - 1]), score(chosen[k]));
    // Wholly outside one plane of the view (|x| <= -z, |y| <= -z, -100 <= z <= -0.1), its reach's box corners all
    // on the far side: the only lights the view may skip.
    auto outside = [&](int i) {
        const Light& l = scene.lights[static_cast<std::size_t>(i)];
        const glm::vec3 p = l.position;
        const float r = l.range;
        return (p.x - r) + (p.z - r) > 0.0f || (-p.x - r) + (p.z - r) > 0.0f || (p.y - r) + (p.z - r) > 0.0f || (-p.y - r) + (p.z - r) > 0.0f ||
               p.z - r > -0.1f || p.z + r < -100.0f;
    };
    int skipped = 0;
    for (int i = 0; i < 200; ++i) {
        const bool isChosen = std::find(chosen.begin(), chosen.end(), i) != chosen.end();
        if (isChosen) {
            EXPECT_FALSE(outside(i)) << "light " << i << " lights nothing the view sees";
        } else if (outside(i)) {
            ++skipped;
        } else {
            EXPECT_LE(score(i), score(chosen.back()) + 1e-6) << "light " << i << " covers more of the view than one chosen";
        }
    }
    EXPECT_GT(skipped, 0) << "the random lights should include some out of view";
}

}  // namespace
}  // namespace tessera::render
