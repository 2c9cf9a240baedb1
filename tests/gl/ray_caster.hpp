#pragma once
// An independent answer for lighting and shadow tests: a CPU ray caster over a scene's boxes (each a box mesh
// under its object's transform; planes are thin boxes) that shades every pixel with the documented light
// formulas (shaders/include/tessera/lights.glsl, the matte case of brdf.glsl) and exact visibility: a light is
// seen from a point when the segment between them hits no box. It shares no code with the renderer.
#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "material_reference.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::testing {

struct RayHit {
    double t = 0.0;
    glm::dvec3 position{0.0};
    glm::dvec3 normal{0.0};
    int surface = -1;  // box index * 6 + face: pixels on different faces never count as one region
};

class RayCaster {
public:
    // Every object of the scene must be a box (asserted by the caller through `ok()`).
    explicit RayCaster(const describe::SceneDesc& scene) {
        for (const describe::Object& o : scene.objects) {
            if (o.mesh.kind != describe::MeshKind::Box) {
                mOk = false;
                continue;
            }
            Box b;
            b.toWorld = glm::dmat4(o.transform.matrix());
            b.toLocal = glm::inverse(b.toWorld);
            b.normalToWorld = glm::transpose(glm::dmat3(b.toLocal));
            b.half = glm::dvec3(o.mesh.boxSize) * 0.5;
            mBoxes.push_back(b);
        }
    }
    [[nodiscard]] bool ok() const { return mOk; }

    // Nearest hit with t in (tMin, tMax) along origin + t * direction.
    [[nodiscard]] std::optional<RayHit> cast(glm::dvec3 origin, glm::dvec3 direction, double tMin = 1e-9,
                                             double tMax = std::numeric_limits<double>::max()) const {
        std::optional<RayHit> best;
        for (std::size_t i = 0; i < mBoxes.size(); ++i) {
            const Box& b = mBoxes[i];
            const glm::dvec3 o = glm::dvec3(b.toLocal * glm::dvec4(origin, 1.0));
            const glm::dvec3 d = glm::dvec3(b.toLocal * glm::dvec4(direction, 0.0));
            double enter = -std::numeric_limits<double>::max(), leave = std::numeric_limits<double>::max();
            int enterAxis = 0;
            double enterSign = 1.0;
            bool miss = false;
            for (int a = 0; a < 3 && !miss; ++a) {
                if (std::abs(d[a]) < 1e-300) {
                    miss = std::abs(o[a]) > b.half[a];
                    continue;
                }
                double t0 = (-b.half[a] - o[a]) / d[a], t1 = (b.half[a] - o[a]) / d[a];
                double sign = -1.0;  // entering through the -a face
                if (t0 > t1) {
                    std::swap(t0, t1);
                    sign = 1.0;
                }
                if (t0 > enter) {
                    enter = t0;
                    enterAxis = a;
                    enterSign = sign;
                }
                leave = std::min(leave, t1);
            }
            // Only entering hits: every ray of these tests starts outside the boxes (or on a face, leaving it).
            if (miss || enter > leave || enter <= tMin || enter >= tMax) continue;
            if (best && enter >= best->t) continue;
            glm::dvec3 localNormal(0.0);
            localNormal[enterAxis] = enterSign;
            RayHit hit;
            hit.t = enter;
            hit.position = origin + direction * enter;
            hit.normal = glm::normalize(b.normalToWorld * localNormal);
            hit.surface = static_cast<int>(i) * 6 + enterAxis * 2 + (enterSign > 0.0 ? 1 : 0);
            best = hit;
        }
        return best;
    }

    // True when nothing lies between `p` and the light (p is on a surface facing it).
    [[nodiscard]] bool sees(const describe::Light& light, glm::dvec3 p) const {
        if (light.type == describe::LightType::Directional) return !cast(p, -glm::dvec3(light.direction), 1e-7);
        const glm::dvec3 toLight = glm::dvec3(light.position) - p;
        const double distance = glm::length(toLight);
        return !cast(p, toLight / distance, 1e-7, distance);
    }

    // Unshadowed radiance of `light` at p and the unit direction to it (lights.glsl).
    [[nodiscard]] static glm::dvec3 incoming(const describe::Light& light, glm::dvec3 p, glm::dvec3& toLight) {
        const glm::dvec3 radiance = glm::dvec3(light.color) * double(light.power);
        if (light.type == describe::LightType::Directional) {
            toLight = -glm::normalize(glm::dvec3(light.direction));
            return radiance;
        }
        const glm::dvec3 v = glm::dvec3(light.position) - p;
        const double d = glm::length(v);
        toLight = v / d;
        double falloff = pointFalloff(glm::dvec3(light.attenuation), light.range, d);
        if (light.type == describe::LightType::Spot) {
            const double cosAngle = glm::dot(-toLight, glm::normalize(glm::dvec3(light.direction)));
            const double inner = std::cos(glm::radians(double(light.innerAngleDegrees) * 0.5));
            const double outer = std::cos(glm::radians(double(light.outerAngleDegrees) * 0.5));
            const double x = std::clamp((cosAngle - outer) / (inner - outer), 0.0, 1.0);
            falloff *= x * x * (3.0 - 2.0 * x);
        }
        return radiance * falloff;
    }

private:
    struct Box {
        glm::dmat4 toWorld{1.0}, toLocal{1.0};
        glm::dmat3 normalToWorld{1.0};
        glm::dvec3 half{0.5};
    };
    std::vector<Box> mBoxes;
    bool mOk = true;
};

// One pixel of the CPU answer.
struct ReferencePixel {
    glm::dvec3 color{0.0};
    int surface = -1;      // -1: background
    unsigned visible = 0;   // bit per light: the light reaches the point (faces it, in range) and nothing blocks it
    unsigned shadowed = 0;  // bit per light: the light would reach the point but something blocks it
};

// The camera ray through the centre of pixel (x, y) (top row first), the way rasterisation samples.
inline void pixelRay(const glm::dmat4& inverseViewProjection, double x, double y, int width, int height, glm::dvec3& origin,
                     glm::dvec3& direction) {
    const double nx = 2.0 * x / width - 1.0, ny = 1.0 - 2.0 * y / height;
    const glm::dvec4 a = inverseViewProjection * glm::dvec4(nx, ny, -1.0, 1.0);
    const glm::dvec4 b = inverseViewProjection * glm::dvec4(nx, ny, 1.0, 1.0);
    origin = glm::dvec3(a) / a.w;
    direction = glm::normalize(glm::dvec3(b) / b.w - origin);
}

// Shades every pixel of a matte scene (material_reference.hpp's Lambert case: `albedo`, no specular).
inline std::vector<ReferencePixel> referenceImage(const RayCaster& caster, const describe::SceneDesc& scene, int width, int height,
                                                  glm::dvec3 albedo) {
    const describe::Camera& c = scene.camera;
    const glm::dmat4 vp = glm::dmat4(c.projection(float(width) / float(height))) * glm::dmat4(c.view());
    const glm::dmat4 inverse = glm::inverse(vp);
    std::vector<ReferencePixel> out(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
    for (int y = 0; y < height; ++y)
        for (int x = 0; x < width; ++x) {
            glm::dvec3 origin, direction;
            pixelRay(inverse, x + 0.5, y + 0.5, width, height, origin, direction);
            ReferencePixel& px = out[static_cast<std::size_t>(y * width + x)];
            const auto hit = caster.cast(origin, direction);
            if (!hit) continue;
            px.surface = hit->surface;
            px.color = glm::dvec3(scene.ambient) * albedo;
            for (std::size_t i = 0; i < scene.lights.size(); ++i) {
                const describe::Light& light = scene.lights[i];
                glm::dvec3 L;
                const glm::dvec3 radiance = RayCaster::incoming(light, hit->position, L);
                const double NdotL = glm::dot(hit->normal, L);
                if (NdotL <= 0.0 || glm::dot(radiance, radiance) <= 0.0) continue;
                const glm::dvec3 added = radiance * albedo * NdotL;
                if (!caster.sees(light, hit->position)) {
                    px.shadowed |= 1u << i;
                    continue;
                }
                px.visible |= 1u << i;
                px.color += added;
            }
        }
    return out;
}

}  // namespace tessera::testing
