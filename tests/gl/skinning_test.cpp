// Skinned glTF drawn by the engine against the spec's pose computed independently (tests/common/gltf_spec.hpp, in
// double precision from the document): each pixel's world position where the renderer put the surface, the
// silhouette against a CPU ray cast of the posed triangles, and the culling bounds against every posed vertex.
#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "gl_fixture.hpp"
#include "gltf_spec.hpp"
#include "pixel_rays.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 200, kHeight = 150;

struct View {
    glm::dvec3 eye, target;
    double fov = 38.0, nearPlane = 0.1, farPlane = 200.0;
};

// A view that frames `points` (the rest pose) with room to move, from in front, above and to the right.
View framing(const std::vector<glm::dvec3>& points, double room) {
    glm::dvec3 low(1e30), high(-1e30);
    for (const glm::dvec3& p : points) low = glm::min(low, p), high = glm::max(high, p);
    const glm::dvec3 centre = (low + high) * 0.5;
    const double radius = glm::length(high - low) * 0.5 * room;
    const double distance = radius / std::sin(glm::radians(38.0) * 0.5);
    return {centre + glm::normalize(glm::dvec3(0.6, 0.5, 1.0)) * distance, centre, 38.0, distance * 0.05, distance * 10.0};
}

std::string modelScene(const std::string& name, const std::string& model, const std::string& material, const View& view) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_skinning";
    fs::create_directories(folder);
    const fs::path path = folder / (name + ".scene.yaml");
    std::ofstream out(path);
    out << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
        << "camera: {position: [" << view.eye.x << ", " << view.eye.y << ", " << view.eye.z << "], target: [" << view.target.x << ", " << view.target.y << ", "
        << view.target.z << "], fov: " << view.fov << ", near: " << view.nearPlane << ", far: " << view.farPlane << "}\n"
        << "ambient: [0, 0, 0]\nenvironment: {color: [0.2, 0.2, 0.2]}\nlights: []\n"
        << "objects:\n  - name: asset\n    model:\n      file: " << model << "\n";
    if (!material.empty()) out << "      materials: {" << material << "}\n";
    return path.string();
}

const View kColumnView{{2.6, 1.6, 3.4}, {0.0, 1.0, 0.5}, 38.0, 0.1, 200.0};

// The nearest triangle the ray meets (Moller-Trumbore: its first index, the hit's distance along `dir` and barycentric
// weights), or -1. `backsOnly`: only triangles the ray meets from behind (a shadow ray from a receiver meets the
// casters' faces that face the light, the ones a shadow map with back faces culled holds).
int castRayTriangle(const glm::dvec3& origin, const glm::dvec3& dir, const std::vector<glm::dvec3>& p, const std::vector<int>& indices, glm::dvec2& uv,
                    double& distance, bool backsOnly = false) {
    distance = 1e30;
    int found = -1;
    for (std::size_t i = 0; i + 2 < indices.size(); i += 3) {
        const glm::dvec3 a = p[static_cast<std::size_t>(indices[i])], b = p[static_cast<std::size_t>(indices[i + 1])], c = p[static_cast<std::size_t>(indices[i + 2])];
        const glm::dvec3 e1 = b - a, e2 = c - a, q = glm::cross(dir, e2);
        const double det = glm::dot(e1, q);
        if (std::abs(det) < 1e-14 || (backsOnly && det > 0.0)) continue;
        const glm::dvec3 s = origin - a;
        const double u = glm::dot(s, q) / det;
        const glm::dvec3 r = glm::cross(s, e1);
        const double v = glm::dot(dir, r) / det;
        const double t = glm::dot(e2, r) / det;
        if (u < 0 || v < 0 || u + v > 1 || t <= 0 || t >= distance) continue;
        distance = t;
        found = static_cast<int>(i);
        uv = {u, v};
    }
    return found;
}

// The nearest hit of the pixel's ray with the posed triangles, or false (castRayTriangle).
bool castRay(const glm::dvec3& origin, const glm::dvec3& dir, const std::vector<glm::dvec3>& p, const std::vector<int>& indices, glm::dvec3& hit,
             bool backsOnly = false) {
    glm::dvec2 uv;
    double distance = 0.0;
    if (castRayTriangle(origin, dir, p, indices, uv, distance, backsOnly) < 0) return false;
    hit = origin + dir * distance;
    return true;
}

struct Comparison {
    double iou = 0.0;
    double worstInside = 0.0;  // metres, over pixels covered in both with every neighbour covered in both
    int covered = 0;
};

Comparison compare(const std::vector<float>& pixels, const View& view, const std::vector<glm::dvec3>& posed, const std::vector<int>& indices) {
    const PixelRays rays(view.eye, view.target, view.fov, kWidth, kHeight, view.nearPlane, view.farPlane);
    std::vector<char> cpu(kWidth * kHeight, 0), gpu(kWidth * kHeight, 0);
    std::vector<glm::dvec3> hits(kWidth * kHeight);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const int i = y * kWidth + x;
            cpu[static_cast<std::size_t>(i)] = castRay(rays.eye, rays.direction(x, y), posed, indices, hits[static_cast<std::size_t>(i)]);
            gpu[static_cast<std::size_t>(i)] = pixels[static_cast<std::size_t>(i) * 4 + 3] > 0.5f;
        }
    Comparison out;
    int both = 0, either = 0;
    for (int i = 0; i < kWidth * kHeight; ++i) {
        both += cpu[static_cast<std::size_t>(i)] && gpu[static_cast<std::size_t>(i)];
        either += cpu[static_cast<std::size_t>(i)] || gpu[static_cast<std::size_t>(i)];
    }
    out.iou = either > 0 ? double(both) / either : 0.0;
    out.covered = both;
    for (int y = 1; y + 1 < kHeight; ++y)
        for (int x = 1; x + 1 < kWidth; ++x) {
            bool inside = true;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const auto j = static_cast<std::size_t>((y + dy) * kWidth + x + dx);
                    inside = inside && cpu[j] && gpu[j];
                }
            if (!inside) continue;
            const auto i = static_cast<std::size_t>(y * kWidth + x);
            const glm::dvec3 drawn(pixels[i * 4], pixels[i * 4 + 1], pixels[i * 4 + 2]);
            out.worstInside = std::max(out.worstInside, glm::length(drawn - hits[i]));
        }
    return out;
}

class Skinning : public GlTest {
protected:
    // Renders `model` (its materials replaced by world positions) at each time and compares with the spec's pose of
    // node `node`: silhouette IoU >= 0.99, surface within 1e-4 of the model's size; and must differ from the pose
    // 20 ms later (where it moves).
    void expectSpecPose(const std::string& name, const std::string& model, const std::string& material, const std::string& node, const View* given,
                        const std::vector<double>& times) {
        const test::GltfSpec spec(model);
        const int n = spec.nodeNamed(node);
        ASSERT_GE(n, 0) << node;
        const std::vector<int> indices = spec.indices(n);
        const std::vector<glm::dvec3> rest = spec.posed(n, -1, 0.0);
        glm::dvec3 low(1e30), high(-1e30);
        for (const glm::dvec3& p : rest) low = glm::min(low, p), high = glm::max(high, p);
        const double size = glm::length(high - low);
        const View view = given ? *given : framing(rest, 1.6);
        const std::string scene = modelScene(name, model, material + ": tests/data/materials/world_position.material.yaml", view);
        for (double t : times) {
            const std::vector<float> pixels = renderTargetFloat(scene, "hdr", kWidth, kHeight, {}, static_cast<float>(t));
            ASSERT_EQ(pixels.size(), std::size_t(kWidth * kHeight * 4));
            const Comparison now = compare(pixels, view, spec.posed(n, 0, t), indices);
            std::printf("%s t = %.2f s: silhouette IoU %.4f over %d pixels, surface within %.2e of the spec's pose (model size %.3f)", name.c_str(), t, now.iou,
                        now.covered, now.worstInside, size);
            EXPECT_GE(now.iou, 0.99) << name << ": silhouette at t = " << t;
            EXPECT_GT(now.covered, 800) << name << ": the model fills part of the view at t = " << t;
            EXPECT_LT(now.worstInside, 1e-4 * size) << name << ": surface positions within 1e-4 of the model's size at t = " << t;
            const Comparison later = compare(pixels, view, spec.posed(n, 0, t + 0.02), indices);
            std::printf(" (%.2e from the pose 20 ms later)\n", later.worstInside);
            if (t > 0.0) {
                EXPECT_GT(later.worstInside, 1e-4 * size) << name << ": t = " << t << " against the pose at t + 20 ms";
            }
        }
    }
};

// The generated column: eight influences, joints beside the mesh's node, two morph targets under the joints.
TEST_F(Skinning, TheDrawnSurfaceIsTheSpecsPoseAtEveryTime) {
    expectSpecPose("column", "data/models/skinned_column.gltf", "Clay", "column", &kColumnView, {0.0, 0.35, 1.3, 1.9});
}

// Morph targets: the generated square's 100 (CUBICSPLINE weights, sparse accessors) and Khronos's cube (POSITION,
// NORMAL and TANGENT targets).
TEST_F(Skinning, MorphTargetsDrawTheSpecsShapeAtEveryTime) {
    expectSpecPose("wave", "data/models/morph_wave.gltf", "Clay", "wave", nullptr, {0.1, 0.8, 1.7});
    const test::GltfSpec cube("tests/data/models/khronos/AnimatedMorphCube/AnimatedMorphCube.gltf");
    const std::string material = cube.doc["materials"][0]["name"];
    expectSpecPose("morph_cube", "tests/data/models/khronos/AnimatedMorphCube/AnimatedMorphCube.gltf", material, cube.doc["nodes"][0]["name"], nullptr, {0.3, 1.1, 2.9});
}

TEST_F(Skinning, CullingBoundsFollowThePose) {
    const test::GltfSpec spec("data/models/skinned_column.gltf");
    const int column = spec.nodeNamed("column");
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), modelScene("bounds", "data/models/skinned_column.gltf", "", kColumnView), logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    render::Renderer& r = **renderer;
    ASSERT_EQ(r.scene().objects().size(), 1u);
    EXPECT_TRUE(r.scene().objects()[0].mesh->skinned);
    // Conservative bounds (the union of the joints' shares of the mesh, grown by the morph targets' ranges), as a
    // frame gets past its budget for exact ones: they contain every posed vertex.
    r.scene().setExactBoundsBudget(0);
    for (double t : {0.0, 0.5, 1.0, 1.6}) {
        r.render({64, 48, static_cast<float>(t)});
        const asset::Bounds b = r.scene().objects()[0].worldBounds;
        for (const glm::dvec3& p : spec.skinned(column, 0, t))
            for (int axis = 0; axis < 3; ++axis) {
                EXPECT_GE(p[axis], b.min[axis] - 1e-5) << "conservative, t = " << t;
                EXPECT_LE(p[axis], b.max[axis] + 1e-5) << "conservative, t = " << t;
            }
    }
    r.scene().setExactBoundsBudget(render::RenderScene::kExactBoundsBudget);
    // A debug view over the skinned, morphed part draws with its deformed copy (the pose, not the rest shape).
    ASSERT_TRUE(r.scene().setDebugViews(0, render::debugViewBit(render::DebugView::Wireframe)).empty());
    bool overlay = false;
    for (const render::RenderObject& o : r.scene().objects())
        if (o.debugView >= 0) {
            overlay = true;
            EXPECT_NE(o.material->path().find("#skinned+morphed"), std::string::npos) << o.material->path();
        }
    EXPECT_TRUE(overlay);
    r.render({64, 48, 0.5f});
    ASSERT_TRUE(r.scene().setDebugViews(0, 0).empty());
    for (double t : {0.0, 0.5, 1.0, 1.6}) {
        r.render({64, 48, static_cast<float>(t)});
        const asset::Bounds b = r.scene().objects()[0].worldBounds;
        glm::dvec3 low(1e30), high(-1e30);
        for (const glm::dvec3& p : spec.skinned(column, 0, t)) {
            low = glm::min(low, p), high = glm::max(high, p);
            for (int axis = 0; axis < 3; ++axis) {
                EXPECT_GE(p[axis], b.min[axis] - 1e-5) << "t = " << t;
                EXPECT_LE(p[axis], b.max[axis] + 1e-5) << "t = " << t;
            }
        }
        // Not the bind-pose box, nor one that would contain any pose: close to the posed vertices' own box.
        const double tight = glm::length(high - low), given = glm::length(glm::dvec3(b.max - b.min));
        std::printf("t = %.1f s: culling box diagonal %.3f m, the posed vertices' %.3f m\n", t, given, tight);
        EXPECT_LT(given, 1.25 * tight) << "t = " << t;
    }
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// A scene's `animation:` controls, through the renderer: speed, offset and clamp map scene time to the animation's
// (checked against the spec's sampling at the mapped time), and two animations blend by weight.
TEST_F(Skinning, SceneAnimationControls) {
    const test::GltfSpec spec("data/models/interpolation.gltf");
    const int cube = spec.nodeNamed("LINEAR translation"), slot = spec.nodeNamed("slot LINEAR translation");
    auto cubeAt = [&](const std::string& animation, double t) {
        const std::string scene = modelScene("control", "data/models/interpolation.gltf\n      animation: " + animation, "", kColumnView);
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), scene, logger());
        EXPECT_TRUE(renderer) << renderer.diagnostics().str();
        if (!renderer) return glm::dvec3(0.0);
        (*renderer)->render({32, 24, static_cast<float>(t)});
        for (const render::RenderObject& o : (*renderer)->scene().objects())
            if (o.name == "asset/LINEAR translation") return glm::dvec3(o.model[3]);
        ADD_FAILURE() << "no cube";
        return glm::dvec3(0.0);
    };
    auto expected = [&](int animation, double animationTime) { return glm::dvec3((spec.local(slot, -1, 0) * spec.local(cube, animation, animationTime))[3]); };
    // speed 2, offset 0.5: scene time 0.4 s is 1.3 s of the animation; 2 s is 4.5 s, looped to 1.5 s or clamped to 3 s.
    EXPECT_LT(glm::length(cubeAt("{name: interpolation, speed: 2, offset: 0.5}", 0.4) - expected(0, 1.3)), 1e-5);
    EXPECT_LT(glm::length(cubeAt("{name: interpolation, speed: 2, offset: 0.5}", 2.0) - expected(0, 1.5)), 1e-5);
    EXPECT_LT(glm::length(cubeAt("{name: interpolation, speed: 2, offset: 0.5, wrap: clamp}", 2.0) - expected(0, 3.0)), 1e-5);
    EXPECT_GT(glm::length(expected(0, 1.5) - expected(0, 3.0)), 0.1) << "loop and clamp differ there";
    // Blended: 3 parts interpolation, 1 part lift (which moves only this cube).
    const glm::dvec3 blended = cubeAt("[{name: interpolation, weight: 3}, {name: lift, weight: 1}]", 1.0);
    const glm::dvec3 slotAt = glm::dvec3(spec.local(slot, -1, 0)[3]);
    const glm::dvec3 want = slotAt + 0.75 * (expected(0, 1.0) - slotAt) + 0.25 * (expected(1, 1.0) - slotAt);
    EXPECT_LT(glm::length(blended - want), 1e-5) << "blended at (" << blended.x << ", " << blended.y << ", " << blended.z << ")";
    // The edit API (the timeline panel): another animation, then the rest pose.
    {
        auto lib = freshLibrary();
        auto renderer = render::Renderer::create(*lib, state(), modelScene("control_edit", "data/models/interpolation.gltf", "", kColumnView), logger());
        ASSERT_TRUE(renderer) << renderer.diagnostics().str();
        render::Renderer& r = **renderer;
        auto cubeNow = [&] {
            for (const render::RenderObject& o : r.scene().objects())
                if (o.name == "asset/LINEAR translation") return glm::dvec3(o.model[3]);
            return glm::dvec3(0.0);
        };
        r.scene().setAnimation(0, 1);
        r.render({32, 24, 1.5f});
        EXPECT_LT(glm::length(cubeNow() - expected(1, 1.5)), 1e-5) << "lift plays";
        ASSERT_EQ(r.scene().desc().objects[0].model->animations.size(), 1u);
        EXPECT_EQ(r.scene().desc().objects[0].model->animations[0].name, "lift");
        r.scene().setAnimation(0, -1);
        r.render({32, 24, 1.5f});
        EXPECT_LT(glm::length(cubeNow() - glm::dvec3((spec.local(slot, -1, 0) * spec.local(cube, -1, 0))[3])), 1e-5) << "the rest pose";
        EXPECT_FALSE(r.scene().objects()[0].animated);
    }
    // A name the file does not have is an error naming the nearest.
    const std::string wrong = modelScene("control_wrong", "data/models/interpolation.gltf\n      animation: lfit", "", kColumnView);
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), wrong, logger());
    ASSERT_FALSE(renderer);
    EXPECT_NE(renderer.diagnostics().str().find("has no animation 'lfit' (it has 2) (did you mean 'lift'?)"), std::string::npos) << renderer.diagnostics().str();
}

// A file placed three times is imported once (its warning comes once) and uploaded once (one GPU mesh per model mesh,
// shared), while each placement keeps its own pose: its own animation offset, its own joint matrices.
TEST_F(Skinning, AFilePlacedThreeTimesIsImportedOnceAndPosedThreeTimes) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_skinning";
    fs::create_directories(folder);
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("data/models/skinned_column.gltf"));
    doc["extensionsUsed"] = {"EXT_made_up"};
    const fs::path model = folder / "shared_column.gltf";
    std::ofstream(model) << doc.dump();
    const fs::path scene = folder / "shared.scene.yaml";
    {
        std::ofstream out(scene);
        out << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
            << "camera: {position: [0, 2, 12], target: [0, 1, 0]}\nambient: [0, 0, 0]\nenvironment: {color: [0.2, 0.2, 0.2]}\nlights: []\nobjects:\n";
        for (int i = 0; i < 3; ++i)
            out << "  - name: column" << i << "\n    transform: {position: [" << (i - 1) * 3 << ", 0, 0]}\n    model:\n      file: " << model.string()
                << "\n      animation: {name: \"0\", offset: " << 0.3 * i << "}\n";
    }
    auto lib = freshLibrary();
    auto renderer = render::Renderer::create(*lib, state(), scene.string(), logger());
    ASSERT_TRUE(renderer) << renderer.diagnostics().str();
    const std::string messages = renderer.diagnostics().str();
    std::size_t warnings = 0;
    for (std::size_t at = messages.find("EXT_made_up"); at != std::string::npos; at = messages.find("EXT_made_up", at + 1)) ++warnings;
    EXPECT_EQ(warnings, 1u) << messages;
    render::Renderer& r = **renderer;
    r.render({32, 24, 0.5f});
    const auto& objects = r.scene().objects();
    ASSERT_EQ(objects.size(), 3u);
    EXPECT_EQ(objects[0].mesh, objects[1].mesh);
    EXPECT_EQ(objects[0].mesh, objects[2].mesh);
    ASSERT_EQ(r.scene().models().size(), 3u);
    EXPECT_EQ(r.scene().models()[0].data, r.scene().models()[2].data) << "one import";
    // Each placement's joints: the spec's at its own time (scene time 0.5 s plus its offset), differing between them.
    const test::GltfSpec spec(model.string());
    int skinned = -1;
    for (std::size_t n = 0; n < spec.doc["nodes"].size() && skinned < 0; ++n)
        if (spec.doc["nodes"][n].contains("skin")) skinned = static_cast<int>(n);
    ASSERT_GE(skinned, 0);
    const std::vector<glm::mat4>& joints = r.scene().jointMatrices();
    const std::size_t perSkin = joints.size() / 3;
    ASSERT_GT(perSkin, 0u);
    for (int i = 0; i < 3; ++i) {
        const std::vector<glm::dmat4> want = spec.jointMatrices(skinned, 0, 0.5 + 0.3 * i);
        ASSERT_EQ(want.size(), perSkin);
        double worst = 0.0;
        for (std::size_t j = 0; j < perSkin; ++j)
            for (int c = 0; c < 4; ++c) worst = std::max(worst, glm::length(glm::dvec4(joints[objects[static_cast<std::size_t>(i)].firstJoint + j][c]) - want[j][c]));
        EXPECT_LT(worst, 1e-4) << "placement " << i;
    }
    double apart = 0.0;
    for (int c = 0; c < 4; ++c) apart = std::max(apart, glm::length(glm::dvec4(joints[objects[0].firstJoint + perSkin - 1][c] - joints[objects[1].firstJoint + perSkin - 1][c])));
    EXPECT_GT(apart, 1e-3) << "offsets pose the placements differently";
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// A skinned and morphed caster's shadow on a floor, against a ray cast of the spec's pose (the column is an open
// tube: like the shadow map, the ray cast counts the faces that face the light, as the material culls back faces): every floor pixel whose
// 5 x 5 neighbourhood is all lit or all shadowed in the ray cast must be lit or dark in the render (lit: within 10 %
// of the floor's lit radiance; dark: below a tenth of it). The same ray cast of the rest pose must disagree.
TEST_F(Skinning, PosedCasterShadowMatchesARayCastOfThePose) {
    const test::GltfSpec spec("data/models/skinned_column.gltf");
    const int column = spec.nodeNamed("column");
    const std::vector<int> indices = spec.indices(column);
    const View view{{0.8, 3.2, 3.0}, {-1.2, 0.0, -0.2}, 55.0, 0.1, 200.0};
    const glm::dvec3 toLight = glm::normalize(glm::dvec3(0.9, 0.5, 0.35));
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_skinning";
    fs::create_directories(folder);
    const fs::path path = folder / "shadow.scene.yaml";
    {
        std::ofstream out(path);
        out << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
            << "camera: {position: [" << view.eye.x << ", " << view.eye.y << ", " << view.eye.z << "], target: [" << view.target.x << ", " << view.target.y << ", "
            << view.target.z << "], fov: " << view.fov << "}\nambient: [0, 0, 0]\nenvironment: {color: [0, 0, 0]}\n"
            << "lights:\n  - {name: sun, type: directional, direction: [" << -toLight.x << ", " << -toLight.y << ", " << -toLight.z
            << "], power: 1.0, shadow: {size: 2048, pcf_radius: 1}}\n"
            << "objects:\n  - {name: floor, mesh: {type: box, size: [8, 0.2, 8]}, material: tests/data/materials/matte.material.yaml, transform: {position: [0, -0.1, 0]}}\n"
            << "  - name: column\n    model: data/models/skinned_column.gltf\n";
    }
    const double t = 1.3;
    const std::vector<float> pixels = renderTargetFloat(path.string(), "hdr", kWidth, kHeight, {}, static_cast<float>(t));
    ASSERT_EQ(pixels.size(), std::size_t(kWidth * kHeight * 4));
    const PixelRays rays(view.eye, view.target, view.fov, kWidth, kHeight, view.nearPlane, view.farPlane);
    // Ray cast: 0 not floor (the column, or nothing), 1 lit floor, 2 shadowed floor.
    auto classify = [&](const std::vector<glm::dvec3>& posed) {
        std::vector<int> out(kWidth * kHeight, 0);
        for (int y = 0; y < kHeight; ++y)
            for (int x = 0; x < kWidth; ++x) {
                const glm::dvec3 dir = rays.direction(x, y);
                glm::dvec3 floorHit;
                if (!rays.hitPlane(x, y, {0, 1, 0}, 0.0, floorHit) || std::abs(floorHit.x) > 3.9 || std::abs(floorHit.z) > 3.9) continue;
                glm::dvec3 casterHit;
                if (castRay(rays.eye, dir, posed, indices, casterHit) && glm::length(casterHit - rays.eye) < glm::length(floorHit - rays.eye)) continue;
                glm::dvec3 blocker;
                out[static_cast<std::size_t>(y * kWidth + x)] = castRay(floorHit + toLight * 1e-6, toLight, posed, indices, blocker, true) ? 2 : 1;
            }
        return out;
    };
    const std::vector<int> posed = classify(spec.skinned(column, 0, t));
    const std::vector<int> rest = classify(spec.skinned(column, -1, 0.0));
    // The floor's lit radiance: the brightest floor pixels (a directional light on a flat floor is uniform).
    std::vector<float> lit;
    for (std::size_t i = 0; i < posed.size(); ++i)
        if (posed[i] == 1) lit.push_back(0.2126f * pixels[i * 4] + 0.7152f * pixels[i * 4 + 1] + 0.0722f * pixels[i * 4 + 2]);
    ASSERT_GT(lit.size(), 1000u);
    std::nth_element(lit.begin(), lit.begin() + static_cast<std::ptrdiff_t>(lit.size() / 2), lit.end());
    const float level = lit[lit.size() / 2];
    ASSERT_GT(level, 0.05f);
    auto wrongAgainst = [&](const std::vector<int>& truth, int& compared, int& shadowed) {
        int wrong = 0;
        compared = shadowed = 0;
        for (int y = 2; y + 2 < kHeight; ++y)
            for (int x = 2; x + 2 < kWidth; ++x) {
                const int c = truth[static_cast<std::size_t>(y * kWidth + x)];
                if (c == 0) continue;
                bool uniform = true;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) uniform = uniform && truth[static_cast<std::size_t>((y + dy) * kWidth + x + dx)] == c;
                if (!uniform) continue;
                const std::size_t i = static_cast<std::size_t>(y * kWidth + x);
                const float v = 0.2126f * pixels[i * 4] + 0.7152f * pixels[i * 4 + 1] + 0.0722f * pixels[i * 4 + 2];
                ++compared;
                shadowed += c == 2;
                const bool ok = c == 1 ? std::abs(v - level) <= 0.1f * level : v < 0.1f * level;
                wrong += !ok;
                if (!ok && &truth == &posed) std::printf("  wrong at (%d, %d): %s in the ray cast, %.4f (lit %.4f)\n", x, y, c == 1 ? "lit" : "shadowed", v, level);
            }
        return wrong;
    };
    int compared = 0, shadowed = 0;
    const int wrong = wrongAgainst(posed, compared, shadowed);
    int restCompared = 0, restShadowed = 0;
    const int restWrong = wrongAgainst(rest, restCompared, restShadowed);
    asset::ImageData picture = asset::ImageData::allocate(kWidth, kHeight, 3, asset::PixelType::U8);
    for (int y = 0; y < kHeight; ++y)
        for (int x = 0; x < kWidth; ++x) {
            const std::size_t i = static_cast<std::size_t>(y * kWidth + x);
            const float v = std::clamp(0.2126f * pixels[i * 4] + 0.7152f * pixels[i * 4 + 1] + 0.0722f * pixels[i * 4 + 2], 0.0f, 1.0f);
            picture.setSample(x, y, 0, v);
            picture.setSample(x, y, 1, posed[i] == 2 ? 1.0f : v);
            picture.setSample(x, y, 2, v);
        }
    writeArtifact(picture, "skinning/posed_shadow");  // green where the ray cast puts the shadow
    std::printf("posed caster: %d floor pixels compared (%d in its shadow), %d wrong; against the rest pose's shadow %d of %d wrong\n", compared, shadowed, wrong,
                restWrong, restCompared);
    EXPECT_GT(shadowed, 80) << "the shadow falls on the floor in view";
    EXPECT_EQ(wrong, 0);
    EXPECT_GT(restWrong, 100) << "the rest pose's shadow is elsewhere";
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// Shading normals of the skinned, morphed column against the spec's (the blended joint matrix's inverse transpose on
// the morphed normal, interpolated across the hit triangle as the rasteriser does): within 0.1 degree.
TEST_F(Skinning, NormalsFollowTheSpecsPose) {
    const test::GltfSpec spec("data/models/skinned_column.gltf");
    const int column = spec.nodeNamed("column");
    const std::vector<int> indices = spec.indices(column);
    const std::string scene = modelScene("column_normals", "data/models/skinned_column.gltf", "Clay: tests/data/materials/world_normal.material.yaml", kColumnView);
    const PixelRays rays(kColumnView.eye, kColumnView.target, kColumnView.fov, kWidth, kHeight, kColumnView.nearPlane, kColumnView.farPlane);
    for (double t : {0.35, 1.3}) {
        const std::vector<float> pixels = renderTargetFloat(scene, "hdr", kWidth, kHeight, {}, static_cast<float>(t));
        ASSERT_EQ(pixels.size(), std::size_t(kWidth * kHeight * 4));
        const std::vector<glm::dvec3> posed = spec.skinned(column, 0, t);
        const std::vector<glm::dvec3> normals = spec.skinnedNormals(column, 0, t);
        const std::vector<glm::dvec3> later = spec.skinnedNormals(column, 0, t + 0.02);
        double worst = 0.0, worstLater = 0.0;
        int compared = 0;
        for (int y = 2; y + 2 < kHeight; y += 1)
            for (int x = 2; x + 2 < kWidth; x += 1) {
                const std::size_t i = static_cast<std::size_t>(y * kWidth + x);
                if (pixels[i * 4 + 3] < 0.5f) continue;
                // Away from the silhouette: every neighbour within 2 px covered too.
                bool inside = true;
                for (int dy = -2; dy <= 2; ++dy)
                    for (int dx = -2; dx <= 2; ++dx) inside = inside && pixels[static_cast<std::size_t>((y + dy) * kWidth + x + dx) * 4 + 3] > 0.5f;
                if (!inside) continue;
                glm::dvec2 uv;
                double distance = 0.0;
                const int tri = castRayTriangle(rays.eye, rays.direction(x, y), posed, indices, uv, distance);
                if (tri < 0) continue;
                auto at = [&](const std::vector<glm::dvec3>& n) {
                    return glm::normalize((1.0 - uv.x - uv.y) * n[static_cast<std::size_t>(indices[static_cast<std::size_t>(tri)])] +
                                          uv.x * n[static_cast<std::size_t>(indices[static_cast<std::size_t>(tri) + 1])] +
                                          uv.y * n[static_cast<std::size_t>(indices[static_cast<std::size_t>(tri) + 2])]);
                };
                const glm::dvec3 drawn = glm::normalize(glm::dvec3(pixels[i * 4], pixels[i * 4 + 1], pixels[i * 4 + 2]));
                worst = std::max(worst, glm::degrees(std::acos(std::min(1.0, glm::dot(drawn, at(normals))))));
                worstLater = std::max(worstLater, glm::degrees(std::acos(std::min(1.0, glm::dot(drawn, at(later))))));
                ++compared;
            }
        std::printf("column normals at t = %.2f s: %d pixels, within %.4f degrees of the spec's (%.3f degrees from the pose 20 ms later)\n", t, compared, worst,
                    worstLater);
        EXPECT_GT(compared, 500);
        EXPECT_LT(worst, 0.1) << "t = " << t;
        EXPECT_GT(worstLater, 0.1) << "must differ: the pose 20 ms later";
    }
}

}  // namespace
}  // namespace tessera::testing

namespace tessera::testing {
namespace {

// A material file that a skinned part draws with is edited on disk: its skinned copy is made again from it (in place,
// still deforming), and an edit of the base reaches the copies through deformedCopies.
TEST_F(Skinning, AReloadedMaterialRemakesItsDeformedCopies) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_skinning";
    fs::create_directories(folder);
    const fs::path file = folder / "skin_paint.material.yaml";
    auto write = [&](float red) {
        std::ofstream(file) << "schema: material/1\neffect: data/effects/pbr.effect.yaml\nparameters:\n  baseColorFactor: [" << red << ", 0.3, 0.4, 1.0]\n";
    };
    write(0.2f);
    auto lib = freshLibrary();
    auto base = lib->material(file.string());
    ASSERT_TRUE(base) << base.diagnostics().str();
    auto copy = lib->deformedMaterial(**base, true, false);
    ASSERT_TRUE(copy) << copy.diagnostics().str();
    effect::Material* skinned = *copy;
    EXPECT_FLOAT_EQ(skinned->value("baseColorFactor").at(0), 0.2f);
    EXPECT_EQ(effect::Library::baseKey(skinned->path()), (*base)->path());
    ASSERT_EQ(lib->deformedCopies((*base)->path()).size(), 1u);
    EXPECT_EQ(lib->deformedCopies((*base)->path())[0], skinned);
    write(0.9f);
    const Diagnostics d = lib->reloadMaterial(file.string());
    EXPECT_FALSE(d.hasErrors()) << d.str();
    EXPECT_FLOAT_EQ(skinned->value("baseColorFactor").at(0), 0.9f) << "the copy follows the file";
    bool deforms = false;
    for (const describe::Define& s : skinned->switches()) deforms = deforms || s.name == "TESSERA_SKINNED";
    EXPECT_TRUE(deforms) << "and still skins";
}

}  // namespace
}  // namespace tessera::testing
