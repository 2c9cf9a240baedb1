#pragma once
// The view ray through a pixel's centre for a scene camera, as the renderer's projection has it (GL's
// perspective, rows top first as images are read back): what CPU references intersect with their geometry.
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>

namespace tessera::testing {

struct PixelRays {
    glm::dvec3 eye;
    glm::dmat4 inverseViewProjection;
    int width, height;

    PixelRays(const glm::dvec3& position, const glm::dvec3& target, double fovDegrees, int w, int h, double nearPlane = 0.1, double farPlane = 500.0)
        : eye(position),
          inverseViewProjection(glm::inverse(glm::perspective(glm::radians(fovDegrees), double(w) / h, nearPlane, farPlane) *
                                             glm::lookAt(position, target, glm::dvec3(0, 1, 0)))),
          width(w),
          height(h) {}

    [[nodiscard]] glm::dvec3 direction(int x, int y) const {
        const glm::dvec2 ndc((x + 0.5) / width * 2.0 - 1.0, 1.0 - (y + 0.5) / height * 2.0);
        const glm::dvec4 far = inverseViewProjection * glm::dvec4(ndc, 1.0, 1.0);
        return glm::normalize(glm::dvec3(far) / far.w - eye);
    }
    // Where the ray through (x, y) meets the plane dot(n, p) = d; false when it runs parallel or away.
    [[nodiscard]] bool hitPlane(int x, int y, const glm::dvec3& n, double d, glm::dvec3& hit) const {
        const glm::dvec3 dir = direction(x, y);
        const double denominator = glm::dot(n, dir);
        if (std::abs(denominator) < 1e-9) return false;
        const double t = (d - glm::dot(n, eye)) / denominator;
        if (t <= 0.0) return false;
        hit = eye + dir * t;
        return true;
    }
};

}  // namespace tessera::testing
