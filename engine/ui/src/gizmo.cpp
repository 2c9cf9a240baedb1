#include "tessera/ui/gizmo.hpp"

#include <imgui.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

namespace tessera::ui {

namespace {

constexpr float kPi = 3.14159265358979f;
constexpr float kPickPixels = 8.0f;  // a handle is under the cursor within this distance
constexpr int kRingSegments = 64;

struct Ray {
    glm::vec3 origin, direction;
};

Ray rayUnder(const GizmoView& view, const glm::vec2& mouse) {
    const glm::mat4 inverse = glm::inverse(view.viewProjection);
    const glm::vec2 ndc(mouse.x / view.size.x * 2.0f - 1.0f, 1.0f - mouse.y / view.size.y * 2.0f);
    const glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 origin = glm::vec3(a) / a.w;
    return {origin, glm::normalize(glm::vec3(b) / b.w - origin)};
}

float wrapAngle(float a) {
    while (a > kPi) a -= 2.0f * kPi;
    while (a <= -kPi) a += 2.0f * kPi;
    return a;
}

float snapped(float value, float step) { return step > 0.0f ? std::round(value / step) * step : value; }

}  // namespace

std::optional<glm::vec2> toScreen(const GizmoView& view, const glm::vec3& world) {
    const glm::vec4 c = view.viewProjection * glm::vec4(world, 1.0f);
    if (c.w <= 1e-5f) return std::nullopt;
    return glm::vec2((c.x / c.w * 0.5f + 0.5f) * view.size.x, (0.5f - c.y / c.w * 0.5f) * view.size.y);
}

std::optional<float> axisParameterUnder(const GizmoView& view, const glm::vec3& origin, const glm::vec3& axis, const glm::vec2& mouse) {
    const Ray r = rayUnder(view, mouse);
    const glm::vec3 u = glm::normalize(axis);
    // Closest points of two lines: origin + s u and r.origin + t r.direction.
    const glm::vec3 w = origin - r.origin;
    const float uv = glm::dot(u, r.direction), uw = glm::dot(u, w), vw = glm::dot(r.direction, w);
    const float denominator = 1.0f - uv * uv;
    if (denominator < 1e-6f) return std::nullopt;
    return (uv * vw - uw) / denominator;
}

std::pair<glm::vec3, glm::vec3> ringBasis(const glm::vec3& axis) {
    const glm::vec3 n = glm::normalize(axis);
    const glm::vec3 helper = std::abs(n.x) < 0.9f ? glm::vec3(1, 0, 0) : glm::vec3(0, 1, 0);
    const glm::vec3 u = glm::normalize(glm::cross(n, helper));
    return {u, glm::cross(n, u)};
}

std::optional<float> ringAngleUnder(const GizmoView& view, const glm::vec3& centre, const glm::vec3& axis, const glm::vec2& mouse) {
    const Ray r = rayUnder(view, mouse);
    const glm::vec3 n = glm::normalize(axis);
    const float along = glm::dot(r.direction, n);
    if (std::abs(along) < 1e-4f) return std::nullopt;
    const float t = glm::dot(centre - r.origin, n) / along;
    if (t < 0.0f) return std::nullopt;
    const glm::vec3 p = r.origin + r.direction * t - centre;
    const auto [u, v] = ringBasis(n);
    return std::atan2(glm::dot(p, v), glm::dot(p, u));
}

float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
    const glm::vec2 ab = b - a;
    const float t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-6f), 0.0f, 1.0f);
    return glm::length(p - (a + ab * t));
}

glm::mat3 rotationOf(const glm::vec3& d) {
    glm::mat4 m = glm::rotate(glm::mat4(1.0f), glm::radians(d.y), {0, 1, 0});
    m = glm::rotate(m, glm::radians(d.x), {1, 0, 0});
    return glm::mat3(glm::rotate(m, glm::radians(d.z), {0, 0, 1}));
}

glm::vec3 anglesOf(const glm::mat3& m) {
    // R = Ry Rx Rz: R(1,2) = -sin x, R(0,2) / R(2,2) = tan y, R(1,0) / R(1,1) = tan z (glm: m[column][row]).
    const float sx = glm::clamp(-m[2][1], -1.0f, 1.0f);
    float x = std::asin(sx), y, z;
    if (std::abs(sx) < 0.99999f) {
        y = std::atan2(m[2][0], m[2][2]);
        z = std::atan2(m[0][1], m[1][1]);
    } else {  // gimbal lock: y and z turn about the same axis; all of it into y
        y = std::atan2(-m[0][2], m[0][0]);
        z = 0.0f;
    }
    return glm::degrees(glm::vec3(x, y, z));
}

GizmoTarget GizmoTarget::of(const describe::Transform& t) { return {t.position, rotationOf(t.rotationDegrees), t.scale}; }

void GizmoTarget::applyTo(describe::Transform& t) const {
    t.position = position;
    // Angles rewritten only when the rotation changed: a move keeps the file's own angles (200 is not -160).
    if (rotation != rotationOf(t.rotationDegrees)) t.rotationDegrees = anglesOf(rotation);
    t.scale = scale;
}

float Gizmo::handleLength(const GizmoView& view, const glm::vec3& at) {
    // Handles of a fixed on-screen size: the world length that spans ~90 pixels at this depth.
    const glm::vec4 clip = view.viewProjection * glm::vec4(at, 1.0f);
    return 90.0f / view.size.y * 2.0f * clip.w / std::max(std::abs(view.viewProjection[1][1]), 1e-4f);
}

bool Gizmo::manipulate(const GizmoView& view, GizmoMode mode, GizmoSpace space, GizmoTarget& target, const GizmoSnap& snap) {
    const std::optional<glm::vec2> centre = toScreen(view, target.position);
    if (!centre) {
        mHandle = mHovered = -1;
        return false;
    }
    if (mHandle >= 0) mode = mDragMode;  // a drag ends in the mode it began
    const float worldLength = handleLength(view, target.position);
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
    glm::vec3 axes[3];
    for (int a = 0; a < 3; ++a) {
        const bool local = mode == GizmoMode::Scale || space == GizmoSpace::Local;
        axes[a] = local ? glm::normalize(target.rotation[a]) : glm::vec3(a == 0, a == 1, a == 2);
    }
    // Each handle as a screen polyline: an axis segment, or a ring.
    std::vector<glm::vec2> shapes[3];
    for (int a = 0; a < 3; ++a) {
        if (mode == GizmoMode::Rotate) {
            const auto [u, v] = ringBasis(axes[a]);
            for (int i = 0; i <= kRingSegments; ++i) {
                const float t = 2.0f * kPi * static_cast<float>(i) / kRingSegments;
                const auto p = toScreen(view, target.position + (u * std::cos(t) + v * std::sin(t)) * worldLength * kRingRadius);
                if (!p) {
                    shapes[a].clear();
                    break;
                }
                shapes[a].push_back(*p);
            }
        } else if (const auto tip = toScreen(view, target.position + axes[a] * worldLength)) {
            shapes[a] = {*centre, *tip};
        }
    }
    if (mHandle < 0) {
        mHovered = -1;
        float best = kPickPixels;
        for (int a = 0; a < 3; ++a)
            for (std::size_t i = 1; i < shapes[a].size(); ++i) {
                // Rings: every segment; axes: not the part near the centre, which is the uniform-scale square's.
                const glm::vec2 from = mode == GizmoMode::Rotate ? shapes[a][i - 1] : glm::mix(shapes[a][0], shapes[a][1], 0.15f);
                const float d = distanceToSegment(mouse, from, shapes[a][i]);
                if (d < best) best = d, mHovered = a;
            }
        if (mode == GizmoMode::Scale && glm::length(mouse - *centre) < kPickPixels) mHovered = 3;
        if (mHovered >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse) {
            std::optional<float> grab = 0.0f;
            if (mHovered < 3) {
                grab = mode == GizmoMode::Rotate ? ringAngleUnder(view, target.position, axes[mHovered], mouse)
                                                 : axisParameterUnder(view, target.position, axes[mHovered], mouse);
                if (mode == GizmoMode::Scale && grab && std::abs(*grab) < 1e-3f * worldLength) grab.reset();
            }
            if (grab) {
                mHandle = mHovered;
                mDragMode = mode;
                mStart = target;
                mAxis = mHovered < 3 ? axes[mHovered] : glm::vec3(0.0f);
                mGrab = *grab;
                mGrabMouse = mouse;
                mTurned = 0.0f;
            }
        }
    }
    bool changed = false;
    if (mHandle >= 0) {
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            mHandle = -1;
        } else {
            GizmoTarget next = mStart;
            bool valid = true;
            if (mode == GizmoMode::Translate) {
                const auto s = axisParameterUnder(view, mStart.position, mAxis, mouse);
                if ((valid = s.has_value())) next.position = mStart.position + mAxis * snapped(*s - mGrab, snap.distance);
            } else if (mode == GizmoMode::Rotate) {
                const auto angle = ringAngleUnder(view, mStart.position, mAxis, mouse);
                if ((valid = angle.has_value())) {
                    // Accumulated frame to frame, so a drag may turn more than half a turn either way.
                    mTurned += wrapAngle(*angle - mGrab);
                    mGrab = *angle;
                    const float turn = glm::radians(snapped(glm::degrees(mTurned), snap.degrees));
                    next.rotation = glm::mat3(glm::rotate(glm::mat4(1.0f), turn, mAxis)) * mStart.rotation;
                }
            } else {
                float factor;
                if (mHandle == 3) {
                    factor = 1.0f + (mouse.x - mGrabMouse.x - (mouse.y - mGrabMouse.y)) / 100.0f;
                } else {
                    const auto s = axisParameterUnder(view, mStart.position, mAxis, mouse);
                    valid = s.has_value();
                    factor = valid ? *s / mGrab : 1.0f;
                }
                factor = snap.factor > 0.0f ? std::max(snapped(factor, snap.factor), snap.factor) : std::max(factor, 0.01f);
                if (mHandle == 3) next.scale = mStart.scale * factor;
                else next.scale[mHandle] = mStart.scale[mHandle] * factor;
            }
            if (valid) {
                changed = next.position != target.position || next.rotation != target.rotation || next.scale != target.scale;
                target = next;
            }
        }
    }
    // Under every window (panels, the quit prompt, the reload error): issue #38 defect 5, it drew over them all.
    ImDrawList* draw = ImGui::GetBackgroundDrawList();
    const ImU32 colours[3] = {IM_COL32(230, 70, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(80, 130, 240, 255)};
    const ImU32 highlight = IM_COL32(255, 230, 80, 255);
    for (int a = 0; a < 3; ++a) {
        if (shapes[a].size() < 2) continue;
        const bool hot = a == mHandle || (mHandle < 0 && a == mHovered);
        const ImU32 colour = hot ? highlight : colours[a];
        std::vector<ImVec2> points;
        for (const glm::vec2& p : shapes[a]) points.emplace_back(p.x, p.y);
        draw->AddPolyline(points.data(), static_cast<int>(points.size()), colour, ImDrawFlags_None, hot ? 4.0f : 2.5f);
        const ImVec2 tip = points.back();
        if (mode == GizmoMode::Translate) draw->AddCircleFilled(tip, hot ? 6.0f : 4.5f, colour);
        if (mode == GizmoMode::Scale) {
            const float h = hot ? 6.0f : 4.5f;
            draw->AddRectFilled(ImVec2(tip.x - h, tip.y - h), ImVec2(tip.x + h, tip.y + h), colour);
        }
    }
    if (mode == GizmoMode::Scale) {
        const bool hot = mHandle == 3 || (mHandle < 0 && mHovered == 3);
        const float h = hot ? 7.0f : 5.0f;
        draw->AddRectFilled(ImVec2(centre->x - h, centre->y - h), ImVec2(centre->x + h, centre->y + h), hot ? highlight : IM_COL32(235, 235, 235, 230));
    } else {
        draw->AddCircleFilled(ImVec2(centre->x, centre->y), 3.0f, IM_COL32(255, 255, 255, 220));
    }
    return changed;
}

}  // namespace tessera::ui
