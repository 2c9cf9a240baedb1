#pragma once
// The generated unlit panel of data/models/animation_pointer.gltf and morph_uv_color.gltf (a 2 m quad at z = 0
// over a 4 x 1 texture of grey levels 0, 255, 128, 64, sampled nearest), seen head-on from 4 m with a 45 degree
// field of view: its scene, and its middle row of pixels against the texel each pixel's ray meets, computed here.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <gtest/gtest.h>

namespace tessera::testing {

inline constexpr int kPanelWidth = 160, kPanelHeight = 90;

inline double srgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

// A scene placing `model` in front of the camera, no lights, black surroundings; returns its path.
inline std::string greyPanelScene(const std::string& folderName, const std::string& model) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / folderName;
    std::filesystem::create_directories(folder);
    const std::string scene = (folder / "panel.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                         << "camera: {position: [0, 0, 4], target: [0, 0, 0], fov: 45, near: 0.1, far: 100}\n"
                         << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\n"
                         << "objects:\n  - name: asset\n    model: " << model << "\n";
    return scene;
}

struct PanelRow {
    int checked = 0;     // pixels compared (the panel's edges and texel borders left out)
    double worst = 0.0;  // largest difference of a channel
};

// The middle row of an RGBA float image of the panel: each pixel against colour[c] x the sRGB-decoded texel at u
// shifted by `uOffset` (texture units).
inline PanelRow checkGreyPanelRow(const std::vector<float>& pixels, double uOffset, const double colour[3]) {
    const double tanHalf = std::tan(glm::radians(45.0) * 0.5), aspect = static_cast<double>(kPanelWidth) / kPanelHeight;
    const int levels[4] = {0, 255, 128, 64};
    const int y = kPanelHeight / 2;
    PanelRow row;
    for (int x = 0; x < kPanelWidth; ++x) {
        const double ndc = 2.0 * (x + 0.5) / kPanelWidth - 1.0;
        const double px = 4.0 * ndc * tanHalf * aspect;
        const double u = (px + 1.0) / 2.0 + uOffset;
        const double cell = (u - std::floor(u)) * 4.0;
        const double pixelInCells = (4.0 * tanHalf * aspect * 2.0 / kPanelWidth) * 2.0;  // one pixel (metres) in texels (2 m: 4)
        if (std::abs(px) > 1.0 - 0.05 || std::abs(cell - std::round(cell)) < 1.5 * pixelInCells) continue;  // edges and texel borders
        const double texel = srgbToLinear(levels[static_cast<int>(cell) % 4] / 255.0);
        const float* p = &pixels[(static_cast<std::size_t>(y) * kPanelWidth + static_cast<std::size_t>(x)) * 4];
        for (int c = 0; c < 3; ++c) row.worst = std::max(row.worst, std::abs(p[c] - colour[c] * texel));
        ++row.checked;
    }
    return row;
}

}  // namespace tessera::testing
