#pragma once
// The transform gizmo drawn over the view with ImGui: move (three axis arrows), rotate (three rings) and scale
// (three axis handles and a centre square for all three), along the world's axes or the object's own. Dragging
// keeps what was grabbed under the cursor: the point of the axis line nearest the cursor's ray, the ring's angle
// where the ray meets the ring's plane. The math is free of ImGui so it is tested on its own.
#include <optional>

#include <glm/glm.hpp>

#include "tessera/describe/scene_desc.hpp"

namespace tessera::ui {

struct GizmoView {
    glm::mat4 viewProjection{1.0f};
    glm::vec2 size{1.0f};  // the view in pixels (top-left origin, as ImGui's mouse)
};

enum class GizmoMode { Translate, Rotate, Scale };
enum class GizmoSpace { World, Local };

// A world point in view pixels; nullopt behind the camera.
[[nodiscard]] std::optional<glm::vec2> toScreen(const GizmoView& view, const glm::vec3& world);
// Where on the line origin + s * axis the ray under pixel `mouse` passes closest: s. nullopt when the ray
// runs along the line (no single nearest point).
[[nodiscard]] std::optional<float> axisParameterUnder(const GizmoView& view, const glm::vec3& origin, const glm::vec3& axis, const glm::vec2& mouse);
// The angle (radians, counter-clockwise about `axis`) of the point where the ray under `mouse` meets the plane
// through `centre` normal to `axis`, measured from ringBasis(axis).first. nullopt when the ray runs in the plane.
[[nodiscard]] std::optional<float> ringAngleUnder(const GizmoView& view, const glm::vec3& centre, const glm::vec3& axis, const glm::vec2& mouse);
// Two unit vectors that span the plane normal to `axis`, with first x second = axis.
[[nodiscard]] std::pair<glm::vec3, glm::vec3> ringBasis(const glm::vec3& axis);
// Distance in pixels from `p` to the segment a-b.
[[nodiscard]] float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b);

// A transform's rotation (describe::Transform: Y, then X, then Z) as a matrix, and back to its angles in degrees.
[[nodiscard]] glm::mat3 rotationOf(const glm::vec3& rotationDegrees);
[[nodiscard]] glm::vec3 anglesOf(const glm::mat3& rotation);

// What a gizmo moves: a position, an orientation (its columns are the local axes) and a scale along them.
struct GizmoTarget {
    glm::vec3 position{0.0f};
    glm::mat3 rotation{1.0f};
    glm::vec3 scale{1.0f};
    [[nodiscard]] static GizmoTarget of(const describe::Transform& t);
    void applyTo(describe::Transform& t) const;  // position, angles (when the rotation changed) and scale
};

struct GizmoSnap {
    float distance = 0.0f;  // metres; 0: free
    float degrees = 0.0f;
    float factor = 0.0f;    // scale steps (0.1: 1.0, 1.1, 1.2 ...)
};

class Gizmo {
public:
    // Draws the handles of `mode` at the target (ImGui's foreground list), hovers and drags with ImGui's mouse.
    // Returns true on the frames it changed `target`. Scale always runs along the target's own axes; `space`
    // picks the axes of moving and rotating.
    bool manipulate(const GizmoView& view, GizmoMode mode, GizmoSpace space, GizmoTarget& target, const GizmoSnap& snap);
    // The world length of an axis handle at `at` (about 90 pixels on screen); rings have kRingRadius times it.
    [[nodiscard]] static float handleLength(const GizmoView& view, const glm::vec3& at);
    static constexpr float kRingRadius = 0.9f;
    [[nodiscard]] bool hovered() const { return mHovered >= 0; }
    [[nodiscard]] bool dragging() const { return mHandle >= 0; }

private:
    int mHovered = -1;        // 0-2: an axis, 3: the uniform-scale centre
    int mHandle = -1;         // the handle being dragged
    GizmoMode mDragMode = GizmoMode::Translate;
    GizmoTarget mStart;       // the target when the drag began
    glm::vec3 mAxis{0.0f};    // the dragged axis in world space, as it was when the drag began
    float mGrab = 0.0f;       // the axis parameter or ring angle under the cursor when it began
    glm::vec2 mGrabMouse{0.0f};
    float mTurned = 0.0f;     // radians a ring drag has turned so far
};

}  // namespace tessera::ui
