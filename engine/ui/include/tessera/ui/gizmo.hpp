#pragma once
// A translate gizmo drawn over the view with ImGui: three axis arrows at a point; dragging one moves the point
// along that world axis, exactly under the cursor (the point of the axis line nearest the cursor's ray), with
// optional snapping. The math is free of ImGui so it is tested on its own.
#include <optional>

#include <glm/glm.hpp>

namespace tessera::ui {

struct GizmoView {
    glm::mat4 viewProjection{1.0f};
    glm::vec2 size{1.0f};  // the view in pixels (top-left origin, as ImGui's mouse)
};

// A world point in view pixels; nullopt behind the camera.
[[nodiscard]] std::optional<glm::vec2> toScreen(const GizmoView& view, const glm::vec3& world);
// Where on the line origin + s * axis the ray under pixel `mouse` passes closest: s. nullopt when the ray
// runs along the line (no single nearest point).
[[nodiscard]] std::optional<float> axisParameterUnder(const GizmoView& view, const glm::vec3& origin, const glm::vec3& axis, const glm::vec2& mouse);
// Distance in pixels from `p` to the segment a-b.
[[nodiscard]] float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b);

class TranslateGizmo {
public:
    // Draws the arrows at `position` (ImGui's foreground list), hovers and drags with ImGui's mouse. Returns
    // true on the frames it moved `position`; `snap` > 0 rounds the moved distance to multiples of it.
    bool manipulate(const GizmoView& view, glm::vec3& position, float snap);
    [[nodiscard]] bool hovered() const { return mHovered >= 0; }
    [[nodiscard]] bool dragging() const { return mAxis >= 0; }

private:
    int mHovered = -1;
    int mAxis = -1;          // the axis being dragged
    glm::vec3 mStart{0.0f};  // the position when the drag began
    float mGrab = 0.0f;      // the axis parameter under the cursor when it began
};

}  // namespace tessera::ui
