// The transform gizmo (ui/gizmo.hpp): its math against glm's own projection and rotation, and whole drags
// through ImGui's input (a context with no window and no GL: the mouse set by hand, frame by frame), in the
// hardest cases: the object's own tilted axes, snapping, a ring dragged past half a turn.
#if TESSERA_HAVE_UI
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include <glm/gtc/matrix_transform.hpp>

#include "imgui_frames.hpp"
#include "tessera/ui/gizmo.hpp"

namespace tessera::testing {
namespace {

const glm::mat4 kViewProjection = glm::perspective(glm::radians(50.0f), 16.0f / 9.0f, 0.1f, 100.0f) *
                                  glm::lookAt(glm::vec3(4.0f, 3.0f, 6.0f), glm::vec3(0.0f, 0.5f, 0.0f), glm::vec3(0, 1, 0));
const ui::GizmoView kView{kViewProjection, {1280.0f, 720.0f}};

float largestDifference(const glm::mat3& a, const glm::mat3& b) {
    float d = 0.0f;
    for (int c = 0; c < 3; ++c)
        for (int r = 0; r < 3; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
    return d;
}

// Hover at `from`, press, drag to `to` in `steps`, release; the target as the gizmo left it.
ui::GizmoTarget drag(ui::GizmoMode mode, ui::GizmoSpace space, ui::GizmoTarget target, const std::vector<glm::vec2>& path,
                     const ui::GizmoSnap& snap = {}, bool* grabbed = nullptr) {
    ImGuiFrames frames;
    ui::Gizmo gizmo;
    auto step = [&](const glm::vec2& at, bool down) { frames.frame(at, down, [&] { (void)gizmo.manipulate(kView, mode, space, target, snap); }); };
    step(path.front(), false);
    step(path.front(), true);
    if (grabbed) *grabbed = gizmo.dragging();
    for (const glm::vec2& p : path) step(p, true);
    step(path.back(), false);
    EXPECT_FALSE(gizmo.dragging());
    return target;
}

glm::vec2 screen(const glm::vec3& p) {
    const auto s = ui::toScreen(kView, p);
    EXPECT_TRUE(s);
    return s.value_or(glm::vec2(0.0f));
}

// The point of a ring (the gizmo's radius about `axis` through `centre`) at `angle` radians, on screen.
glm::vec2 ringPoint(const glm::vec3& centre, const glm::vec3& axis, float angle) {
    const auto [u, v] = ui::ringBasis(axis);
    const float r = ui::Gizmo::handleLength(kView, centre) * ui::Gizmo::kRingRadius;
    return screen(centre + (u * std::cos(angle) + v * std::sin(angle)) * r);
}

TEST(Gizmo, AnglesRoundTripThroughTheTransformsOwnMatrix) {
    // Against describe::Transform::matrix() (glm's rotations, Y then X then Z), gimbal lock included.
    for (const glm::vec3& d : {glm::vec3(0), glm::vec3(30, 45, 60), glm::vec3(-80, 170, -120), glm::vec3(90, 20, 35), glm::vec3(-90, -50, 10),
                               glm::vec3(10, -179, 179), glm::vec3(89.9f, 5, 5)}) {
        describe::Transform t;
        t.rotationDegrees = d;
        const glm::mat3 r = ui::rotationOf(d);
        EXPECT_LT(largestDifference(r, glm::mat3(t.matrix())), 1e-5f) << d.x << " " << d.y << " " << d.z;
        EXPECT_LT(largestDifference(ui::rotationOf(ui::anglesOf(r)), r), 1e-3f) << d.x << " " << d.y << " " << d.z;
    }
}

TEST(Gizmo, RingAngleIsTheAngleOfThePointUnderTheCursor) {
    const glm::vec3 centre(0.5f, 0.5f, -0.25f);
    for (const glm::vec3& axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1), glm::normalize(glm::vec3(1, 2, -1))}) {
        const auto [u, v] = ui::ringBasis(axis);
        EXPECT_LT(glm::length(glm::cross(u, v) - axis), 1e-5f);
        for (const float angle : {-3.0f, -1.2f, 0.0f, 0.7f, 2.9f}) {
            const auto a = ui::ringAngleUnder(kView, centre, axis, ringPoint(centre, axis, angle));
            ASSERT_TRUE(a);
            EXPECT_NEAR(*a, angle, 5e-3f);
        }
    }
}

TEST(Gizmo, DraggingAnAxisPutsThePointUnderTheCursor) {
    const glm::vec3 origin(0.5f, 0.5f, -0.25f);
    for (const glm::vec3& axis : {glm::vec3(1, 0, 0), glm::vec3(0, 1, 0), glm::vec3(0, 0, 1)})
        for (const float distance : {-2.5f, 0.0f, 0.75f, 3.0f}) {
            const auto s = ui::axisParameterUnder(kView, origin, axis, screen(origin + axis * distance));
            ASSERT_TRUE(s);
            EXPECT_NEAR(*s, distance, 2e-3f) << "axis " << axis.x << axis.y << axis.z;
        }
    // A cursor off the axis gives the axis point nearest its ray: its screen position is the nearest there.
    const auto off = ui::axisParameterUnder(kView, origin, {1, 0, 0}, {700.0f, 200.0f});
    ASSERT_TRUE(off);
    const glm::vec2 at = screen(origin + glm::vec3(*off, 0, 0));
    const glm::vec2 a = screen(origin + glm::vec3(*off - 0.05f, 0, 0)), b = screen(origin + glm::vec3(*off + 0.05f, 0, 0));
    EXPECT_LE(glm::length(at - glm::vec2(700, 200)), glm::length(a - glm::vec2(700, 200)) + 0.5f);
    EXPECT_LE(glm::length(at - glm::vec2(700, 200)), glm::length(b - glm::vec2(700, 200)) + 0.5f);
    EXPECT_FLOAT_EQ(ui::distanceToSegment({5, 5}, {0, 0}, {10, 0}), 5.0f);
    EXPECT_FLOAT_EQ(ui::distanceToSegment({-3, 4}, {0, 0}, {10, 0}), 5.0f);
    // Behind the camera there is no screen position.
    EXPECT_FALSE(ui::toScreen(kView, glm::vec3(8.0f, 6.0f, 12.0f)));
}

TEST(Gizmo, MovingAlongTheObjectsOwnAxisFollowsTheCursor) {
    describe::Transform t;
    t.position = {0.5f, 0.5f, -0.25f};
    t.rotationDegrees = {20.0f, 35.0f, -10.0f};
    const ui::GizmoTarget start = ui::GizmoTarget::of(t);
    const glm::vec3 axis = glm::normalize(start.rotation[0]);
    const float length = ui::Gizmo::handleLength(kView, t.position);
    // Grab the arrow at 80% of its length, let go where the axis point 1.3 m further is.
    const glm::vec3 grab = t.position + axis * length * 0.8f;
    const glm::vec2 from = screen(grab), to = screen(grab + axis * 1.3f);
    const ui::GizmoTarget moved = drag(ui::GizmoMode::Translate, ui::GizmoSpace::Local, start, {from, screen(grab + axis * 0.65f), to});
    // Where the axis passes under the cursor's whole pixels, from where it was grabbed: about 1.3 m.
    const float along = *ui::axisParameterUnder(kView, start.position, axis, mousePixel(to)) - *ui::axisParameterUnder(kView, start.position, axis, mousePixel(from));
    EXPECT_NEAR(along, 1.3f, 0.02f);
    EXPECT_LT(glm::length(moved.position - (start.position + axis * along)), 1e-4f);
    EXPECT_EQ(moved.rotation, start.rotation);
    EXPECT_EQ(moved.scale, start.scale);
    // The angles of a moved object stay the file's own (no 200 -> -160 rewrite).
    describe::Transform back = t;
    back.rotationDegrees = {200.0f, 0.0f, 0.0f};
    ui::GizmoTarget shifted = ui::GizmoTarget::of(back);
    shifted.position += glm::vec3(1.0f);
    shifted.applyTo(back);
    EXPECT_EQ(back.rotationDegrees, glm::vec3(200.0f, 0.0f, 0.0f));
}

TEST(Gizmo, RotatingATiltedObjectAboutItsOwnAxisTurnsItByTheCursorsAngle) {
    describe::Transform t;
    t.position = {0.5f, 0.5f, -0.25f};
    t.rotationDegrees = {30.0f, 45.0f, 15.0f};
    const ui::GizmoTarget start = ui::GizmoTarget::of(t);
    for (const int a : {0, 1, 2}) {
        const glm::vec3 axis = glm::normalize(start.rotation[a]);
        // Around the ring from 0.3 rad to 0.3 + 2.4 rad, past half a turn in steps of 0.3 rad.
        std::vector<glm::vec2> path;
        for (int i = 0; i <= 8; ++i) path.push_back(ringPoint(t.position, axis, 0.3f + 0.3f * static_cast<float>(i)));
        bool grabbed = false;
        const ui::GizmoTarget turned = drag(ui::GizmoMode::Rotate, ui::GizmoSpace::Local, start, path, {}, &grabbed);
        ASSERT_TRUE(grabbed) << "ring " << a;
        // The angle the cursor's whole pixels swept: 2.4 rad give or take what a pixel is on this ring.
        const float swept = sweptAngle(kView, t.position, axis, path);
        EXPECT_NEAR(swept, 2.4f, 0.2f) << "ring " << a;
        const glm::mat3 expected = glm::mat3(glm::rotate(glm::mat4(1.0f), swept, axis)) * start.rotation;
        EXPECT_LT(largestDifference(turned.rotation, expected), 1e-4f) << "ring " << a;
        // In the object's own terms: a turn about its own axis a, the other axes carried along.
        const glm::mat3 own = glm::mat3(glm::rotate(glm::mat4(1.0f), swept, glm::vec3(a == 0, a == 1, a == 2)));
        EXPECT_LT(largestDifference(turned.rotation, start.rotation * own), 1e-4f) << "ring " << a;
        EXPECT_EQ(turned.position, start.position);
        // And the angles written back describe that rotation.
        describe::Transform written = t;
        turned.applyTo(written);
        EXPECT_LT(largestDifference(glm::mat3(written.matrix()), turned.rotation), 1e-4f);
    }
}

TEST(Gizmo, RotationSnapsToWholeSteps) {
    ui::GizmoTarget start;
    start.position = {0.5f, 0.5f, -0.25f};
    const glm::vec3 y(0, 1, 0);
    // 40 degrees of cursor with 15-degree snapping: 45.
    const ui::GizmoTarget turned = drag(ui::GizmoMode::Rotate, ui::GizmoSpace::World, start,
                                        {ringPoint(start.position, y, 1.0f), ringPoint(start.position, y, 1.0f + glm::radians(40.0f))}, {0.0f, 15.0f, 0.0f});
    EXPECT_LT(largestDifference(turned.rotation, glm::mat3(glm::rotate(glm::mat4(1.0f), glm::radians(45.0f), y))), 1e-4f);
}

TEST(Gizmo, ScalingAlongAnAxisScalesByTheCursorsDistanceRatio) {
    describe::Transform t;
    t.position = {0.5f, 0.5f, -0.25f};
    t.rotationDegrees = {0.0f, 60.0f, 0.0f};
    t.scale = {2.0f, 1.0f, 0.5f};
    const ui::GizmoTarget start = ui::GizmoTarget::of(t);
    const glm::vec3 axis = glm::normalize(start.rotation[2]);
    const float length = ui::Gizmo::handleLength(kView, t.position);
    const glm::vec3 grab = t.position + axis * length * 0.9f;
    const glm::vec2 to = screen(t.position + axis * length * 1.35f);
    const ui::GizmoTarget scaled = drag(ui::GizmoMode::Scale, ui::GizmoSpace::World, start, {screen(grab), to});
    // The ratio of the axis points under the cursor's whole pixels, then and now: about 1.35 / 0.9 = 1.5.
    const float ratio = *ui::axisParameterUnder(kView, t.position, axis, mousePixel(to)) / *ui::axisParameterUnder(kView, t.position, axis, mousePixel(screen(grab)));
    EXPECT_NEAR(ratio, 1.5f, 0.02f);
    EXPECT_NEAR(scaled.scale.z, 0.5f * ratio, 1e-5f);
    EXPECT_EQ(scaled.scale.x, 2.0f);
    EXPECT_EQ(scaled.scale.y, 1.0f);
    EXPECT_EQ(scaled.position, start.position);
    // Snapped: 1.5x of the grab becomes a whole tenth; a drag through the centre never reaches zero.
    const ui::GizmoTarget snapped = drag(ui::GizmoMode::Scale, ui::GizmoSpace::World, start, {screen(grab), screen(t.position + axis * length * 1.12f)}, {0, 0, 0.1f});
    EXPECT_NEAR(snapped.scale.z, 0.5f * 1.2f, 1e-4f);
    const ui::GizmoTarget flat = drag(ui::GizmoMode::Scale, ui::GizmoSpace::World, start, {screen(grab), screen(t.position - axis * length)});
    EXPECT_GT(flat.scale.z, 0.0f);
    // The centre square scales all three alike.
    const glm::vec2 c = screen(t.position);
    const ui::GizmoTarget uniform = drag(ui::GizmoMode::Scale, ui::GizmoSpace::World, start, {c, c + glm::vec2(50.0f, 0.0f)});
    EXPECT_NEAR(uniform.scale.x / start.scale.x, 1.5f, 1e-4f);
    EXPECT_NEAR(uniform.scale.y / start.scale.y, 1.5f, 1e-4f);
    EXPECT_NEAR(uniform.scale.z / start.scale.z, 1.5f, 1e-4f);
}

TEST(Gizmo, NothingChangesWithoutAGrab) {
    ui::GizmoTarget start;
    start.position = {0.5f, 0.5f, -0.25f};
    // A press far from every handle, then a drag: no handle is taken.
    bool grabbed = true;
    const ui::GizmoTarget after = drag(ui::GizmoMode::Rotate, ui::GizmoSpace::World, start, {{20.0f, 20.0f}, {600.0f, 300.0f}}, {}, &grabbed);
    EXPECT_FALSE(grabbed);
    EXPECT_EQ(after.rotation, start.rotation);
    EXPECT_EQ(after.position, start.position);
}

// Issue #38 defect 5: the gizmo drew over every panel and modal (the quit prompt's Cancel button). It draws into the
// background list, under every window, and a window over it takes the click.
TEST(Gizmo, DrawsUnderEveryWindow) {
    ImGuiFrames frames;
    ui::Gizmo gizmo;
    ui::GizmoTarget target;
    std::size_t background = 0, foreground = 0;
    frames.frame({0, 0}, false, [&] {
        ImGui::SetNextWindowPos(ImVec2(0, 0));
        ImGui::SetNextWindowSize(ImVec2(1280, 720));
        ImGui::Begin("a panel over the whole view", nullptr, ImGuiWindowFlags_NoSavedSettings);
        ImGui::End();
        (void)gizmo.manipulate(kView, ui::GizmoMode::Translate, ui::GizmoSpace::World, target, {});
        background = static_cast<std::size_t>(ImGui::GetBackgroundDrawList()->VtxBuffer.Size);
        foreground = static_cast<std::size_t>(ImGui::GetForegroundDrawList()->VtxBuffer.Size);
    });
    EXPECT_GT(background, 0u) << "the gizmo is drawn";
    EXPECT_EQ(foreground, 0u) << "and nothing over the windows";
    // A press on an arrow's tip under the panel: the panel has the mouse, the gizmo takes nothing.
    const glm::vec2 tip = screen(target.position + glm::vec3(ui::Gizmo::handleLength(kView, target.position), 0.0f, 0.0f));
    for (bool down : {false, true, true})
        frames.frame(tip, down, [&] {
            ImGui::SetNextWindowPos(ImVec2(0, 0));
            ImGui::SetNextWindowSize(ImVec2(1280, 720));
            ImGui::Begin("a panel over the whole view", nullptr, ImGuiWindowFlags_NoSavedSettings);
            ImGui::End();
            (void)gizmo.manipulate(kView, ui::GizmoMode::Translate, ui::GizmoSpace::World, target, {});
        });
    EXPECT_FALSE(gizmo.dragging());
}

}  // namespace
}  // namespace tessera::testing
#endif
