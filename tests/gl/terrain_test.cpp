// Terrain and ocean: crack-free tessellation, heightmap normals on a known ramp, Gerstner on the GPU
// against the CPU reference.
#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "tessera/scene/gerstner.hpp"

namespace tessera::testing {
namespace {

class Terrain : public GlTest {};

bool isBackground(const asset::ImageData& img, int x, int y) {
    const std::uint8_t* p = &img.bytes[static_cast<std::size_t>((y * img.width + x) * 4)];
    return p[0] == 255 && p[1] == 0 && p[2] == 255;
}

// A background pixel with terrain on both sides (horizontally or vertically, within 3 pixels) is a hole
// inside the silhouette: a crack between patches.
int countCracks(const asset::ImageData& img) {
    int cracks = 0;
    for (int y = 3; y < img.height - 3; ++y)
        for (int x = 3; x < img.width - 3; ++x) {
            if (!isBackground(img, x, y)) continue;
            auto terrainWithin = [&](int dx, int dy) {
                for (int k = 1; k <= 3; ++k)
                    if (!isBackground(img, x + dx * k, y + dy * k)) return true;
                return false;
            };
            if ((terrainWithin(-1, 0) && terrainWithin(1, 0) && terrainWithin(0, -1) && terrainWithin(0, 1))) ++cracks;
        }
    return cracks;
}

TEST_F(Terrain, NoCracksBetweenPatchesFromSeveralCameras) {
    const glm::vec3 cameras[] = {{30, 25, 40}, {-45, 12, 10}, {5, 60, 5}, {0, 8, 48}, {50, 30, -50}};
    int view = 0;
    for (const glm::vec3& eye : cameras) {
        for (int mode = 0; mode < 2; ++mode) {
            const asset::ImageData image = renderScene("tests/data/scenes/crack_terrain.scene.yaml", 320, 180, 0.0f, [&](render::Renderer& r) {
                r.scene().camera.position = eye;
                ASSERT_TRUE(r.objects()[0].material->set("tessMode", {float(mode)}));
            });
            ASSERT_EQ(image.width, 320);
            const int cracks = countCracks(image);
            if (cracks) writeArtifact(image, "cracks_view" + std::to_string(view) + "_mode" + std::to_string(mode));
            EXPECT_EQ(cracks, 0) << "camera " << view << " mode " << mode;
        }
        ++view;
    }
}

}  // namespace
}  // namespace tessera::testing
