#pragma once
// The editor's view camera, as Blender, Unity and the Khronos viewer move theirs: fly (right mouse to look,
// WASD along the view, Q/E down and up, Shift faster, scroll to change the speed), orbit around a pivot (middle
// mouse, or Alt + left), pan the pivot with the view (Shift + middle mouse, or Alt + Shift + left), dolly towards
// it (scroll when not flying), and frame a box (F: the selection, Home: everything). Pure: the game turns window
// input into ViewInput, so the tests drive exactly what the window does. It owns position, orientation and pivot,
// so a reload that replaces the scene does not move it.
#include <glm/glm.hpp>

#include "tessera/describe/scene_desc.hpp"

namespace tessera::editor {

struct ViewInput {
    enum class Drag { None, Look, Orbit, Pan };
    Drag drag = Drag::None;
    double dx = 0.0, dy = 0.0;  // the cursor's movement this frame, in pixels (y down)
    double scroll = 0.0;        // notches (positive: away from the user, i.e. zoom in)
    glm::vec3 move{0.0f};       // fly keys held: x right (D - A), y up (E - Q), z forward (W - S)
    bool fast = false;          // Shift
    // Control, Alt or Super held: the letters are a shortcut's (Ctrl+S saves, Ctrl+D duplicates), not the fly
    // keys' - the camera does not move.
    bool modifier = false;
};

class ViewCamera {
public:
    // Where the scene's camera stands, looking at its target (the first pivot). `sceneRadius` (> 0: the scene's
    // bounding sphere) sets the fly speed: across the scene in about ten seconds, not the distance to the target in
    // three (which flew through the temple out to sea in one press).
    explicit ViewCamera(const describe::Camera& start, float sceneRadius = 0.0f);

    // One frame of input; `viewportHeight` in pixels (pan moves the pivot with the cursor).
    void update(const ViewInput& input, double seconds, float viewportHeight);
    // Looks at a sphere from the current direction, the pivot at its centre, the whole sphere inside the view with a
    // margin (`aspect`: width / height of the view).
    void frame(const glm::vec3& center, float radius, float aspect);
    // Writes position and target (the pivot: depth of field focuses there); field of view and clip planes stay
    // the scene file's.
    void apply(describe::Camera& camera) const;

    [[nodiscard]] glm::vec3 position() const { return mPivot - forward() * mDistance; }
    [[nodiscard]] glm::vec3 forward() const;
    [[nodiscard]] glm::vec3 pivot() const { return mPivot; }
    [[nodiscard]] float distance() const { return mDistance; }
    [[nodiscard]] float speed() const { return mSpeed; }
    void setSpeed(float metresPerSecond);
    // The pivot's distance, which is also the depth of field's focus.
    [[nodiscard]] float focusDistance() const { return mDistance; }
    void setFocusDistance(float metres);
    [[nodiscard]] float yawDegrees() const;
    [[nodiscard]] float pitchDegrees() const;

private:
    glm::vec3 mPivot{0.0f};
    float mDistance = 10.0f;
    float mYaw = 0.0f;    // radians, 0 looks down -Z, positive turns right
    float mPitch = 0.0f;  // radians, positive looks up
    float mSpeed = 4.0f;
    float mFovDegrees = 60.0f;
};

}  // namespace tessera::editor
