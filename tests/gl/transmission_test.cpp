// KHR_materials_transmission and KHR_materials_volume in their hard case: a slab of glass (ior 1.5) turned 45 degrees
// in front of a fine checkerboard, against a CPU ray trace. Each slab pixel's ray is refracted into the slab (Snell),
// crosses its thickness and leaves parallel to itself; where it meets the board is where its light comes from, so the
// engine's pixel must be the board's radiance there (read from the engine's render of the board alone, at the screen
// point the traced ray reaches) times what the surface's Fresnel lets through, times Beer-Lambert over the path inside.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "tessera/asset/image_data.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kW = 240, kH = 180;
constexpr double kFov = 30.0, kIor = 1.5, kTilt = 45.0, kBoard = -0.6;  // the board's front face: z = kBoard + 0.005
const glm::dvec3 kEye(0.0, 0.0, 3.0);

struct Case {
    double thickness, roughness;
    glm::dvec3 attenuationColor{1.0};
    double attenuationDistance = 0.0;
    double dispersion = 0.0;  // KHR_materials_dispersion: red and blue refract at ior -/+ (ior - 1) 0.025 dispersion
};

std::string writeScene(const fs::path& folder, const Case& c) {
    fs::create_directories(folder);
    // A board of 10 cm cells (9 pixels on screen; the box's texture coordinates are in metres: the 32-texel cells of the
    // 320-texel texture repeat every metre), unlit, two colours.
    asset::ImageData checker = asset::ImageData::allocate(320, 320, 3, asset::PixelType::U8);
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x)
            for (int k = 0; k < 3; ++k) checker.setSample(x, y, k, ((x / 32 + y / 32) % 2) ? 0.9f : (k == 0 ? 0.3f : 0.15f));
    EXPECT_TRUE(asset::writePng((folder / "checker.png").string(), checker));
    std::ofstream(folder / "board.material.yaml") << "schema: material/1\neffect: data/effects/pbr.effect.yaml\naxes: {UNLIT: true}\n"
                                                     "parameters: {useBaseColorTexture: true, baseColorTexture: '" << (folder / "checker.png").string() << "'}\n";
    std::ofstream(folder / "glass.material.yaml")
        << "schema: material/1\neffect: data/effects/pbr.effect.yaml\naxes: {TRANSMISSION: true}\nparameters:\n"
        << "  baseColorFactor: [1, 1, 1, 1]\n  metallicFactor: 0.0\n  roughnessFactor: " << c.roughness << "\n  transmissionFactor: 1.0\n"
        << "  ior: " << kIor << "\n  thicknessFactor: " << c.thickness << "\n  attenuationDistance: " << c.attenuationDistance << "\n"
        << "  attenuationColor: [" << c.attenuationColor.x << ", " << c.attenuationColor.y << ", " << c.attenuationColor.z << "]\n"
        << "  dispersion: " << c.dispersion << "\n";
    const double tilt = glm::radians(kTilt);
    const glm::dvec3 n(std::sin(tilt), 0.0, std::cos(tilt));
    const glm::dvec3 centre = -n * (std::max(c.thickness, 0.01) * 0.5);  // the front face through the origin
    const fs::path scene = folder / "slab.scene.yaml";
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr_transmission.pipeline.yaml\n"
                         << "camera: {position: [0, 0, 3], target: [0, 0, 0], fov: " << kFov << ", near: 0.1, far: 50}\n"
                         << "ambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\nlights: []\nobjects:\n"
                         << "  - name: board\n    mesh: {type: box, size: [2.0, 2.0, 0.01]}\n    material: '" << (folder / "board.material.yaml").string() << "'\n"
                         << "    transform: {position: [0, 0, " << kBoard << "]}\n"
                         << "  - name: slab\n    mesh: {type: box, size: [1.6, 1.2, " << std::max(c.thickness, 0.01) << "]}\n    material: '" << (folder / "glass.material.yaml").string() << "'\n"
                         << "    queue: transparent\n    transform: {position: [" << centre.x << ", 0, " << centre.z << "], rotation: [0, " << kTilt << ", 0]}\n";
    return scene.string();
}

class Transmission : public GlTest {};

TEST_F(Transmission, SlabRefractsAndAttenuatesAsARayTraceSays) {
    const glm::dmat4 viewProjection = glm::perspective(glm::radians(kFov), double(kW) / kH, 0.1, 50.0) * glm::lookAt(kEye, glm::dvec3(0), {0, 1, 0});
    const glm::dmat4 inverse = glm::inverse(viewProjection);
    const double tilt = glm::radians(kTilt);
    const glm::dvec3 n(std::sin(tilt), 0.0, std::cos(tilt)), across(std::cos(tilt), 0.0, -std::sin(tilt));
    const double f0 = std::pow((kIor - 1.0) / (kIor + 1.0), 2.0);
    const Case cases[] = {{0.25, 0.0}, {0.0, 0.0}, {0.25, 0.0, {0.4, 0.7, 0.9}, 0.25}, {0.25, 0.5}, {0.25, 0.0, {0.4, 0.7, 0.9}, 0.25, 10.0}};
    std::vector<double> sharpBoard;  // the roughness 0 case's slab pixels, for the blur check
    std::vector<float> withoutDispersion;  // the attenuated case's image, for the dispersion check
    for (const Case& c : cases) {
        const std::string scene = writeScene(fs::path(::testing::TempDir()) / "tessera_transmission", c);
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene, logger());
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        render::Renderer& r = **renderer;
        int w = 0, h = 0;
        r.scene().setHidden(1, true);  // the board alone: the radiance the slab refracts
        r.render({kW, kH, 0.0f});
        const std::vector<float> board = r.frame().readTargetFloat("hdr", w, h);
        r.scene().setHidden(1, false);
        r.render({kW, kH, 0.0f});
        const std::vector<float> image = r.frame().readTargetFloat("hdr", w, h);
        ASSERT_EQ(w, kW);
        {
            asset::ImageData picture = asset::ImageData::allocate(kW * 2, kH, 3, asset::PixelType::U8);  // board alone | with the slab
            for (int y = 0; y < kH; ++y)
                for (int x = 0; x < kW; ++x)
                    for (int k = 0; k < 3; ++k) {
                        picture.setSample(x, y, k, std::pow(board[std::size_t((y * kW + x) * 4 + k)], 1.0f / 2.2f));
                        picture.setSample(kW + x, y, k, std::pow(image[std::size_t((y * kW + x) * 4 + k)], 1.0f / 2.2f));
                    }
            char name[96];
            std::snprintf(name, sizeof name, "transmission_t%.2f_r%.1f_a%.1f_d%.0f", c.thickness, c.roughness, c.attenuationDistance, c.dispersion);
            writeArtifact(picture, name);
        }
        // The board's red channel around a screen point (rows top first): the range over the 5 x 5 pixels about it. The
        // engine, as the Khronos viewer and Filament do, reads the opaque scene where the exit point projects, that is
        // along the ray from the eye through it instead of along the exit ray: 1.6 pixels from the traced point here
        // (a 6 cm shift seen from 2.8 m, 0.8 m in front of the board). Compared where the board is one value that far.
        const int reach = 2;
        auto boardRange = [&](const glm::dvec3& world, int channel = 0) {
            const glm::dvec4 clip = viewProjection * glm::dvec4(world, 1.0);
            const double px = (clip.x / clip.w * 0.5 + 0.5) * kW - 0.5, py = (0.5 - clip.y / clip.w * 0.5) * kH - 0.5;
            std::pair<double, double> range{1e9, -1e9};
            for (int dy = -reach; dy <= reach; ++dy)
                for (int dx = -reach; dx <= reach; ++dx) {
                    const int x = std::clamp(int(std::lround(px)) + dx, 0, kW - 1), y = std::clamp(int(std::lround(py)) + dy, 0, kH - 1);
                    const double v = board[std::size_t((y * kW + x) * 4 + channel)];
                    range = {std::min(range.first, v), std::max(range.second, v)};
                }
            return range;
        };
        int compared = 0, refractionShows = 0;
        double errorDispersed = 0.0, errorUndispersed = 0.0;  // the dispersion case: summed over the slab's pixels
        // The board's value at the screen point a world point projects to (nearest pixel).
        auto boardAt = [&](const glm::dvec3& world, int channel) {
            const glm::dvec4 clip = viewProjection * glm::dvec4(world, 1.0);
            const int px = std::clamp(int(std::lround((clip.x / clip.w * 0.5 + 0.5) * kW - 0.5)), 0, kW - 1);
            const int py = std::clamp(int(std::lround((0.5 - clip.y / clip.w * 0.5) * kH - 0.5)), 0, kH - 1);
            return double(board[std::size_t((py * kW + px) * 4 + channel)]);
        };
        double sum = 0.0, sumSquares = 0.0, wantSum = 0.0;
        std::vector<double> slabPixels;
        for (int y = 0; y < kH; ++y)
            for (int x = 0; x < kW; ++x) {
                const glm::dvec2 ndc((x + 0.5) / kW * 2.0 - 1.0, 1.0 - (y + 0.5) / kH * 2.0);
                const glm::dvec4 far = inverse * glm::dvec4(ndc, 1.0, 1.0);
                const glm::dvec3 d = glm::normalize(glm::dvec3(far) / far.w - kEye);
                const glm::dvec3 P = kEye + d * (glm::dot(n, -kEye) / glm::dot(n, d));
                if (std::abs(glm::dot(P, across)) > 0.65 || std::abs(P.y) > 0.5) continue;  // inside the slab's face, off its edges
                const double NoV = glm::dot(n, -d);
                const double fresnel = f0 + (1.0 - f0) * std::pow(1.0 - NoV, 5.0);
                // Where the ray of a channel at `ior` meets the board, and what the volume lets through on its way.
                glm::dvec3 exit(0.0);
                auto trace = [&](double ior, int channel, double& through) {
                    const glm::dvec3 refracted = glm::refract(d, n, 1.0 / ior);
                    const double path = c.thickness / glm::dot(-n, refracted);
                    exit = P + refracted * path;
                    through = 1.0 - fresnel;
                    if (c.attenuationDistance > 0.0) through *= std::pow(c.attenuationColor[channel], path / c.attenuationDistance);
                    return exit + d * ((kBoard + 0.005 - exit.z) / d.z);  // it leaves parallel to the ray
                };
                double through = 0.0;
                const glm::dvec3 onBoard = trace(kIor, 0, through);
                const double got = image[std::size_t((y * kW + x) * 4)];
                slabPixels.push_back(got);
                sum += got, sumSquares += got * got;
                if (c.roughness > 0.0) continue;
                if (c.dispersion > 0.0) {
                    // Red at ior - spread, blue at ior + spread: each channel its own traced ray.
                    const double spread = (kIor - 1.0) * 0.025 * c.dispersion;
                    {
                        // Every slab pixel, cell edges included: the board's red and blue where the engine's approximation of
                        // their own rays reads it (the exit point's projection), against where the green ray's would.
                        double throughRed = 0.0, throughBlue = 0.0, unused = 0.0;
                        trace(kIor - spread, 0, throughRed);
                        const glm::dvec3 red = exit;
                        trace(kIor + spread, 2, throughBlue);
                        const glm::dvec3 blue = exit;
                        trace(kIor, 0, unused);
                        const glm::dvec3 green = exit;
                        const double gotBlue = image[std::size_t((y * kW + x) * 4 + 2)];
                        errorDispersed += std::abs(got - boardAt(red, 0) * throughRed) + std::abs(gotBlue - boardAt(blue, 2) * throughBlue);
                        errorUndispersed += std::abs(got - boardAt(green, 0) * throughRed) + std::abs(gotBlue - boardAt(green, 2) * throughBlue);
                    }
                    // Compared where the board is one value about both the traced point and (the engine's approximation, above)
                    // the exit point's projection.
                    double throughRed = 0.0, throughBlue = 0.0;
                    const auto [rLow, rHigh] = boardRange(trace(kIor - spread, 0, throughRed), 0);
                    const auto [reLow, reHigh] = boardRange(exit, 0);
                    const auto [bLow, bHigh] = boardRange(trace(kIor + spread, 2, throughBlue), 2);
                    const auto [beLow, beHigh] = boardRange(exit, 2);
                    if (rHigh - rLow > 0.01 || bHigh - bLow > 0.01 || reHigh - reLow > 0.01 || beHigh - beLow > 0.01) continue;
                    if (std::abs(reLow - rLow) > 0.01 || std::abs(beLow - bLow) > 0.01) continue;
                    const double gotBlue = image[std::size_t((y * kW + x) * 4 + 2)];
                    EXPECT_NEAR(got, rLow * throughRed, 0.01 * rLow * throughRed + 2e-3) << "red of pixel " << x << "," << y << " with dispersion";
                    EXPECT_NEAR(gotBlue, bLow * throughBlue, 0.01 * bLow * throughBlue + 2e-3) << "blue of pixel " << x << "," << y << " with dispersion";
                    ++compared;
                    continue;
                }
                const auto [low, high] = boardRange(onBoard);
                if (high - low > 0.01) continue;  // a cell edge near the point: the traced ray's light is not one value
                const double want = low * through;
                wantSum += want;
                ++compared;
                EXPECT_NEAR(got, want, 0.01 * want + 2e-3) << "pixel " << x << "," << y << " thickness " << c.thickness << ": the traced ray meets the board at ("
                                                            << onBoard.x << ", " << onBoard.y << ")";
                // Would the pixel show it if the engine did not refract (the board straight behind the surface)?
                const glm::dvec3 straight = P + d * ((kBoard + 0.005 - P.z) / d.z);
                const auto [sLow, sHigh] = boardRange(straight);
                if (sHigh - sLow <= 0.01 && std::abs(sLow - low) > 0.1) ++refractionShows;
            }
        const double mean = sum / double(slabPixels.size()), variance = sumSquares / double(slabPixels.size()) - mean * mean;
        std::printf("transmission thickness %.2f roughness %.1f attenuation %.1f dispersion %.0f: %zu slab pixels (mean %.4f, sd %.4f), %d compared, "
                    "%d that an unrefracted ray would get wrong\n",
                    c.thickness, c.roughness, c.attenuationDistance, c.dispersion, slabPixels.size(), mean, std::sqrt(variance), compared, refractionShows);
        if (c.roughness > 0.0) {
            // Rough glass blurs the board (the mip chain by roughness): the same light on average, far less contrast. At
            // roughness 0.5 the level read is 10 r - 10 + log2(240) = 2.9: about 7.5 pixels across, near a 9-pixel cell, which
            // leaves the checker about a third of its contrast.
            double sharpMean = 0.0, sharpVariance = 0.0;
            for (double v : sharpBoard) sharpMean += v;
            sharpMean /= double(sharpBoard.size());
            for (double v : sharpBoard) sharpVariance += (v - sharpMean) * (v - sharpMean);
            sharpVariance /= double(sharpBoard.size());
            EXPECT_NEAR(mean, sharpMean, 0.03 * sharpMean);
            EXPECT_LT(std::sqrt(variance), 0.35 * std::sqrt(sharpVariance));
            continue;
        }
        if (c.thickness > 0.0 && c.attenuationDistance == 0.0) sharpBoard = slabPixels;
        if (c.dispersion > 0.0) {
            // Red and blue leave 2 cm apart on the board (about 2 pixels): near the cells' edges the channels see other
            // cells than without dispersion (the case before this one, the same but for it).
            int apart = 0;
            for (std::size_t i = 0; i < image.size(); i += 4)
                apart += std::abs(image[i] - withoutDispersion[i]) > 0.05 || std::abs(image[i + 2] - withoutDispersion[i + 2]) > 0.05;
            std::printf("dispersion: %d pixels differ from the same glass without it; mean error of red and blue against their own rays' exit points %.4f, "
                        "against the green ray's %.4f\n",
                        apart, errorDispersed / double(slabPixels.size()), errorUndispersed / double(slabPixels.size()));
            EXPECT_GT(compared, 250);  // both channels' traced points and exit points inside one cell each
            // Over every slab pixel (cell edges included), red and blue follow their own rays far better than the green one's.
            // (Where the traced light is one value, above, each channel matches the true ray trace within 1%.)
            EXPECT_LT(errorDispersed, 0.5 * errorUndispersed);
            EXPECT_GT(apart, 200) << "dispersion must be able to fail";
            continue;
        }
        if (c.attenuationDistance > 0.0) withoutDispersion = image;
        EXPECT_GT(compared, 1000) << "thickness " << c.thickness;  // pixels whose traced light is one board value
        // With thickness the ray moves by a few pixels on the board: many compared pixels would differ without it.
        if (c.thickness > 0.0) {
            EXPECT_GT(refractionShows, compared / 10) << "the case must be able to fail";
        } else {
            EXPECT_EQ(refractionShows, 0);
        }
    }
}

// A pipeline without a colour copy pass cannot show what is behind glass: said when the scene loads.
TEST_F(Transmission, APipelineWithoutAColourCopyIsWarnedAbout) {
    const std::string scene = writeScene(fs::path(::testing::TempDir()) / "tessera_transmission_nocopy", {0.0, 0.0});
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scene, logger(), "tests/data/pipelines/hdr.pipeline.yaml");
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    EXPECT_TRUE(renderer.diagnostics().contains("hdr.pipeline.yaml: warning: the scene has transmissive materials")) << renderer.diagnostics().str();
    auto with = render::Renderer::create(*lib, state(), scene, logger());
    ASSERT_TRUE(with);
    EXPECT_FALSE(with.diagnostics().contains("transmissive")) << with.diagnostics().str();
}

}  // namespace
}  // namespace tessera::testing
