// glTF assets from Debian's assimp-testmodels (Khronos sample models) and the generated lantern, drawn by the
// engine and checked against what the files say, read here without the engine's importer (gltf_reference.hpp):
// texture orientation and samplers, KHR_texture_transform against the sample's own markers, clear coat as the
// spec layers it, cameras' framing, node animation, lights, and scene-file retunes.
#include <cmath>
#include <set>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "tessera/asset/file_watcher.hpp"
#include "tessera/core/text.hpp"
#include "tessera/render/hot_reload.hpp"
#include "gltf_reference.hpp"
#include "pixel_rays.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

// The package scripts/setup.sh installs for the tests.
std::string sample(const std::string& relative) {
    const std::string path = "/usr/share/assimp/models/glTF2/" + relative;
    EXPECT_TRUE(fs::exists(path)) << path << " is missing: install Debian's assimp-testmodels (scripts/setup.sh does)";
    return path;
}

class Gltf : public GlTest {
protected:
    static fs::path folder() {
        const fs::path f = fs::path(::testing::TempDir()) / "tessera_gltf";
        fs::create_directories(f);
        return f;
    }
    // A scene placing `model` at the origin, seen from `eye` towards `target`, lit by a uniform environment and
    // one white directional light along the view (`extra`, when given, replaces the light: "lights: []\n").
    static std::string scene(const std::string& name, const std::string& modelBlock, const glm::vec3& eye, const glm::vec3& target, float fov,
                             const std::string& pipeline = "tests/data/pipelines/hdr.pipeline.yaml", const std::string& extra = "") {
        const glm::vec3 d = glm::normalize(target - eye);
        const fs::path path = folder() / (name + ".scene.yaml");
        std::ofstream out(path);
        out << "schema: scene/1\npipeline: " << pipeline << "\ncamera: {position: [" << eye.x << ", " << eye.y << ", " << eye.z
                            << "], target: [" << target.x << ", " << target.y << ", " << target.z << "], fov: " << fov << ", far: 200}\n"
                            << "ambient: [0, 0, 0]\nenvironment: {color: [0.2, 0.2, 0.2]}\n";
        if (extra.empty())
            out << "lights:\n  - {name: key, type: directional, direction: [" << d.x << ", " << d.y << ", " << d.z << "], power: 2.0}\n";
        else
            out << extra;
        out << "objects:\n  - name: asset\n    model: " << modelBlock << "\n";
        return path.string();
    }
};

double luminance(const float* p) { return 0.2126 * p[0] + 0.7152 * p[1] + 0.0722 * p[2]; }

double correlation(const std::vector<double>& a, const std::vector<double>& b) {
    double ma = 0, mb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ma += a[i], mb += b[i];
    ma /= double(a.size());
    mb /= double(b.size());
    double ab = 0, aa = 0, bb = 0;
    for (std::size_t i = 0; i < a.size(); ++i) ab += (a[i] - ma) * (b[i] - mb), aa += (a[i] - ma) * (a[i] - ma), bb += (b[i] - mb) * (b[i] - mb);
    return ab / std::sqrt(aa * bb + 1e-30);
}

double wrapped(double t, const std::string& mode) {
    if (mode == "clamp") return std::clamp(t, 0.0, 1.0);
    if (mode == "mirror") {
        const double m = std::fmod(std::abs(t), 2.0);
        return m > 1.0 ? 2.0 - m : m;
    }
    return t - std::floor(t);
}

// The +Z face of BoxTextured as the file describes it: its four corners' UVs, mapped affinely from x, y; the
// texture looked up on the CPU with the file's sampler; correlated with the engine's pixels. A mirrored or
// flipped texture correlates with the mirrored lookup instead.
void expectBoxFaceTexture(const std::vector<float>& hdr, int w, int h, const GltfFile& file, const std::string& wrapS, const std::string& wrapT) {
    const auto& primitive = file.json["meshes"][0]["primitives"][0];
    const std::vector<float> positions = file.floats(primitive["attributes"]["POSITION"]);
    const std::vector<float> uvs = file.floats(primitive["attributes"]["TEXCOORD_0"]);
    const std::vector<float> normals = file.floats(primitive["attributes"]["NORMAL"]);
    // The file's root node turns its Z-up mesh to glTF's Y-up: the face the camera sees is the one whose
    // normal the node tree turns to +Z.
    int meshNode = -1;
    for (std::size_t n = 0; n < file.json["nodes"].size(); ++n)
        if (file.json["nodes"][n].contains("mesh")) meshNode = static_cast<int>(n);
    const glm::dmat4 world = file.world(meshNode);
    std::vector<glm::dvec2> xy, uv;
    for (std::size_t i = 0; i * 3 < positions.size(); ++i) {
        const glm::dvec3 p(world * glm::dvec4(positions[i * 3], positions[i * 3 + 1], positions[i * 3 + 2], 1.0));
        const glm::dvec3 n(world * glm::dvec4(normals[i * 3], normals[i * 3 + 1], normals[i * 3 + 2], 0.0));
        if (p.z > 0.49 && n.z > 0.99) {
            xy.emplace_back(p.x, p.y);
            uv.emplace_back(uvs[i * 2], uvs[i * 2 + 1]);
        }
    }
    ASSERT_EQ(xy.size(), 4u) << "the face towards +Z has four corners";
    // uv = M * (x, y) + c from three corners.
    const glm::dmat2 X(xy[1] - xy[0], xy[2] - xy[0]);
    const glm::dmat2 U(uv[1] - uv[0], uv[2] - uv[0]);
    const glm::dmat2 M = U * glm::inverse(X);
    const glm::dvec2 c = uv[0] - M * xy[0];
    EXPECT_NEAR(glm::length(M * xy[3] + c - uv[3]), 0.0, 1e-5) << "the face's UVs are affine in position";
    auto image = asset::loadImage(sample("BoxTextured-glTF/CesiumLogoFlat.png"));
    ASSERT_TRUE(image);
    const PixelRays rays({0, 0, 3}, {0, 0, 0}, 40.0, w, h);
    auto texel = [&](glm::dvec2 t) {
        // glTF: (0, 0) is the image's top left; nearest texel of the top-first rows.
        const int x = std::clamp(int(wrapped(t.x, wrapS) * image->width), 0, image->width - 1);
        const int y = std::clamp(int(wrapped(t.y, wrapT) * image->height), 0, image->height - 1);
        return 0.2126 * image->sample(x, y, 0) + 0.7152 * image->sample(x, y, 1) + 0.0722 * image->sample(x, y, 2);
    };
    std::vector<double> got, want, mirrored, flipped;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            glm::dvec3 P;
            if (!rays.hitPlane(x, y, {0, 0, 1}, 0.5, P) || std::abs(P.x) > 0.46 || std::abs(P.y) > 0.46) continue;
            const glm::dvec2 t = M * glm::dvec2(P.x, P.y) + c;
            got.push_back(luminance(&hdr[std::size_t((y * w + x) * 4)]));
            want.push_back(texel(t));
            mirrored.push_back(texel(M * glm::dvec2(-P.x, P.y) + c));
            flipped.push_back(texel(M * glm::dvec2(P.x, -P.y) + c));
        }
    ASSERT_GT(got.size(), 2000u);
    const double r = correlation(got, want), rm = correlation(got, mirrored), rf = correlation(got, flipped);
    std::printf("BoxTextured +Z face (%s/%s): correlation %.3f with the file's mapping, %.3f mirrored, %.3f flipped\n", wrapS.c_str(), wrapT.c_str(), r, rm, rf);
    EXPECT_GT(r, 0.9);
    EXPECT_LT(rm, r - 0.3);
    EXPECT_LT(rf, r - 0.3);
}

TEST_F(Gltf, BoxTexturedGlbIsNotMirrored) {
    const std::string path = sample("BoxTextured-glTF-Binary/BoxTextured.glb");
    const GltfFile file = GltfFile::load(path);
    ASSERT_EQ(file.json["samplers"][0]["wrapS"], 10497);  // REPEAT: the image embedded in the .glb
    const int w = 240, h = 180;
    const auto hdr = renderTargetFloat(scene("box_glb", path, {0, 0, 3}, {0, 0, 0}, 40.0f), "hdr", w, h);
    ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
    expectBoxFaceTexture(hdr, w, h, file, "repeat", "repeat");
}

TEST_F(Gltf, BoxTexturedGltfFollowsItsMirroredRepeatSampler) {
    // The .gltf form's sampler mirrors in S and clamps in T, and its faces' u runs over [k, k + 1]: on odd k the
    // logo appears mirrored, as the sampler says.
    const std::string path = sample("BoxTextured-glTF/BoxTextured.gltf");
    const GltfFile file = GltfFile::load(path);
    ASSERT_EQ(file.json["samplers"][0]["wrapS"], 33648);
    ASSERT_EQ(file.json["samplers"][0]["wrapT"], 33071);
    const int w = 240, h = 180;
    const auto hdr = renderTargetFloat(scene("box_gltf", path, {0, 0, 3}, {0, 0, 0}, 40.0f), "hdr", w, h, {}, 0.0f, true);
    ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
    expectBoxFaceTexture(hdr, w, h, file, "mirror", "clamp");
}

// TextureTransformTest's bottom row: an arrow texture under rotation, scale and all three transforms, with a
// green marker where the arrow must point (yellow: transform ignored; red: rotation reversed). The arrow's
// black pixels must come nearest to the green marker.
TEST_F(Gltf, TextureTransformArrowsPointAtTheGreenMarkers) {
    const std::string path = sample("textureTransform/TextureTransformTest.gltf");
    const GltfFile file = GltfFile::load(path);
    const int w = 480, h = 270;
    const glm::dvec3 eye(0, 0, 3.3);
    const auto image = renderScene(scene("transform", path, glm::vec3(eye), {0, 0, 0}, 45.0f, "data/pipelines/forward.pipeline.yaml"), w, h);
    ASSERT_EQ(image.width, w);
    writeArtifact(image, "gltf_texture_transform");
    const glm::dmat4 viewProjection = glm::perspective(glm::radians(45.0), double(w) / h, 0.1, 200.0) * glm::lookAt(eye, glm::dvec3(0), glm::dvec3(0, 1, 0));
    auto project = [&](const glm::dvec3& p) {
        const glm::dvec4 c = viewProjection * glm::dvec4(p, 1.0);
        return glm::dvec2((c.x / c.w * 0.5 + 0.5) * w, (0.5 - c.y / c.w * 0.5) * h);
    };
    auto at = [&](int node) { return glm::dvec3(file.world(node)[3]); };
    for (const std::string quad : {"Rotation", "Scale", "All"}) {
        const glm::dvec2 centre = project(at(file.node(quad)));
        const double halfSize = std::abs(project(at(file.node(quad)) + glm::dvec3(0.5, 0, 0)).x - centre.x);
        // The arrow: dark, grey pixels inside the quad.
        std::vector<glm::dvec2> arrow;
        for (int y = int(centre.y - halfSize); y < int(centre.y + halfSize); ++y)
            for (int x = int(centre.x - halfSize); x < int(centre.x + halfSize); ++x) {
                if (x < 0 || y < 0 || x >= w || y >= h) continue;
                const float r = image.sample(x, y, 0), g = image.sample(x, y, 1), b = image.sample(x, y, 2);
                if (std::max({r, g, b}) < 0.2f) arrow.emplace_back(x + 0.5, y + 0.5);
            }
        ASSERT_GT(arrow.size(), 50u) << quad << ": no arrow drawn";
        auto nearest = [&](const std::string& marker) {
            const int node = file.node(quad + " - " + marker);
            if (node < 0) return 1e9;
            const glm::dvec2 m = project(at(node));
            double best = 1e9;
            for (const glm::dvec2& p : arrow) best = std::min(best, glm::length(p - m));
            return best;
        };
        const double correct = nearest("Correct"), ignored = nearest("Not Supported"), reversed = nearest("Error");
        std::printf("%s: the arrow comes within %.1f px of the green marker, %.1f of the yellow, %.1f of the red (quad half size %.1f px)\n",
                    quad.c_str(), correct, ignored, reversed, halfSize);
        // The tip touches the green marker's edge (the markers are 0.15 wide: 0.15 of the half size from their
        // centres); the other markers are far from any arrow pixel.
        EXPECT_LT(correct, 0.35 * halfSize) << quad;
        if (ignored < 1e8) {
            EXPECT_GT(ignored, correct + 0.4 * halfSize) << quad;
        }
        if (reversed < 1e8) {
            EXPECT_GT(reversed, correct + 0.4 * halfSize) << quad;
        }
    }
}

// ClearCoatTest's first row: a rough red base, the same base under a smooth coat (factor 1, roughness 0.03),
// and the coat alone (a black base of the coat's roughness). KHR_materials_clearcoat layers them:
// coated = base * (1 - F_coat) + coat, with F_coat Schlick's at F0 = 0.04 (0.04 head on, more at grazing).
// (The hardest case of the light along the view found pow(negative) NaNs at the highlight's centre.)
// A far, narrow camera sees the three samples alike, so their pixels correspond; a least-squares fit of
// coated = a * base + b * coat over the cell must find b = 1 and a just below 1 - not a = 1 (base not
// attenuated), not b = 0 (no coat).
TEST_F(Gltf, ClearCoatLayersAsTheExtensionSays) {
    const std::string path = sample("ClearCoat-glTF/ClearCoatTest.gltf");
    const GltfFile file = GltfFile::load(path);
    const int w = 480, h = 160;
    // 121.07 m away the samples' 2.1 m spacing is 53.0 pixels: their pixels correspond whole.
    const glm::vec3 eye(0.0f, 5.25f, 121.07f);
    const double fov = 3.0;
    // Lit by the uniform environment alone: smooth everywhere, so a pixel's neighbours agree (a punctual light's
    // highlight on a coat of roughness 0.03 is a few pixels of 10^5).
    const auto hdr = renderTargetFloat(scene("clearcoat", path, eye, {0.0f, 5.25f, 0.0f}, float(fov), "tests/data/pipelines/hdr.pipeline.yaml", "lights: []\n"),
                                       "hdr", w, h);
    ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
    int notFinite = 0;
    for (std::size_t i = 0; i < hdr.size(); ++i)
        if (!std::isfinite(hdr[i]) && notFinite++ < 4) std::printf("not finite at pixel (%d, %d)\n", int(i / 4 % w), int(i / 4 / w));
    EXPECT_EQ(notFinite, 0) << "NaN or infinite values in the HDR target";
    const glm::dvec3 base = glm::dvec3(file.world(file.node("BaseLayerSample"))[3]);
    const glm::dvec3 coated = glm::dvec3(file.world(file.node("ClearCoatSample"))[3]);
    const glm::dvec3 coating = glm::dvec3(file.world(file.node("CoatOnlySample"))[3]);
    EXPECT_NEAR(coating.x - coated.x, coated.x - base.x, 1e-5) << "the three samples are evenly spaced";
    const double pixelsPerMetre = h / (2.0 * double(eye.z) * std::tan(glm::radians(fov / 2.0)));
    const int shift = int(std::lround((coating.x - coated.x) * pixelsPerMetre));
    const int cx = w / 2, cy = h / 2, half = int(0.8 * pixelsPerMetre);
    // Normal equations of the two-parameter fit, over every channel of the cell's pixels away from edges
    // (where a sub-pixel difference between the samples' silhouettes would dominate).
    auto value = [&](int x, int y, int k) { return double(hdr[std::size_t((y * w + x) * 4 + k)]); };
    auto smooth = [&](int x, int y) {
        for (int k = 0; k < 3; ++k)
            for (const glm::ivec2 d : {glm::ivec2(1, 0), glm::ivec2(-1, 0), glm::ivec2(0, 1), glm::ivec2(0, -1)})
                if (std::abs(value(x + d.x, y + d.y, k) - value(x, y, k)) > 0.1 * value(x, y, k) + 0.002) return false;
        return true;
    };
    double bb = 0, bo = 0, oo = 0, cb = 0, co = 0, cc = 0;
    int used = 0;
    for (int y = cy - half; y <= cy + half; ++y)
        for (int x = cx - half; x <= cx + half; ++x) {
            if (!smooth(x - shift, y) || !smooth(x, y) || !smooth(x + shift, y)) continue;
            ++used;
            for (int k = 0; k < 3; ++k) {
                const double b = hdr[std::size_t((y * w + x - shift) * 4 + k)], c = hdr[std::size_t((y * w + x) * 4 + k)],
                             o = hdr[std::size_t((y * w + x + shift) * 4 + k)];
                bb += b * b, bo += b * o, oo += o * o, cb += c * b, co += c * o, cc += c * c;
            }
        }
    ASSERT_GT(used, 300) << "pixels away from edges";
    const double det = bb * oo - bo * bo;
    ASSERT_GT(det, 0.0);
    const double a = (cb * oo - co * bo) / det, coat = (co * bb - cb * bo) / det;
    const double residual = cc - 2 * (a * cb + coat * co) + a * a * bb + 2 * a * coat * bo + coat * coat * oo;
    std::printf("clear coat: over %d pixels, coated = %.4f base + %.4f coat (relative residual %.4f)\n", used, a, coat,
                std::sqrt(std::max(0.0, residual) / cc));
    EXPECT_GT(a, 0.80);
    EXPECT_LT(a, 0.985) << "the base must lose what the coat reflects";
    EXPECT_NEAR(coat, 1.0, 0.12);
    EXPECT_LT(std::sqrt(std::max(0.0, residual) / cc), 0.1);
}

// Cameras.gltf: a unit square tilted 45 degrees, a perspective and an orthographic camera at (0.5, 0.5, 3).
// The square's pixels must be where the file's cameras project its corners.
TEST_F(Gltf, CamerasFrameWhatTheFileSays) {
    const std::string path = sample("cameras/Cameras.gltf");
    const GltfFile file = GltfFile::load(path);
    const int w = 200, h = 200;
    const glm::dmat4 model = file.world(0);
    const std::vector<float> corners = file.floats(file.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"]);
    std::vector<std::vector<bool>> masks;
    for (int camera : {0, 1}) {
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), path, logger(), {}, camera);
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        (*renderer)->frame().setSwitch("bloom", false);  // its glow would widen the square
        (*renderer)->render({w, h});
        const asset::ImageData image = (*renderer)->readOutput();
        writeArtifact(image, "gltf_camera_" + std::to_string(camera));
        // The file's camera: its node's transform and its projection (aspect from the viewport, as the engine
        // and the glTF sample viewer do).
        const auto& c = file.json["cameras"][static_cast<std::size_t>(camera)];
        const glm::dmat4 view = glm::inverse(file.world(camera + 1));
        const glm::dmat4 projection = c["type"] == "orthographic"
                                          ? glm::ortho(-c["orthographic"]["ymag"].get<double>(), c["orthographic"]["ymag"].get<double>(),
                                                       -c["orthographic"]["ymag"].get<double>(), c["orthographic"]["ymag"].get<double>(), 0.01, 100.0)
                                          : glm::perspective(c["perspective"]["yfov"].get<double>(), 1.0, 0.01, 100.0);
        std::vector<glm::dvec2> screen;
        for (std::size_t i = 0; i < 4; ++i) {
            const glm::dvec4 p = projection * view * model * glm::dvec4(corners[i * 3], corners[i * 3 + 1], corners[i * 3 + 2], 1.0);
            screen.emplace_back((p.x / p.w * 0.5 + 0.5) * w, (0.5 - p.y / p.w * 0.5) * h);
        }
        std::vector<bool> expected(std::size_t(w * h)), drawn(std::size_t(w * h));
        int agree = 0, union_ = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const glm::dvec2 p(x + 0.5, y + 0.5);
                // The square's corners (0,0), (1,0), (1,1), (0,1) in the file's order are found by position.
                auto corner = [&](double cx, double cy) {
                    for (std::size_t i = 0; i < 4; ++i)
                        if (std::abs(corners[i * 3] - cx) < 1e-6 && std::abs(corners[i * 3 + 1] - cy) < 1e-6) return screen[i];
                    return glm::dvec2(0);
                };
                const glm::dvec2 q[4] = {corner(0, 0), corner(1, 0), corner(1, 1), corner(0, 1)};
                bool inside = true;
                double sign = 0.0;
                for (int e = 0; e < 4; ++e) {
                    const glm::dvec2 a = q[e], b = q[(e + 1) % 4];
                    const double cross = (b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x);
                    if (sign == 0.0) sign = cross;
                    else if (cross * sign < 0.0) inside = false;
                }
                const bool bright = image.sample(x, y, 0) > 0.6f && image.sample(x, y, 1) > 0.6f && image.sample(x, y, 2) > 0.6f;
                expected[std::size_t(y * w + x)] = inside;
                drawn[std::size_t(y * w + x)] = bright;
                if (inside || bright) ++union_;
                if (inside && bright) ++agree;
            }
        const double iou = double(agree) / std::max(1, union_);
        std::printf("camera %d: the square covers what the file's camera projects with IoU %.3f\n", camera, iou);
        EXPECT_GT(iou, 0.9) << "camera " << camera;
        masks.push_back(drawn);
    }
    int differ = 0;
    for (std::size_t i = 0; i < masks[0].size(); ++i) differ += masks[0][i] != masks[1][i];
    EXPECT_GT(differ, w * h / 50) << "the perspective and orthographic cameras must frame differently";
}

// The generated lantern: its arm turns about +Y once in 2 s; the globe (a child of the arm) and the light on it
// follow; a scene's transform moves the whole tree.
TEST_F(Gltf, AnimationMovesTheNodeTreeAndItsLight) {
    const std::string path = roots().resolve("data/models/lantern.gltf");
    const GltfFile file = GltfFile::load(path);
    const std::string scenePath = scene("lantern", "data/models/lantern.gltf\n    transform: {position: [2, 0, 0]}", {0, 1.5f, 4}, {0, 1, 0}, 45.0f);
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scenePath, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    const render::RenderObject* globe = nullptr;
    for (const render::RenderObject& o : r.scene().objects())
        if (o.name == "asset/globe") globe = &o;
    ASSERT_NE(globe, nullptr);
    const describe::Light* light = nullptr;
    for (const describe::Light& l : r.scene().desc().lights)
        if (l.name == "asset/globe light") light = &l;
    ASSERT_NE(light, nullptr) << "KHR_lights_punctual joins the scene's lights";
    EXPECT_EQ(light->type, describe::LightType::Point);
    EXPECT_FLOAT_EQ(light->power, 2.0f);  // candela, the scene's unit
    EXPECT_FLOAT_EQ(light->range, 6.0f);
    EXPECT_EQ(light->attenuation, glm::vec3(0, 0, 1));
    const glm::dvec3 arm = glm::dvec3(file.world(file.node("arm"))[3]);
    const glm::dvec3 offset = glm::dvec3(file.local(file.node("globe"))[3]);
    for (double t : {0.0, 0.5, 1.25, 2.5}) {
        r.render({64, 36, float(t)});
        // The arm's rotation at t: linear in angle, 180 degrees per second, looping every 2 s.
        const double angle = glm::radians(180.0 * std::fmod(t, 2.0));
        const glm::dvec3 rotated(std::cos(angle) * offset.x + std::sin(angle) * offset.z, offset.y, -std::sin(angle) * offset.x + std::cos(angle) * offset.z);
        const glm::dvec3 want = glm::dvec3(2, 0, 0) + arm + rotated;
        const glm::dvec3 got(globe->model[3]);
        EXPECT_NEAR(glm::length(got - want), 0.0, 1e-4) << "globe at t = " << t << ": (" << got.x << ", " << got.y << ", " << got.z << "), want (" << want.x
                                                       << ", " << want.y << ", " << want.z << ")";
        EXPECT_NEAR(glm::length(glm::dvec3(light->position) - want), 0.0, 1e-4) << "light at t = " << t;
    }
}

// A scene retunes a model's materials by name: values over the model's, or another material file; a name the
// model does not have is an error naming the nearest one.
TEST_F(Gltf, SceneRetunesMaterialsByName) {
    const std::string retuned = scene("retune",
                                      "\n      file: data/models/lantern.gltf\n      materials:\n        Iron: {baseColorFactor: [0.1, 0.8, 0.1, 1.0], roughnessFactor: 0.2}\n"
                                      "        Glow: data/materials/pbr/gold_r20.material.yaml",
                                      {0, 1.5f, 4}, {0, 1, 0}, 45.0f);
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), retuned, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    bool sawIron = false, sawGlow = false;
    for (const render::RenderObject& o : (*renderer)->scene().objects()) {
        if (o.name == "asset/post") {
            sawIron = true;
            EXPECT_EQ(o.material->value("baseColorFactor"), (std::vector<float>{0.1f, 0.8f, 0.1f, 1.0f}));
            EXPECT_EQ(o.material->value("roughnessFactor"), std::vector<float>{0.2f});
            EXPECT_EQ(o.material->value("metallicFactor"), std::vector<float>{1.0f}) << "the model's own value where the scene gives none";
        }
        if (o.name == "asset/globe") {
            sawGlow = true;
            EXPECT_EQ(o.material->path(), "data/materials/pbr/gold_r20.material.yaml");
        }
    }
    EXPECT_TRUE(sawIron && sawGlow);
    const std::string wrong = scene("retune_wrong", "\n      file: data/models/lantern.gltf\n      materials: {Irn: {roughnessFactor: 0.2}}", {0, 1.5f, 4},
                                    {0, 1, 0}, 45.0f);
    auto failed = render::Renderer::create(*lib, state(), wrong, logger());
    ASSERT_FALSE(failed);
    EXPECT_NE(failed.diagnostics().str().find("has no material 'Irn' (did you mean 'Iron'?)"), std::string::npos) << failed.diagnostics().str();
    EXPECT_NE(failed.diagnostics().str().find("retune_wrong.scene.yaml:"), std::string::npos) << "the error points into the scene file";
}

// Retune values are typed by the parameter's declared type, as a material file's are (#39 case 23): a bool takes
// true/false (not 1 number, not 2), a texture takes a path (not a list), each error at the value in the scene file.
TEST_F(Gltf, RetunesAreTypedByTheDeclaredTypeOfTheParameter) {
    auto lib = freshLibrary();
    const std::string typed =
        scene("retune_typed", "\n      file: data/models/lantern.gltf\n      materials:\n        Iron: {useBaseColorTexture: true, metallicFactor: 0.5}", {0, 1.5f, 4},
              {0, 1, 0}, 45.0f);
    auto renderer = render::Renderer::create(*lib, state(), typed, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    bool sawIron = false;
    for (const render::RenderObject& o : (*renderer)->scene().objects())
        if (o.name == "asset/post") {
            sawIron = true;
            EXPECT_EQ(o.material->value("useBaseColorTexture"), std::vector<float>{1.0f});
            EXPECT_EQ(o.material->value("metallicFactor"), std::vector<float>{0.5f});
        }
    EXPECT_TRUE(sawIron);
    struct Case {
        const char* values;
        const char* message;
        int column;  // of the value, in the line `        Iron: {...}`
    };
    for (const Case& c : {Case{"{useBaseColorTexture: 2}", "expected true or false, found '2'", 37},
                          Case{"{baseColorTexture: [5]}", "expected a text value, found a list", 34},
                          Case{"{roughnessFactor: yes}", "expected a finite number, found 'yes'", 33}}) {
        const std::string wrong = scene("retune_typed_wrong", std::string("\n      file: data/models/lantern.gltf\n      materials:\n        Iron: ") + c.values,
                                        {0, 1.5f, 4}, {0, 1, 0}, 45.0f);
        auto failed = render::Renderer::create(*lib, state(), wrong, logger());
        ASSERT_FALSE(failed) << c.values;
        const std::string text = failed.diagnostics().str();
        EXPECT_NE(text.find(c.message), std::string::npos) << c.values << ": " << text;
        EXPECT_NE(text.find("retune_typed_wrong.scene.yaml:13:" + std::to_string(c.column)), std::string::npos) << c.values << ": " << text;
        EXPECT_EQ(text.find("number(s)"), std::string::npos) << "one error per value: " << text;
    }
}

// Hot reload of a model kept outside the project (its folder is watched): an edit of the .gltf rebuilds the
// scene with the new material; an edit of its texture reloads the texture in place.
TEST_F(Gltf, HotReloadOfTheModelItsBufferAndItsTexture) {
    const fs::path dir = folder() / "reload";
    fs::remove_all(dir);
    fs::create_directories(dir);
    for (const char* f : {"BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"})
        fs::copy_file(sample(std::string("BoxTextured-glTF/") + f), dir / f);
    fs::copy_file(roots().resolve("data/models/lantern.gltf"), dir / "lantern.gltf");
    const std::string scenePath = (dir / "two.scene.yaml").string();
    std::ofstream(scenePath) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\ncamera: {position: [0, 0, 3], target: [0, 0, 0], fov: 40}\n"
                                "environment: {color: [0.5, 0.5, 0.5]}\nobjects:\n  - {name: box, model: '" << (dir / "BoxTextured.gltf").string()
                             << "'}\n  - {name: lantern, model: '" << (dir / "lantern.gltf").string() << "', transform: {position: [3, 0, 0]}}\n";
    std::vector<std::string> errors;
    Logger log([&](LogLevel level, std::string_view m) {
        if (level >= LogLevel::Error) errors.emplace_back(m);
    }, LogLevel::Info);
    render::HotReloader reloader({roots(), effect::capabilitiesOf(headless().device), scenePath}, log);
    ASSERT_TRUE(reloader.load());
    const auto folders = reloader.watchFolders();
    ASSERT_NE(std::find(folders.begin(), folders.end(), fs::canonical(dir).string()), folders.end()) << "the model's folder is watched";
    auto watcher = asset::FileWatcher::create(folders);
    ASSERT_TRUE(watcher.ok()) << watcher.diagnostics().str();
    auto apply = [&] {
        const asset::FileChanges changes = (*watcher)->wait(std::chrono::milliseconds(3000));
        ASSERT_FALSE(changes.empty()) << "the watcher reported nothing";
        (void)reloader.apply(changes);
    };
    auto ironColour = [&] {
        for (const render::RenderObject& o : reloader.renderer()->scene().objects())
            if (o.name == "lantern/post") return o.material->value("baseColorFactor");
        return std::vector<float>{};
    };
    EXPECT_EQ(ironColour(), (std::vector<float>{0.25f, 0.24f, 0.23f, 1.0f}));
    // The .gltf: Iron turns red.
    std::string text = *readTextFile((dir / "lantern.gltf").string());
    const std::size_t at = text.find("0.25,");
    ASSERT_NE(at, std::string::npos);
    text.replace(at, 5, "0.9, ");
    ASSERT_TRUE(writeFileAtomically((dir / "lantern.gltf").string(), text));
    apply();
    EXPECT_TRUE(errors.empty()) << errors.front();
    ASSERT_NE(reloader.renderer(), nullptr);
    EXPECT_EQ(ironColour(), (std::vector<float>{0.9f, 0.24f, 0.23f, 1.0f}));
    // The texture: the box's face turns the new image's colour.
    const int w = 64, h = 48;
    reloader.renderer()->render({w, h});
    int rw = 0, rh = 0;
    const std::vector<float> before = reloader.renderer()->frame().readTargetFloat("hdr", rw, rh);
    asset::ImageData red = asset::ImageData::allocate(8, 8, 3, asset::PixelType::U8);
    for (int y = 0; y < 8; ++y)
        for (int x = 0; x < 8; ++x) red.setSample(x, y, 0, 1.0f);
    ASSERT_TRUE(asset::writePng((dir / "CesiumLogoFlat.png.tmp").string(), red));
    fs::rename(dir / "CesiumLogoFlat.png.tmp", dir / "CesiumLogoFlat.png");
    apply();
    reloader.renderer()->render({w, h});
    const std::vector<float> after = reloader.renderer()->frame().readTargetFloat("hdr", rw, rh);
    ASSERT_EQ(after.size(), before.size());
    const std::size_t centre = std::size_t((h / 2 * w + w / 2) * 4);
    EXPECT_GT(after[centre], 0.05f);
    EXPECT_LT(after[centre + 1], 0.02f * after[centre] + 1e-4f) << "the face shows the red image";
    EXPECT_GT(before[centre + 1], 0.05f) << "and did not before";
}

// Issue #39 case 12: a light or camera on a node of zero scale had a NaN direction; a directional one turned every PBR
// object of the scene black, a camera gave a one-colour frame. Now a warning each, a light pointing down -Z and a
// view framing the model.
TEST_F(Gltf, ALightAndACameraOnZeroScaleNodesKeepADirection) {
    const fs::path dir = folder() / "zero_scale";
    fs::create_directories(dir);
    nlohmann::json gltf = nlohmann::json::parse(*readTextFile(roots().resolve("data/models/lantern.gltf")));
    for (auto& node : gltf["nodes"])
        if (node.value("name", "") == "globe" || node.value("name", "") == "viewer") node["scale"] = {0.0, 0.0, 0.0};
    gltf["extensions"]["KHR_lights_punctual"]["lights"][0]["type"] = "directional";
    gltf["extensions"]["KHR_lights_punctual"]["lights"][0]["intensity"] = 3.0;
    std::ofstream(dir / "flat.gltf") << gltf.dump();
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), (dir / "flat.gltf").string(), logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    const Diagnostics& d = renderer.diagnostics();
    EXPECT_TRUE(d.contains("whose transform has a zero scale: it has no direction, so it points down -Z")) << d.str();
    EXPECT_TRUE(d.contains("whose transform has a zero scale (no direction): the view frames the model instead")) << d.str();
    render::Renderer& r = **renderer;
    r.render({96, 54, 0.5f});
    for (const describe::Light& l : r.scene().desc().lights) {
        EXPECT_TRUE(std::isfinite(l.direction.x) && std::isfinite(l.direction.y) && std::isfinite(l.direction.z)) << l.name;
        EXPECT_NEAR(glm::length(l.direction), 1.0f, 1e-4f) << l.name;
    }
    const describe::Camera& camera = r.scene().desc().camera;
    EXPECT_TRUE(std::isfinite(camera.target.x + camera.target.y + camera.target.z + camera.up.x + camera.up.y + camera.up.z));
    const asset::ImageData image = r.readOutput();
    std::set<std::uint32_t> colours;
    for (std::size_t i = 0; i + 3 < image.bytes.size(); i += 4)
        colours.insert(image.bytes[i] | (image.bytes[i + 1] << 8) | (image.bytes[i + 2] << 16));
    EXPECT_GT(colours.size(), 50u) << "a frame of the model, not one colour";
}

// glTF material features that land on the PBR effect's axes and state: unlit (the base colour is the
// output), alpha blend (transparent queue, no shadow), double-sided (no culling), mask (alpha-to-coverage).
TEST_F(Gltf, UnlitBlendAndDoubleSidedMaterials) {
    const fs::path dir = folder() / "extensions";
    fs::create_directories(dir);
    nlohmann::json gltf = nlohmann::json::parse(*readTextFile(roots().resolve("data/models/lantern.gltf")));
    for (auto& m : gltf["materials"]) {
        if (m["name"] == "Glow") {
            m["extensions"] = {{"KHR_materials_unlit", nlohmann::json::object()}};
            m["pbrMetallicRoughness"]["baseColorFactor"] = {0.8, 0.4, 0.2, 1.0};
        }
        if (m["name"] == "Iron") {
            m["alphaMode"] = "BLEND";
            m["doubleSided"] = true;
        }
    }
    gltf["extensionsUsed"].push_back("KHR_materials_unlit");
    std::ofstream(dir / "variant.gltf") << gltf.dump();
    const std::string scenePath = scene("variant", (dir / "variant.gltf").string() + "\n    transform: {position: [-0.4, -1.05, 1.5]}", {0, 0, 3.0f},
                                        {0, 0, 0}, 30.0f, "tests/data/pipelines/hdr_blend.pipeline.yaml");
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scenePath, logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    for (const render::RenderObject& o : (*renderer)->scene().objects()) {
        if (o.name == "asset/post") {
            EXPECT_EQ(o.queue, describe::Queue::Transparent);
            EXPECT_FALSE(o.castShadows);
            const auto* program = o.material->drawProgram(describe::PassKind::Forward);
            ASSERT_NE(program, nullptr);
            EXPECT_EQ(o.material->raster(*program, describe::PassKind::Forward).cullFace, GLenum(GL_NONE));
        }
    }
    // The globe is at (0.4, 1.2 - 0.15, 0) + (-0.4, -1.05, 1.5): in the view's centre, 1.5 m away.
    const int w = 96, h = 64;
    const auto hdr = renderTargetFloat(scenePath, "hdr", w, h);
    ASSERT_EQ(hdr.size(), std::size_t(w * h * 4));
    const PixelRays rays({0, 0, 3}, {0, 0, 0}, 30.0, w, h);
    // The pixel whose ray passes nearest the globe's centre.
    const glm::dvec3 globe(0.0, 0.0, 1.5);
    int best = 0;
    double nearest = 1e9;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec3 d = rays.direction(x, y);
            const double miss = glm::length(glm::cross(globe - glm::dvec3(0, 0, 3), d));
            if (miss < nearest) nearest = miss, best = y * w + x;
        }
    const float* p = &hdr[std::size_t(best * 4)];
    EXPECT_NEAR(p[0], 0.8f, 1e-3f);
    EXPECT_NEAR(p[1], 0.4f, 1e-3f);
    EXPECT_NEAR(p[2], 0.2f, 1e-3f);
    // Mask: opaque queue, alpha-to-coverage in the forward pass (its edges under MSAA: the Antialiasing tests),
    // none in the shadow pass, which runs the alpha test.
    for (auto& m : gltf["materials"])
        if (m["name"] == "Iron") m["alphaMode"] = "MASK";
    std::ofstream(dir / "mask.gltf") << gltf.dump();
    const std::string maskScene = scene("mask", (dir / "mask.gltf").string(), {0, 0, 3.0f}, {0, 0, 0}, 30.0f, "tests/data/pipelines/hdr_msaa.pipeline.yaml");
    auto masked = render::Renderer::create(*lib, state(), maskScene, logger());
    ASSERT_TRUE(masked) << masked.diagnostics().str();
    int checked = 0;
    for (const render::RenderObject& o : (*masked)->scene().objects())
        if (o.name == "asset/post") {
            EXPECT_EQ(o.queue, describe::Queue::Opaque);
            const auto* forward = o.material->drawProgram(describe::PassKind::Forward);
            const auto* shadow = o.material->drawProgram(describe::PassKind::Shadow);
            ASSERT_NE(forward, nullptr);
            ASSERT_NE(shadow, nullptr);
            EXPECT_TRUE(o.material->raster(*forward, describe::PassKind::Forward).alphaToCoverage);
            EXPECT_FALSE(o.material->raster(*shadow, describe::PassKind::Shadow).alphaToCoverage);
            ++checked;
        }
    EXPECT_EQ(checked, 1);
}

// What a user sees when viewing sample models directly (render model.glb): compared with references, each with
// a control that must be rejected.
TEST_F(Gltf, SampleModelsMatchGoldens) {
    struct Case {
        std::string model, golden;
    };
    const Case cases[] = {{sample("BoxTextured-glTF-Binary/BoxTextured.glb"), "gltf_box_textured"},
                          {sample("textureTransform/TextureTransformTest.gltf"), "gltf_texture_transform"},
                          {sample("ClearCoat-glTF/ClearCoatTest.gltf"), "gltf_clearcoat"},
                          {roots().resolve("data/models/lantern.gltf"), "gltf_lantern"}};
    for (const Case& c : cases) {
        const asset::ImageData image = renderScene(c.model, 240, 135, 0.5f);
        expectMatchesGolden(image, c.golden);
        const asset::ImageData later = renderScene(c.model, 240, 135, 0.5f, [](render::Renderer& r) { editCamera(r, [&](describe::Camera& c) { c.position += glm::vec3(0.05f, 0, 0); }); }, true);
        expectRejectedByGolden(later, c.golden);
    }
}

}  // namespace
}  // namespace tessera::testing
