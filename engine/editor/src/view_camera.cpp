#include "tessera/editor/view_camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace tessera::editor {

namespace {
constexpr float kLookRadiansPerPixel = 0.003f;
constexpr float kOrbitRadiansPerPixel = 0.006f;
constexpr float kFastFactor = 4.0f;
constexpr float kSpeedPerNotch = 1.2f;
constexpr float kDollyPerNotch = 0.85f;  // the pivot's distance per scroll notch towards it
constexpr float kMinSpeed = 0.1f;
constexpr float kMaxSpeed = 500.0f;
constexpr float kMinDistance = 0.05f;
constexpr float kMaxDistance = 10000.0f;
constexpr float kFrameMargin = 1.15f;  // a framed sphere's radius fills 1 / 1.15 of the view's half-size
// Looking straight up or down makes "forward" and "up" parallel; stop just short of it.
constexpr float kMaxPitch = glm::half_pi<float>() - 0.01f;
}  // namespace

ViewCamera::ViewCamera(const describe::Camera& start, float sceneRadius) : mFovDegrees(start.fovDegrees) {
    const glm::vec3 d = start.target - start.position;
    const float length = glm::length(d);
    if (length > 1e-6f) {
        const glm::vec3 n = d / length;
        mYaw = std::atan2(n.x, -n.z);
        mPitch = std::clamp(std::asin(std::clamp(n.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    }
    mDistance = std::clamp(length > 1e-6f ? length : 10.0f, kMinDistance, kMaxDistance);
    mPivot = start.position + forward() * mDistance;
    setSpeed(sceneRadius > 0.0f ? 2.0f * sceneRadius / 10.0f : mDistance / 3.0f);
}

glm::vec3 ViewCamera::forward() const {
    return {std::cos(mPitch) * std::sin(mYaw), std::sin(mPitch), -std::cos(mPitch) * std::cos(mYaw)};
}

void ViewCamera::setSpeed(float metresPerSecond) { mSpeed = std::clamp(metresPerSecond, kMinSpeed, kMaxSpeed); }

void ViewCamera::setFocusDistance(float metres) {
    const glm::vec3 eye = position();
    mDistance = std::clamp(metres, kMinDistance, kMaxDistance);
    mPivot = eye + forward() * mDistance;  // the camera stays; the pivot slides along the view
}

float ViewCamera::yawDegrees() const { return glm::degrees(mYaw); }
float ViewCamera::pitchDegrees() const { return glm::degrees(mPitch); }

void ViewCamera::update(const ViewInput& input, double seconds, float viewportHeight) {
    const glm::vec3 eye = position();
    switch (input.drag) {
        case ViewInput::Drag::Look:  // turn in place: the pivot swings round the eye
            mYaw += static_cast<float>(input.dx) * kLookRadiansPerPixel;
            mPitch = std::clamp(mPitch - static_cast<float>(input.dy) * kLookRadiansPerPixel, -kMaxPitch, kMaxPitch);
            mPivot = eye + forward() * mDistance;
            break;
        case ViewInput::Drag::Orbit:  // turn round the pivot: the eye swings, the pivot stays where it is on screen
            mYaw += static_cast<float>(input.dx) * kOrbitRadiansPerPixel;
            mPitch = std::clamp(mPitch - static_cast<float>(input.dy) * kOrbitRadiansPerPixel, -kMaxPitch, kMaxPitch);
            break;
        case ViewInput::Drag::Pan: {  // the pivot (and the eye) follow the cursor: a point at the pivot's depth stays under it
            const glm::vec3 f = forward();
            const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
            const glm::vec3 up = glm::cross(right, f);
            const float metresPerPixel = 2.0f * mDistance * std::tan(glm::radians(mFovDegrees) * 0.5f) / std::max(1.0f, viewportHeight);
            mPivot += (-static_cast<float>(input.dx) * right + static_cast<float>(input.dy) * up) * metresPerPixel;
            break;
        }
        case ViewInput::Drag::None: break;
    }
    if (input.scroll != 0.0) {
        if (input.drag == ViewInput::Drag::Look) {
            setSpeed(mSpeed * std::pow(kSpeedPerNotch, static_cast<float>(input.scroll)));
        } else {
            mDistance = std::clamp(mDistance * std::pow(kDollyPerNotch, static_cast<float>(input.scroll)), kMinDistance, kMaxDistance);
        }
    }
    if (input.modifier || glm::length(input.move) < 1e-6f) return;
    const glm::vec3 f = forward();
    const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
    const glm::vec3 step = glm::normalize(input.move.x * right + input.move.y * glm::vec3(0.0f, 1.0f, 0.0f) + input.move.z * f);
    mPivot += step * mSpeed * (input.fast ? kFastFactor : 1.0f) * static_cast<float>(seconds);  // eye and pivot fly together
}

void ViewCamera::frame(const glm::vec3& center, float radius, float aspect) {
    const float halfY = glm::radians(mFovDegrees) * 0.5f;
    const float halfX = std::atan(std::tan(halfY) * std::max(aspect, 1e-3f));
    const float half = std::min(halfX, halfY);
    mPivot = center;
    mDistance = std::clamp(std::max(radius, 1e-3f) * kFrameMargin / std::sin(half), kMinDistance, kMaxDistance);
}

void ViewCamera::apply(describe::Camera& camera) const {
    camera.position = position();
    camera.target = mPivot;
}

}  // namespace tessera::editor
