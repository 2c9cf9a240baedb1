#include "tessera/ui/gizmo.hpp"

#include <imgui.h>

#include <cmath>

namespace tessera::ui {

std::optional<glm::vec2> toScreen(const GizmoView& view, const glm::vec3& world) {
    const glm::vec4 c = view.viewProjection * glm::vec4(world, 1.0f);
    if (c.w <= 1e-5f) return std::nullopt;
    return glm::vec2((c.x / c.w * 0.5f + 0.5f) * view.size.x, (0.5f - c.y / c.w * 0.5f) * view.size.y);
}

std::optional<float> axisParameterUnder(const GizmoView& view, const glm::vec3& origin, const glm::vec3& axis, const glm::vec2& mouse) {
    const glm::mat4 inverse = glm::inverse(view.viewProjection);
    const glm::vec2 ndc(mouse.x / view.size.x * 2.0f - 1.0f, 1.0f - mouse.y / view.size.y * 2.0f);
    glm::vec4 a = inverse * glm::vec4(ndc, -1.0f, 1.0f), b = inverse * glm::vec4(ndc, 1.0f, 1.0f);
    const glm::vec3 rayOrigin = glm::vec3(a) / a.w;
    const glm::vec3 ray = glm::normalize(glm::vec3(b) / b.w - rayOrigin);
    const glm::vec3 u = glm::normalize(axis);
    // Closest points of two lines: origin + s u and rayOrigin + t ray.
    const glm::vec3 w = origin - rayOrigin;
    const float uv = glm::dot(u, ray), uw = glm::dot(u, w), vw = glm::dot(ray, w);
    const float denominator = 1.0f - uv * uv;
    if (denominator < 1e-6f) return std::nullopt;
    return (uv * vw - uw) / denominator;
}

float distanceToSegment(const glm::vec2& p, const glm::vec2& a, const glm::vec2& b) {
    const glm::vec2 ab = b - a;
    const float t = glm::clamp(glm::dot(p - a, ab) / std::max(glm::dot(ab, ab), 1e-6f), 0.0f, 1.0f);
    return glm::length(p - (a + ab * t));
}

bool TranslateGizmo::manipulate(const GizmoView& view, glm::vec3& position, float snap) {
    const std::optional<glm::vec2> centre = toScreen(view, position);
    if (!centre) {
        mAxis = mHovered = -1;
        return false;
    }
    // Arrows a fixed on-screen length: the world length that spans ~90 pixels at this depth.
    const glm::vec4 clip = view.viewProjection * glm::vec4(position, 1.0f);
    const float worldLength = 90.0f / view.size.y * 2.0f * clip.w / std::max(std::abs(view.viewProjection[1][1]), 1e-4f);
    const ImGuiIO& io = ImGui::GetIO();
    const glm::vec2 mouse(io.MousePos.x, io.MousePos.y);
    const glm::vec3 axes[3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
    const ImU32 colours[3] = {IM_COL32(230, 70, 70, 255), IM_COL32(90, 210, 90, 255), IM_COL32(80, 130, 240, 255)};
    glm::vec2 tips[3];
    bool visible[3] = {false, false, false};
    for (int a = 0; a < 3; ++a)
        if (const auto tip = toScreen(view, position + axes[a] * worldLength)) {
            tips[a] = *tip;
            visible[a] = true;
        }
    if (mAxis < 0) {
        mHovered = -1;
        float best = 8.0f;  // pixels
        for (int a = 0; a < 3; ++a)
            if (visible[a]) {
                const float d = distanceToSegment(mouse, *centre, tips[a]);
                if (d < best) best = d, mHovered = a;
            }
        if (mHovered >= 0 && ImGui::IsMouseClicked(ImGuiMouseButton_Left) && !io.WantCaptureMouse) {
            if (const auto s = axisParameterUnder(view, position, axes[mHovered], mouse)) {
                mAxis = mHovered;
                mStart = position;
                mGrab = *s;
            }
        }
    }
    bool moved = false;
    if (mAxis >= 0) {
        if (!ImGui::IsMouseDown(ImGuiMouseButton_Left)) {
            mAxis = -1;
        } else if (const auto s = axisParameterUnder(view, mStart, axes[mAxis], mouse)) {
            float delta = *s - mGrab;
            if (snap > 0.0f) delta = std::round(delta / snap) * snap;
            const glm::vec3 next = mStart + axes[mAxis] * delta;
            moved = next != position;
            position = next;
        }
    }
    ImDrawList* draw = ImGui::GetForegroundDrawList();
    for (int a = 0; a < 3; ++a) {
        if (!visible[a]) continue;
        const bool hot = a == mAxis || (mAxis < 0 && a == mHovered);
        const ImU32 colour = hot ? IM_COL32(255, 230, 80, 255) : colours[a];
        draw->AddLine(ImVec2(centre->x, centre->y), ImVec2(tips[a].x, tips[a].y), colour, hot ? 4.0f : 2.5f);
        draw->AddCircleFilled(ImVec2(tips[a].x, tips[a].y), hot ? 6.0f : 4.5f, colour);
    }
    draw->AddCircleFilled(ImVec2(centre->x, centre->y), 3.0f, IM_COL32(255, 255, 255, 220));
    return moved;
}

}  // namespace tessera::ui
