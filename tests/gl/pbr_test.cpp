// The PBR material (data/effects/pbr.effect.yaml) against answers computed on the CPU another way: the DFG
// table against quadrature, the BRDF per pixel against the glTF formulas, and a white furnace (a white sphere
// in a uniform white environment must reflect exactly what arrives, at every roughness, metal or not).
#include <cmath>
#include <functional>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "pbr_reference.hpp"

namespace tessera::testing {
namespace {

class Pbr : public GlTest {
protected:
    // A white furnace of a layer's material: `scene`'s sphere with each set of (parameter, value) of `cases` in turn,
    // every pixel of it within 1% of the radiance 1 that arrives. One library for all the renders.
    void expectFurnaceHolds(const std::string& scene, const std::vector<std::vector<std::pair<std::string, float>>>& cases);
};

// Pixels of the unit sphere at the origin seen from (0, 0, 3) with a 45 degree field of view: the view ray's
// hit point and N.V, for pixels whose centre ray hits it with N.V >= minNoV (the silhouette's partly covered
// pixels are left out).
struct SpherePixel {
    int index;
    double NoV;
};
std::vector<SpherePixel> spherePixels(int w, int h, double minNoV) {
    const glm::dmat4 inverse = glm::inverse(glm::perspective(glm::radians(45.0), double(w) / h, 0.1, 500.0) *
                                            glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0), glm::dvec3(0, 1, 0)));
    std::vector<SpherePixel> out;
    const glm::dvec3 eye(0, 0, 3);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec2 ndc((x + 0.5) / w * 2.0 - 1.0, 1.0 - (y + 0.5) / h * 2.0);
            const glm::dvec4 far = inverse * glm::dvec4(ndc, 1.0, 1.0);
            const glm::dvec3 dir = glm::normalize(glm::dvec3(far) / far.w - eye);
            const double b = glm::dot(eye, dir), c = glm::dot(eye, eye) - 1.0, disc = b * b - c;
            if (disc <= 0.0) continue;
            const glm::dvec3 P = eye + dir * (-b - std::sqrt(disc));
            const double NoV = glm::dot(glm::normalize(P), -dir);
            if (NoV >= minNoV) out.push_back({y * w + x, NoV});
        }
    return out;
}

// The smallest and largest channel over the sphere's pixels of an RGBA float image.
std::pair<double, double> sphereRange(const std::vector<float>& pixels, const std::vector<SpherePixel>& sphere) {
    double lowest = 1e9, highest = -1e9;
    for (const SpherePixel& p : sphere)
        for (int ch = 0; ch < 3; ++ch) {
            lowest = std::min(lowest, double(pixels[std::size_t(p.index * 4 + ch)]));
            highest = std::max(highest, double(pixels[std::size_t(p.index * 4 + ch)]));
        }
    return {lowest, highest};
}

TEST_F(Pbr, DfgTableMatchesQuadrature) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "tests/data/scenes/pbr_furnace.scene.yaml", logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    const gl::Texture& table = (*renderer)->scene().environment().dfgLut();
    ASSERT_TRUE(table);
    const int n = render::kDfgLutSize;
    std::vector<float> texels(static_cast<std::size_t>(n * n * 2));
    table.read(GL_RG, GL_FLOAT, texels.size() * sizeof(float), texels.data());
    // The reference itself, where the integral has a closed form: at alpha = 1 the distribution is 1 / pi, and
    // at N.V = 1 the albedo is the integral of G2 / 4 = 2c / (1 + c) / 4 over the hemisphere: 1 - ln 2.
    const glm::dvec2 closed = pbr::dfgQuadrature(1.0, 1.0);
    EXPECT_NEAR(closed.x + closed.y, 1.0 - std::log(2.0), 1e-3);
    double worst = 0.0;
    for (int row : {15, 31, 47, 63})        // perceptual roughness (row + 0.5) / 64: 0.24 .. 1.0
        for (int column : {3, 12, 31, 60}) {  // N.V: 0.05 .. 0.95, grazing included
            const double NoV = (column + 0.5) / n, roughness = (row + 0.5) / n;
            const glm::dvec2 want = pbr::dfgQuadrature(NoV, roughness);
            const std::size_t at = static_cast<std::size_t>((row * n + column) * 2);
            for (int k = 0; k < 2; ++k) {
                const double error = std::abs(texels[at + k] - want[k]);
                worst = std::max(worst, error);
                EXPECT_LT(error, 0.01) << (k ? "B" : "A") << " at N.V " << NoV << ", roughness " << roughness << ": GPU "
                                       << texels[at + k] << ", quadrature " << want[k];
            }
        }
    std::printf("DFG table: worst absolute error against quadrature %.4f\n", worst);
}

// The DFG table's z: the sheen lobe's albedo (tessera/sheen.glsl), against midpoint quadrature of the Charlie
// distribution and visibility written out from the paper (pbr_reference.hpp), grazing angles included.
TEST_F(Pbr, SheenAlbedoTableMatchesQuadrature) {
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), "tests/data/scenes/pbr_furnace.scene.yaml", logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    const gl::Texture& table = (*renderer)->scene().environment().dfgLut();
    const int n = render::kDfgLutSize;
    std::vector<float> texels(static_cast<std::size_t>(n * n * 4));
    table.read(GL_RGBA, GL_FLOAT, texels.size() * sizeof(float), texels.data());
    double worst = 0.0;
    for (int row : {7, 19, 31, 47, 63})        // sheen roughness 0.12 .. 1.0
        for (int column : {2, 12, 31, 60}) {  // N.V 0.04 .. 0.95
            const double NoV = (column + 0.5) / n, roughness = std::max((row + 0.5) / n, 0.07);
            const double want = pbr::sheenAlbedoQuadrature(NoV, roughness);
            const double got = texels[std::size_t((row * n + column) * 4 + 2)];
            worst = std::max(worst, std::abs(got - want));
            EXPECT_NEAR(got, want, 0.01) << "N.V " << NoV << ", sheen roughness " << roughness;
        }
    std::printf("sheen albedo table: worst absolute error against quadrature %.4f\n", worst);
}

TEST_F(Pbr, WhiteFurnaceReflectsWhatArrivesAtEveryRoughness) {
    const int w = 96, h = 96;
    const auto sphere = spherePixels(w, h, 0.05);
    ASSERT_GT(sphere.size(), 3000u);
    for (bool compensated : {true, false}) {
        const std::string scene = compensated ? "tests/data/scenes/pbr_furnace.scene.yaml" : "tests/data/scenes/pbr_furnace_uncompensated.scene.yaml";
        for (double metallic : {1.0, 0.0})
            for (double roughness : {0.0, 0.25, 0.5, 0.75, 1.0}) {
                // One library for all ten renders of a scene: each sets both values it varies.
                const bool first = metallic == 1.0 && roughness == 0.0;
                const auto pixels = renderTargetFloat(
                    scene, "hdr", w, h,
                    [&](render::Renderer& r) {
                        effect::Material& m = *r.scene().objects()[0].material;
                        ASSERT_TRUE(m.set("metallicFactor", {float(metallic)}));
                        ASSERT_TRUE(m.set("roughnessFactor", {float(roughness)}));
                    },
                    0.0f, !first);
                ASSERT_EQ(pixels.size(), std::size_t(w * h * 4));
                double sum = 0.0, lowest = 1e9, highest = -1e9;
                for (const SpherePixel& p : sphere)
                    for (int ch = 0; ch < 3; ++ch) {
                        const double v = pixels[std::size_t(p.index * 4 + ch)];
                        lowest = std::min(lowest, v);
                        highest = std::max(highest, v);
                        sum += v;
                    }
                std::printf("furnace %s %s roughness %.2f: mean %.4f, range %.4f .. %.4f over %zu pixels\n",
                            compensated ? "compensated" : "uncompensated", metallic > 0.5 ? "metal" : "dielectric", roughness,
                            sum / (3.0 * double(sphere.size())), lowest, highest, sphere.size());
                if (compensated) {
                    EXPECT_NEAR(lowest, 1.0, 0.02) << "metallic " << metallic << " roughness " << roughness;
                    EXPECT_NEAR(highest, 1.0, 0.02) << "metallic " << metallic << " roughness " << roughness;
                } else if (metallic > 0.5 && roughness >= 0.25) {  // quadrature cannot resolve a sharper lobe
                    // Without compensation a white metal reflects its single-scattering albedo A + B: a few pixels
                    // against quadrature, grazing ones included.
                    for (std::size_t k = 0; k < sphere.size(); k += sphere.size() / 5) {
                        const glm::dvec2 ab = pbr::dfgQuadrature(sphere[k].NoV, roughness);
                        EXPECT_NEAR(pixels[std::size_t(sphere[k].index * 4)], ab.x + ab.y, 0.02)
                            << "roughness " << roughness << " N.V " << sphere[k].NoV;
                    }
                }
            }
    }
}

void Pbr::expectFurnaceHolds(const std::string& scene, const std::vector<std::vector<std::pair<std::string, float>>>& cases) {
    const int w = 96, h = 96;
    const auto sphere = spherePixels(w, h, 0.05);
    bool first = true;
    for (const auto& values : cases) {
        const auto pixels = renderTargetFloat(
            scene, "hdr", w, h,
            [&](render::Renderer& r) {
                effect::Material& m = *r.scene().objects()[0].material;
                for (const auto& [name, value] : values) ASSERT_TRUE(m.set(name, {value})) << name;
            },
            0.0f, !first);
        first = false;
        ASSERT_EQ(pixels.size(), std::size_t(w * h * 4));
        const auto [lowest, highest] = sphereRange(pixels, sphere);
        std::string label;
        for (const auto& [name, value] : values) label += " " + name + " " + std::to_string(value).substr(0, 5);
        std::printf("furnace%s: %.4f .. %.4f\n", label.c_str(), lowest, highest);
        EXPECT_NEAR(lowest, 1.0, 0.01) << label;
        EXPECT_NEAR(highest, 1.0, 0.01) << label;
    }
}

// KHR_materials_ior and KHR_materials_specular conserve energy: whatever the dielectric's Fresnel reflects, its
// diffuse does not, so a white dielectric in a white furnace reflects what arrives at any ior and specular weight.
TEST_F(Pbr, WhiteFurnaceHoldsForEveryIorAndSpecularWeight) {
    std::vector<std::vector<std::pair<std::string, float>>> cases;
    for (float ior : {1.0f, 1.5f, 2.5f, 4.0f})
        for (float weight : {1.0f, 0.4f})
            for (float roughness : {0.0f, 0.5f, 1.0f})
                cases.push_back({{"metallicFactor", 0.0f}, {"roughnessFactor", roughness}, {"ior", ior}, {"specularFactor", weight}});
    expectFurnaceHolds("tests/data/scenes/pbr_furnace_specular.scene.yaml", cases);
}

// A white sheen over a white dielectric: the base keeps 1 - E of what the sheen's albedo E takes, so the furnace holds.
TEST_F(Pbr, WhiteFurnaceHoldsUnderAWhiteSheen) {
    std::vector<std::vector<std::pair<std::string, float>>> cases;
    for (float sheenRoughness : {0.1f, 0.5f, 1.0f})
        for (float roughness : {0.2f, 0.8f}) cases.push_back({{"roughnessFactor", roughness}, {"sheenRoughnessFactor", sheenRoughness}});
    expectFurnaceHolds("tests/data/scenes/pbr_furnace_sheen.scene.yaml", cases);
}

// KHR_materials_iridescence and KHR_materials_diffuse_transmission conserve energy: a white base keeps what the film
// reflects (1 - F per channel) and sends what it transmits from the environment behind it (here as bright as in front).
TEST_F(Pbr, WhiteFurnaceHoldsUnderAFilmAndDiffuseTransmission) {
    std::vector<std::vector<std::pair<std::string, float>>> cases;
    for (float thickness : {0.0f, 300.0f, 700.0f})
        for (float transmission : {0.0f, 0.7f})
            for (float roughness : {0.1f, 0.7f})
                cases.push_back({{"metallicFactor", 0.0f}, {"roughnessFactor", roughness}, {"iridescenceFactor", 1.0f},
                                 {"iridescenceThicknessMaximum", thickness}, {"diffuseTransmissionFactor", transmission}});
    expectFurnaceHolds("tests/data/scenes/pbr_furnace_diffuse_transmission.scene.yaml", cases);
}

// The thin film against an answer computed another way: a black dielectric (ior 1.5) under a film, as a mirror in a
// uniform environment, shows the film's reflectance at each pixel's N.V; the CPU sums the exact Airy reflectance over
// wavelengths (pbr::thinFilmReflectance). From normal incidence to N.V 0.15 (below it the sphere mesh's 3.75 degree
// facets move N.V by more than the tolerance), films thinner and thicker than the base's index, and a thickness (900 nm)
// where the fringes are tight. The tolerance, 0.012 + 3%: the spec's method integrates the spectrum with Belcour and
// Barla's Gaussian fit of the colour matching functions' Fourier transform, this with Wyman et al.'s fit of the functions;
// the two differ by up to 0.009 in reflectance in these cases (a NumPy evaluation of the same series with either gave
// 0.0085 against 0.0164 in red for the 2.0 film at normal incidence, where the GPU gives 0.0086).
TEST_F(Pbr, ThinFilmMatchesASpectralAirySum) {
    const int w = 96, h = 96;
    const auto sphere = spherePixels(w, h, 0.15);
    struct Film {
        double ior, thickness;
    };
    bool first = true;
    for (const Film f : {Film{1.3, 250.0}, Film{1.3, 450.0}, Film{2.0, 300.0}, Film{1.3, 900.0}}) {
        const auto pixels = renderTargetFloat(
            "tests/data/scenes/pbr_furnace_iridescence.scene.yaml", "hdr", w, h,
            [&](render::Renderer& r) {
                effect::Material& m = *r.scene().objects()[0].material;
                ASSERT_TRUE(m.set("baseColorFactor", {0.0f, 0.0f, 0.0f, 1.0f}));
                ASSERT_TRUE(m.set("metallicFactor", {0.0f}));
                ASSERT_TRUE(m.set("roughnessFactor", {0.0f}));
                ASSERT_TRUE(m.set("iridescenceFactor", {1.0f}));
                ASSERT_TRUE(m.set("iridescenceIor", {float(f.ior)}));
                ASSERT_TRUE(m.set("iridescenceThicknessMaximum", {float(f.thickness)}));
            },
            0.0f, !first);
        first = false;
        ASSERT_EQ(pixels.size(), std::size_t(w * h * 4));
        double worst = 0.0, spread = 0.0;
        int differs = 0;
        for (const SpherePixel& p : sphere) {
            const glm::dvec3 want = pbr::thinFilmReflectance(f.ior, f.thickness, p.NoV, 1.5);
            const glm::dvec3 bare = pbr::thinFilmReflectance(f.ior, 0.0, p.NoV, 1.5);
            spread = std::max(spread, std::max({want.x, want.y, want.z}) - std::min({want.x, want.y, want.z}));
            bool apart = false;
            for (int ch = 0; ch < 3; ++ch) {
                const double got = pixels[std::size_t(p.index * 4 + ch)];
                worst = std::max(worst, std::abs(got - want[ch]));
                EXPECT_NEAR(got, want[ch], 0.012 + 0.03 * want[ch]) << "film ior " << f.ior << " " << f.thickness << " nm, N.V " << p.NoV << " channel " << ch;
                apart = apart || std::abs(bare[ch] - want[ch]) > 2.0 * (0.012 + 0.03 * want[ch]);
            }
            differs += apart;
        }
        std::printf("thin film ior %.1f %.0f nm: %zu pixels, worst difference %.4f, colour spread up to %.3f, %d pixels the bare surface would fail\n",
                    f.ior, f.thickness, sphere.size(), worst, spread, differs);
        EXPECT_GT(differs, int(sphere.size()) / 4) << "the film must change the answer";
    }
}

TEST_F(Pbr, BrdfMatchesCpuReference) {
    // The uncompensated material, so every pixel is the glTF BRDF alone; tolerance 1% relative plus 1e-3.
    const int w = 96, h = 64;
    const pbr::Material cases[] = {
        {{0.8, 0.2, 0.1}, 0.0, 0.5},
        {{0.9, 0.9, 0.9}, 0.0, 0.15},
        {{1.0, 0.77, 0.34}, 1.0, 0.3},
        {{0.95, 0.64, 0.54}, 1.0, 0.8},
        // With a clear coat (CLEARCOAT on): a sharp coat over rough copper, a half-strength rough coat over red.
        {{0.95, 0.64, 0.54}, 1.0, 0.7, 1.0, 0.1},
        {{0.8, 0.1, 0.1}, 0.0, 0.6, 0.5, 0.4},
        // KHR_materials_ior / KHR_materials_specular (SPECULAR on): a high ior, ior 1 (Fresnel's grazing part only),
        // a weak tinted specular, and a metal (which neither changes).
        {{0.8, 0.2, 0.1}, 0.0, 0.4, 0.0, 0.0, 2.4},
        {{0.9, 0.9, 0.9}, 0.0, 0.3, 0.0, 0.0, 1.0},
        {{0.2, 0.5, 0.9}, 0.0, 0.2, 0.0, 0.0, 1.8, 0.4, {1.0, 0.3, 0.6}},
        {{1.0, 0.77, 0.34}, 1.0, 0.3, 0.0, 0.0, 2.0, 0.5, {0.2, 1.0, 1.0}},
        // KHR_materials_sheen (SHEEN on): a tinted sheen over dark velvet, a white rough one over red.
        {{0.1, 0.1, 0.3}, 0.0, 0.8, 0.0, 0.0, 1.5, 1.0, {1.0, 1.0, 1.0}, {1.0, 0.7, 0.9}, 0.6},
        {{0.5, 0.1, 0.1}, 0.0, 0.5, 0.0, 0.0, 1.5, 1.0, {1.0, 1.0, 1.0}, {1.0, 1.0, 1.0}, 0.8},
        // KHR_materials_pbrSpecularGlossiness as imported: a dielectric whose f0 is the specular colour (0.5, 0.3, 0.1):
        // specularColorFactor above 1 (f0 / 0.04), which KHR_materials_specular allows.
        {{0.1, 0.2, 0.3}, 0.0, 0.35, 0.0, 0.0, 1.5, 1.0, {12.5, 7.5, 2.5}},
        // KHR_materials_anisotropy (ANISOTROPY on): a brushed metal along the tangent, a dielectric turned 0.7 radians.
        {.baseColor = {0.95, 0.9, 0.85}, .metallic = 1.0, .roughness = 0.4, .anisotropy = 0.8},
        {.baseColor = {0.8, 0.1, 0.1}, .metallic = 0.0, .roughness = 0.3, .anisotropy = 0.5, .anisotropyRotation = 0.7},
        // KHR_materials_diffuse_transmission (DIFFUSE_TRANSMISSION on), its key light behind the square.
        {.baseColor = {0.3, 0.6, 0.2}, .metallic = 0.0, .roughness = 0.5, .diffuseTransmission = 0.6, .diffuseTransmissionColor = {0.9, 0.8, 0.2}},
    };
    const glm::dmat4 inverse = glm::inverse(glm::perspective(glm::radians(60.0), double(w) / h, 0.1, 500.0) *
                                            glm::lookAt(glm::dvec3(0, 0, 3), glm::dvec3(0), glm::dvec3(0, 1, 0)));
    for (const pbr::Material& c : cases) {
        const bool first = &c == &cases[0];  // later cases reuse its library (each sets every value it varies)
        const bool specular = c.ior != 1.5 || c.specularFactor != 1.0 || c.specularColor != glm::dvec3(1.0);
        const bool sheen = c.sheenColor != glm::dvec3(0.0);
        const bool anisotropic = c.anisotropy > 0.0, transmits = c.diffuseTransmission > 0.0;
        const auto hdr = renderTargetFloat(
            c.clearcoat > 0.0 ? "tests/data/scenes/pbr_quad_clearcoat.scene.yaml"
            : specular        ? "tests/data/scenes/pbr_quad_specular.scene.yaml"
            : sheen           ? "tests/data/scenes/pbr_quad_sheen.scene.yaml"
            : anisotropic     ? "tests/data/scenes/pbr_quad_anisotropy.scene.yaml"
            : transmits       ? "tests/data/scenes/pbr_quad_diffuse_transmission.scene.yaml"
                              : "tests/data/scenes/pbr_quad.scene.yaml",
            "hdr", w, h,
            [&](render::Renderer& r) {
                effect::Material& m = *r.scene().objects()[0].material;
                ASSERT_TRUE(m.set("baseColorFactor", {float(c.baseColor.x), float(c.baseColor.y), float(c.baseColor.z), 1.0f}));
                ASSERT_TRUE(m.set("metallicFactor", {float(c.metallic)}));
                ASSERT_TRUE(m.set("roughnessFactor", {float(c.roughness)}));
                ASSERT_TRUE(m.set("clearcoatFactor", {float(c.clearcoat)}));
                ASSERT_TRUE(m.set("clearcoatRoughnessFactor", {float(c.clearcoatRoughness)}));
                ASSERT_TRUE(m.set("ior", {float(c.ior)}));
                ASSERT_TRUE(m.set("specularFactor", {float(c.specularFactor)}));
                ASSERT_TRUE(m.set("specularColorFactor", {float(c.specularColor.x), float(c.specularColor.y), float(c.specularColor.z)}));
                ASSERT_TRUE(m.set("sheenColorFactor", {float(c.sheenColor.x), float(c.sheenColor.y), float(c.sheenColor.z)}));
                ASSERT_TRUE(m.set("sheenRoughnessFactor", {float(c.sheenRoughness)}));
                ASSERT_TRUE(m.set("anisotropyStrength", {float(c.anisotropy)}));
                ASSERT_TRUE(m.set("anisotropyRotation", {float(c.anisotropyRotation)}));
                ASSERT_TRUE(m.set("diffuseTransmissionFactor", {float(c.diffuseTransmission)}));
                const glm::vec3 dt(c.diffuseTransmissionColor);
                ASSERT_TRUE(m.set("diffuseTransmissionColorFactor", {dt.x, dt.y, dt.z}));
            },
            0.0f, !first);
        ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
        const glm::dvec3 N(0, 0, 1), eye(0, 0, 3);
        // The key light shines from behind the square in the diffuse transmission scene.
        const glm::dvec3 keyL = -glm::normalize(glm::dvec3(-0.3, -0.4, -1.0) * (transmits ? -1.0 : 1.0)), keyRadiance = glm::dvec3(1.0, 0.9, 0.8) * 1.5;
        const glm::dvec3 fillPos(1.0, 0.5, 1.5), fillRadiance = glm::dvec3(0.6, 0.7, 1.0) * 2.0;
        int compared = 0, coatShows = 0;
        double worst = 0.0;
        // What the case's layer changes: the same material without its coat, or with the core's ior and specular.
        pbr::Material uncoated = c;
        uncoated.clearcoat = 0.0;
        if (c.clearcoat <= 0.0) {
            uncoated.ior = 1.5;
            uncoated.specularFactor = 1.0;
            uncoated.specularColor = glm::dvec3(1.0);
            uncoated.sheenColor = glm::dvec3(0.0);
            uncoated.anisotropy = 0.0;
            uncoated.diffuseTransmission = 0.0;
        }
        for (int y = 2; y < h; y += 3)
            for (int x = 2; x < w; x += 3) {
                const glm::dvec2 ndc((x + 0.5) / w * 2.0 - 1.0, 1.0 - (y + 0.5) / h * 2.0);
                const glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
                const glm::dvec3 p0 = glm::dvec3(a) / a.w, p1 = glm::dvec3(b) / b.w;
                const glm::dvec3 P = p0 + (p1 - p0) * ((0.005 - p0.z) / (p1.z - p0.z));
                if (std::abs(P.x) > 1.9 || std::abs(P.y) > 1.9) continue;
                const glm::dvec3 V = glm::normalize(eye - P);
                glm::dvec3 want = keyRadiance * pbr::shade(c, N, V, keyL);
                const glm::dvec3 toFill = fillPos - P;
                const double d = glm::length(toFill);
                // The engine's point-light falloff (shaders/include/tessera/lights.glsl): 1 / (c + l d + q d^2),
                // windowed to the range.
                const double window = std::clamp(1.0 - std::pow(d / 6.0, 4.0), 0.0, 1.0);
                want += fillRadiance * (window * window / (1.0 + 0.3 * d + 0.2 * d * d)) * pbr::shade(c, N, V, toFill / d);
                const glm::dvec3 withoutCoat = keyRadiance * pbr::shade(uncoated, N, V, keyL) +
                                               fillRadiance * (window * window / (1.0 + 0.3 * d + 0.2 * d * d)) * pbr::shade(uncoated, N, V, toFill / d);
                for (int ch = 0; ch < 3; ++ch)
                    if (std::abs(withoutCoat[ch] - want[ch]) > 3.0 * (1e-3 + 0.01 * want[ch])) {
                        ++coatShows;
                        break;
                    }
                for (int ch = 0; ch < 3; ++ch) {
                    const double got = hdr[std::size_t((y * w + x) * 4 + ch)];
                    const double tolerance = 1e-3 + 0.01 * std::abs(want[ch]);
                    worst = std::max(worst, std::abs(got - want[ch]) / tolerance);
                    EXPECT_NEAR(got, want[ch], tolerance) << "pixel " << x << "," << y << " channel " << ch << " roughness " << c.roughness;
                }
                ++compared;
            }
        EXPECT_GT(compared, 300);
        // The coat cases test the coat: without it, pixels (its highlight, at least) would be far outside the tolerance.
        // So do the ior/specular cases, but for the metal, which they must not change.
        if (c.clearcoat > 0.0 || sheen || anisotropic || transmits || (specular && c.metallic < 0.5)) {
            EXPECT_GE(coatShows, 10) << "the layer barely changes the image";
        } else if (specular) {
            EXPECT_EQ(coatShows, 0) << "ior and specular changed a metal";
        }
        std::printf("PBR BRDF metallic %.0f roughness %.2f clear coat %.1f (roughness %.1f) ior %.1f specular %.1f (colour %.1f) sheen %.1f anisotropy %.1f "
                    "(%.1f rad) diffuse transmission %.1f: %d pixels, %d changed by the layer, worst error %.3f of tolerance\n",
                    c.metallic, c.roughness, c.clearcoat, c.clearcoatRoughness, c.ior, c.specularFactor, c.specularColor.x, c.sheenColor.x, c.anisotropy,
                    c.anisotropyRotation, c.diffuseTransmission, compared, coatShows, worst);
    }
}

void noPost(render::Renderer& r) {
    r.frame().setSwitch("bloom", false);
    r.frame().setSwitch("dof", false);
}

class PbrGolden : public Pbr {
protected:
    // The scene's golden (`name`, post off), then each perturbation (also post off), all of which it must reject.
    void expectGoldenWithControls(const std::string& scene, const std::string& name,
                                  const std::vector<std::function<void(render::Renderer&)>>& controls) {
        const asset::ImageData image = renderScene(scene, 256, 144, 0.0f, noPost);
        writeArtifact(image, name);
        expectMatchesGolden(image, name);
        for (const auto& control : controls)
            expectRejectedByGolden(renderScene(scene, 256, 144, 0.0f,
                                               [&](render::Renderer& r) {
                                                   noPost(r);
                                                   control(r);
                                               },
                                               true),
                                   name);
    }
};

TEST_F(PbrGolden, MaterialRowUnderTheSkyMatchesGolden) {
    // The row of data/scenes/materials.scene.yaml (roughness 0..1, gold above, red dielectric below) under
    // the sky that follows its sun. Controls: the middle gold sphere 10% rougher (0.4 -> 0.44); the sky 10%
    // hazier (turbidity 3 -> 3.3).
    expectGoldenWithControls("data/scenes/materials.scene.yaml", "materials",
                             {[](render::Renderer& r) {
                                  for (const render::RenderObject& o : r.scene().objects()) {
                                      if (o.material->path() == "data/materials/pbr/gold_r40.material.yaml") {
                                          ASSERT_TRUE(o.material->set("roughnessFactor", {0.44f}));
                                      }
                                  }
                              },
                              [](render::Renderer& r) { editEnvironment(r, [&](describe::Environment& e) { e.sky.turbidity = 3.3f; }); }});
}

TEST_F(PbrGolden, MaterialRowUnderTheHdrImageMatchesGolden) {
    // The same row lit by the generated .hdr (data/environments/studio_sky.hdr). Control: the image turned 3
    // degrees further (40 -> 43).
    expectGoldenWithControls("data/scenes/materials_hdr.scene.yaml", "materials_hdr",
                             {[](render::Renderer& r) { editEnvironment(r, [&](describe::Environment& e) { e.rotationDegrees = 43.0f; }); }});
}

}  // namespace
}  // namespace tessera::testing
