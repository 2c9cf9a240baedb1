#include "camera_controller.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/constants.hpp>

namespace tessera::game {

namespace {
constexpr float kLookRadiansPerPixel = 0.003f;
constexpr float kFastFactor = 4.0f;
constexpr float kScrollFactor = 1.2f;  // per scroll notch
constexpr float kMinSpeed = 0.1f;
constexpr float kMaxSpeed = 500.0f;
// Looking straight up or down makes "forward" and "up" parallel; stop just short of it.
constexpr float kMaxPitch = glm::half_pi<float>() - 0.01f;
}  // namespace

CameraController::CameraController(const describe::Camera& start) : mPosition(start.position) {
    const glm::vec3 d = start.target - start.position;
    if (glm::length(d) > 1e-6f) {
        const glm::vec3 n = glm::normalize(d);
        mYaw = std::atan2(n.x, -n.z);
        mPitch = std::clamp(std::asin(std::clamp(n.y, -1.0f, 1.0f)), -kMaxPitch, kMaxPitch);
    }
    // A sensible pace for the scene's scale: cross the distance to the target in about three seconds.
    setSpeed(glm::length(d) / 3.0f);
    setFocusDistance(glm::length(d));
}

glm::vec3 CameraController::forward() const {
    return {std::cos(mPitch) * std::sin(mYaw), std::sin(mPitch), -std::cos(mPitch) * std::cos(mYaw)};
}

void CameraController::setSpeed(float metresPerSecond) { mSpeed = std::clamp(metresPerSecond, kMinSpeed, kMaxSpeed); }
void CameraController::setFocusDistance(float metres) { mFocusDistance = std::clamp(metres, 0.05f, 10000.0f); }
float CameraController::yawDegrees() const { return glm::degrees(mYaw); }
float CameraController::pitchDegrees() const { return glm::degrees(mPitch); }

void CameraController::update(const platform::InputState& input, bool look, double seconds) {
    using platform::Key;
    if (look) {
        mYaw += static_cast<float>(input.mouseDeltaX) * kLookRadiansPerPixel;
        mPitch = std::clamp(mPitch - static_cast<float>(input.mouseDeltaY) * kLookRadiansPerPixel, -kMaxPitch, kMaxPitch);
    }
    if (input.scroll != 0.0) setSpeed(mSpeed * std::pow(kScrollFactor, static_cast<float>(input.scroll)));
    const glm::vec3 f = forward();
    const glm::vec3 right = glm::normalize(glm::cross(f, glm::vec3(0.0f, 1.0f, 0.0f)));
    glm::vec3 step{0.0f};
    if (input.isDown(Key::W)) step += f;
    if (input.isDown(Key::S)) step -= f;
    if (input.isDown(Key::D)) step += right;
    if (input.isDown(Key::A)) step -= right;
    if (input.isDown(Key::E)) step.y += 1.0f;
    if (input.isDown(Key::Q)) step.y -= 1.0f;
    if (glm::length(step) < 1e-6f) return;
    const float speed = mSpeed * (input.isDown(Key::Shift) ? kFastFactor : 1.0f);
    mPosition += glm::normalize(step) * speed * static_cast<float>(seconds);
}

void CameraController::apply(describe::Camera& camera) const {
    camera.position = mPosition;
    camera.target = mPosition + forward() * mFocusDistance;
}

}  // namespace tessera::game
