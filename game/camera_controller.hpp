#pragma once
// A free-flying camera: WASD along the view, Q/E down and up, right mouse to look, Shift faster, scroll to
// change speed. It owns position and orientation, so a reload that replaces the scene does not move it.
#include <glm/glm.hpp>

#include "tessera/platform/window_context.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::game {

class CameraController {
public:
    // Starts where the scene's camera stands, looking at its target.
    explicit CameraController(const describe::Camera& start);

    // `look`: the right mouse button is held for the camera (not for a panel). The caller leaves out input
    // the UI took (keys while a text field has focus, scrolling over a panel).
    void update(const platform::InputState& input, bool look, double seconds);
    // Writes position and target; field of view and clip planes stay the scene file's. The target sits at the
    // focus distance along the view, so depth of field keeps focusing where the scene's camera looked.
    void apply(describe::Camera& camera) const;

    [[nodiscard]] glm::vec3 position() const { return mPosition; }
    [[nodiscard]] glm::vec3 forward() const;
    [[nodiscard]] float speed() const { return mSpeed; }
    void setSpeed(float metresPerSecond);
    [[nodiscard]] float focusDistance() const { return mFocusDistance; }
    void setFocusDistance(float metres);
    [[nodiscard]] float yawDegrees() const;
    [[nodiscard]] float pitchDegrees() const;

private:
    glm::vec3 mPosition{0.0f};
    float mYaw = 0.0f;    // radians, 0 looks down -Z, positive turns right
    float mPitch = 0.0f;  // radians, positive looks up
    float mSpeed = 4.0f;
    float mFocusDistance = 10.0f;
};

}  // namespace tessera::game
