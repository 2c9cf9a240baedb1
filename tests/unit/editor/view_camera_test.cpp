// The editor's view camera (editor/view_camera.hpp): shortcuts with a modifier do not fly it (issue #38 defect 1:
// Ctrl+S moved the camera 1.6 m); orbit keeps the pivot where it is on screen; pan keeps the grabbed point under
// the cursor; dolly moves towards the pivot; frame puts a box inside the view with a margin; the fly speed follows
// the scene's size. Checked by projecting points through the camera it writes (describe::Camera's matrices).
#include <gtest/gtest.h>

#include "tessera/editor/view_camera.hpp"

namespace tessera::editor {
namespace {

constexpr float kWidth = 1280.0f, kHeight = 720.0f;

describe::Camera startCamera() {
    describe::Camera c;
    c.position = {0.0f, 5.0f, 11.0f};
    c.target = {0.0f, 1.0f, 0.0f};
    c.fovDegrees = 50.0f;
    return c;
}

// A world point in window pixels (y down) through the camera `view` writes.
glm::vec2 onScreen(const ViewCamera& view, const glm::vec3& p) {
    describe::Camera c = startCamera();
    view.apply(c);
    const glm::vec4 clip = c.projection(kWidth / kHeight) * c.view() * glm::vec4(p, 1.0f);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    return {(ndc.x * 0.5f + 0.5f) * kWidth, (0.5f - ndc.y * 0.5f) * kHeight};
}

TEST(ViewCamera, ShortcutsWithAModifierDoNotFly) {
    ViewCamera view(startCamera());
    ViewInput ctrlS;
    ctrlS.move = {0.0f, 0.0f, -1.0f};  // S
    ctrlS.modifier = true;
    for (int i = 0; i < 30; ++i) view.update(ctrlS, 1.0 / 60.0, kHeight);
    EXPECT_EQ(view.position(), glm::vec3(0.0f, 5.0f, 11.0f)) << "Ctrl+S saves; it does not move the camera";
    ViewInput s = ctrlS;
    s.modifier = false;
    view.update(s, 0.5, kHeight);
    EXPECT_GT(glm::length(view.position() - glm::vec3(0.0f, 5.0f, 11.0f)), 0.1f) << "S alone still flies back";
}

TEST(ViewCamera, OrbitKeepsThePivotOnItsScreenPointAndItsDistance) {
    ViewCamera view(startCamera());
    const glm::vec3 pivot = view.pivot();
    const glm::vec2 before = onScreen(view, pivot);
    const glm::vec3 eyeBefore = view.position();
    ViewInput orbit;
    orbit.drag = ViewInput::Drag::Orbit;
    orbit.dx = 120.0;
    orbit.dy = -40.0;
    view.update(orbit, 1.0 / 60.0, kHeight);
    EXPECT_LT(glm::length(onScreen(view, pivot) - before), 0.01f);
    EXPECT_NEAR(glm::length(view.position() - pivot), glm::length(eyeBefore - pivot), 1e-4f);
    EXPECT_GT(glm::length(view.position() - eyeBefore), 1.0f) << "the eye went round";
    EXPECT_EQ(view.pivot(), pivot);
}

TEST(ViewCamera, PanKeepsTheGrabbedPointUnderTheCursor) {
    ViewCamera view(startCamera());
    const glm::vec3 grabbed = view.pivot();  // under the cursor at the view's centre, at the pivot's depth
    const glm::vec2 before = onScreen(view, grabbed);
    ViewInput pan;
    pan.drag = ViewInput::Drag::Pan;
    pan.dx = 90.0;
    pan.dy = 35.0;
    view.update(pan, 1.0 / 60.0, kHeight);
    const glm::vec2 after = onScreen(view, grabbed);
    EXPECT_NEAR(after.x - before.x, 90.0f, 0.5f);
    EXPECT_NEAR(after.y - before.y, 35.0f, 0.5f);
}

TEST(ViewCamera, ScrollDollysTowardsThePivotAndChangesTheSpeedWhileFlying) {
    ViewCamera view(startCamera());
    const float distance = view.distance(), speed = view.speed();
    const glm::vec3 pivot = view.pivot();
    ViewInput scroll;
    scroll.scroll = 2.0;
    view.update(scroll, 1.0 / 60.0, kHeight);
    EXPECT_NEAR(view.distance(), distance * 0.85f * 0.85f, 1e-4f);
    EXPECT_EQ(view.pivot(), pivot);
    EXPECT_EQ(view.speed(), speed);
    scroll.drag = ViewInput::Drag::Look;
    view.update(scroll, 1.0 / 60.0, kHeight);
    EXPECT_NEAR(view.speed(), speed * 1.44f, 1e-4f);
}

TEST(ViewCamera, FramePutsTheBoxInsideTheViewWithAMargin) {
    for (const float aspect : {kWidth / kHeight, 0.5f}) {
        ViewCamera view(startCamera());
        const glm::vec3 low(3.0f, 0.0f, -8.0f), high(7.0f, 2.0f, -5.0f);
        const glm::vec3 center = (low + high) * 0.5f;
        view.frame(center, glm::length(high - low) * 0.5f, aspect);
        describe::Camera c = startCamera();
        view.apply(c);
        const glm::mat4 viewProjection = c.projection(aspect) * c.view();
        float largest = 0.0f;
        for (int corner = 0; corner < 8; ++corner) {
            const glm::vec3 p((corner & 1) ? high.x : low.x, (corner & 2) ? high.y : low.y, (corner & 4) ? high.z : low.z);
            const glm::vec4 clip = viewProjection * glm::vec4(p, 1.0f);
            ASSERT_GT(clip.w, 0.0f) << "in front";
            largest = std::max({largest, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
        }
        EXPECT_LT(largest, 0.95f) << "inside with a margin (aspect " << aspect << ")";
        EXPECT_GT(largest, 0.4f) << "and not lost in the middle (aspect " << aspect << ")";
        EXPECT_LT(glm::length(view.pivot() - center), 1e-5f);
    }
}

TEST(ViewCamera, FlySpeedFollowsTheSceneSize) {
    ViewCamera temple(startCamera(), 60.0f);
    ViewInput w;
    w.move = {0.0f, 0.0f, 1.0f};
    const glm::vec3 start = temple.position();
    temple.update(w, 3.0, kHeight);  // a 3 s press of W
    const float flown = glm::length(temple.position() - start);
    EXPECT_NEAR(flown, 3.0f * 2.0f * 60.0f / 10.0f, 1e-3f) << "across the scene's 120 m in ten seconds";
    EXPECT_LT(flown, 60.0f) << "not out of the scene in one press";
}

}  // namespace
}  // namespace tessera::editor
