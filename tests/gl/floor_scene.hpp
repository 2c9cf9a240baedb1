#pragma once
// The floor scene of the many-lights tests (light_clusters_test.cpp, deferred_test.cpp).
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>

namespace tessera::testing {

// A 60 m floor seen from 1 m above it, lit by `lights` point and spot lights (one in four a spot pointing down)
// of random colour, power, range (0.8 to 4 m) and height, half of them with no distance falloff but the window
// that ends them at their range (so a light missing near its range shows), and a dim sun (unless `sun` is false:
// then point and spot lights only, no 2D shadow map). Returns the scene file's path.
inline std::string writeFloorScene(const std::string& name, int lights, const std::string& pipeline = "tests/data/pipelines/hdr.pipeline.yaml",
                            const std::string& camera = "{position: [0.0, 1.0, 6.0], target: [0.0, 0.0, -20.0], fov: 60, near: 0.1, far: 100}",
                            bool shadows = false, const std::string& material = "tests/data/materials/matte.material.yaml", bool sun = true) {
    std::mt19937 rng(17);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    std::ostringstream s;
    s << "schema: scene/1\npipeline: " << pipeline << "\ncamera: " << camera << "\nambient: [0.02, 0.02, 0.02]\nlights:\n";
    if (sun) s << "  - {name: sun, type: directional, direction: [-0.3, -1.0, -0.2], color: [1.0, 0.9, 0.8], power: 0.05}\n";
    for (int i = 0; i < lights; ++i) {
        const float x = -10.0f + 20.0f * u(rng), z = -45.0f + 50.0f * u(rng), y = 0.1f + 1.2f * u(rng);
        const float range = 0.8f + 3.2f * u(rng);
        const float r = 0.2f + u(rng), g = 0.2f + u(rng), b = 0.2f + u(rng);
        s << "  - {name: l" << i << ", position: [" << x << ", " << y << ", " << z << "], range: " << range << ", color: [" << r << ", " << g << ", "
          << b << "], power: " << 1.0f + 2.0f * u(rng) << (i % 2 ? ", attenuation: [1, 0.2, 0.5]" : ", attenuation: [1, 0, 0]");
        if (i % 4 == 3)
            s << ", type: spot, direction: [" << u(rng) - 0.5f << ", -1, " << u(rng) - 0.5f << "], inner_angle: " << 20.0f + 20.0f * u(rng)
              << ", outer_angle: " << 50.0f + 70.0f * u(rng);
        else
            s << ", type: point";
        if (shadows) s << ", shadow: {size: 64}";
        s << "}\n";
    }
    s << "objects:\n  - {name: floor, mesh: {type: box, size: [60, 0.2, 80]}, material: " << material << ", "
         "transform: {position: [0, -0.1, -20]}}\n";
    const std::filesystem::path path = std::filesystem::temp_directory_path() / ("tessera_" + name + ".scene.yaml");
    std::ofstream(path) << s.str();
    return path.string();
}

}  // namespace tessera::testing
