// The render world (#16): per-view culling at the frustum's edge, casters culled from the camera still casting,
// instanced batches equal to one draw per object, only changed object blocks uploaded, and the solid builtin
// textures sampled nearest; the plane culling test against the eight-corner one.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "scene_gen.hpp"
#include "tessera/render/blocks.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

class RenderWorld : public GlTest {
protected:
    static constexpr int kWidth = 320, kHeight = 180;

    std::string writeScene(const std::string& name, const std::string& text) {
        const fs::path dir = fs::temp_directory_path() / "tessera_render_world_test";
        fs::create_directories(dir);
        const fs::path path = dir / name;
        std::ofstream(path) << text;
        return path.string();
    }

    std::unique_ptr<render::Renderer> load(const std::string& scene) {
        if (!mLibrary) mLibrary = freshLibrary();
        auto renderer = render::Renderer::create(*mLibrary, state(), scene, logger());
        EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
        return renderer ? renderer.take() : nullptr;
    }

    static const render::PassCounters* counters(const render::Renderer& r, const std::string& pass) {
        for (const auto& c : r.frame().counters())
            if (c.pass == pass) return &c;
        return nullptr;
    }

    static std::vector<float> hdr(render::Renderer& r) {
        int w = 0, h = 0;
        return r.frame().readTargetFloat("hdr", w, h);
    }

    std::unique_ptr<effect::Library> mLibrary;
};

// A camera on +z looking at the origin; two thin boxes on the z = 0 plane, one whose left edge lies 5 cm inside
// the right edge of the view, one 5 cm outside it.
std::string edgeScene(float insideX, float outsideX) {
    char text[2048];
    std::snprintf(text, sizeof text,
                  "schema: scene/1\n"
                  "pipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                  "camera: {position: [0, 0, 10], target: [0, 0, 0], fov: 40, near: 0.1, far: 50}\n"
                  "ambient: [0.2, 0.2, 0.2]\n"
                  "lights:\n"
                  "  - {name: key, type: directional, direction: [0, 0, -1], color: [1, 1, 1], power: 1}\n"
                  "objects:\n"
                  "  - {name: inside, mesh: {type: box, size: [1, 1, 0.02]}, material: data/materials/white_plastic.material.yaml,"
                  " transform: {position: [%.6f, 0, 0]}}\n"
                  "  - {name: outside, mesh: {type: box, size: [1, 1, 0.02]}, material: data/materials/white_plastic.material.yaml,"
                  " transform: {position: [%.6f, 0, 0]}}\n",
                  static_cast<double>(insideX), static_cast<double>(outsideX));
    return text;
}

// The culling test by planes (what collect() uses) against the 8 transformed corners (boundsTouch), for boxes of
// every size around and behind perspective and orthographic views, many of them straddling a plane: the same
// answer for all but boxes within rounding of a plane, and there the planes keep the box (conservative).
TEST(ViewFrustum, AgreesWithTheEightCornerTest) {
    std::mt19937 random(7);
    std::uniform_real_distribution<float> unit(-1.0f, 1.0f);
    const glm::mat4 views[] = {glm::perspective(glm::radians(50.0f), 16.0f / 9.0f, 0.1f, 400.0f) * glm::lookAt(glm::vec3(3, 4, 5), glm::vec3(0), glm::vec3(0, 1, 0)),
                               glm::ortho(-10.0f, 10.0f, -6.0f, 6.0f, 0.5f, 60.0f) * glm::lookAt(glm::vec3(0, 30, 0.1f), glm::vec3(0), glm::vec3(0, 1, 0)),
                               glm::perspective(glm::radians(90.0f), 1.0f, 0.05f, 20.0f) * glm::lookAt(glm::vec3(0), glm::vec3(1, 0, 0), glm::vec3(0, -1, 0))};
    int inside = 0, outside = 0, disagree = 0, planesKeepMore = 0;
    for (const glm::mat4& vp : views) {
        const render::ViewFrustum frustum(vp);
        for (int i = 0; i < 20000; ++i) {
            const glm::vec3 centre = glm::vec3(unit(random), unit(random), unit(random)) * 40.0f;
            const glm::vec3 half = glm::abs(glm::vec3(unit(random), unit(random), unit(random))) * (i % 2 ? 0.5f : 8.0f);
            const asset::Bounds b{centre - half, centre + half};
            const bool corners = render::boundsTouch(vp, b), planes = frustum.touches(b);
            (corners ? inside : outside) += 1;
            if (corners != planes) {
                ++disagree;
                planesKeepMore += planes;
            }
        }
    }
    std::printf("frustum: %d boxes touch, %d do not; the plane test disagrees on %d (keeps %d of them)\n", inside, outside, disagree, planesKeepMore);
    EXPECT_GT(inside, 5000);
    EXPECT_GT(outside, 5000);
    EXPECT_LE(disagree, 3);
}

TEST_F(RenderWorld, AnObjectJustInsideTheFrustumIsDrawnAndOneJustOutsideIsNot) {
    // Half the view's width at distance 10 (the boxes' front faces are 1 cm nearer: 9.99 m).
    const float edge = std::tan(glm::radians(20.0f)) * 9.99f * static_cast<float>(kWidth) / static_cast<float>(kHeight);
    const std::string scene = writeScene("edge.scene.yaml", edgeScene(edge - 0.05f + 0.5f, edge + 0.05f + 0.5f));
    auto r = load(scene);
    ASSERT_TRUE(r);
    r->render({kWidth, kHeight});
    const render::PassCounters* opaque = counters(*r, "opaque");
    ASSERT_NE(opaque, nullptr);
    EXPECT_EQ(opaque->candidates, 2);
    EXPECT_EQ(opaque->culled, 1) << "the box 5 cm outside the view is culled";
    EXPECT_EQ(opaque->drawn, 1);
    const std::vector<float> culled = hdr(*r);

    // Its pixels: the inside box shows in the rightmost column at mid height (5 cm is ~1.3 px here); the
    // background does not reach that brightness.
    const std::size_t right = (static_cast<std::size_t>(kHeight / 2) * kWidth + (kWidth - 1)) * 4;
    ASSERT_GT(culled.size(), right);
    EXPECT_GT(culled[right], 0.25f) << "the box just inside the frustum was not drawn";

    // Nothing visible was lost: with culling off both are drawn and the image is the same.
    r->scene().setCulling(false);
    r->render({kWidth, kHeight});
    EXPECT_EQ(counters(*r, "opaque")->drawn, 2);
    EXPECT_EQ(culled, hdr(*r)) << "culling changed the image";

    // Moved 10 cm left, the outside box enters the view and is drawn.
    r->scene().setCulling(true);
    r->scene().setTransform(1, describe::Transform{.position = glm::vec3(edge - 0.05f + 0.5f, 0.0f, 0.0f)});
    r->render({kWidth, kHeight});
    EXPECT_EQ(counters(*r, "opaque")->culled, 0);
}

TEST_F(RenderWorld, CastersCulledFromTheCameraStillCastIntoTheShadowViewsThatSeeThem) {
    // The occluder hangs far above the camera's view; the sun straight above puts its shadow in the middle of it.
    const std::string scene = writeScene("offscreen_caster.scene.yaml",
                                         "schema: scene/1\n"
                                         "pipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                                         "camera: {position: [0, 3, 6], target: [0, 0, -1], fov: 40, near: 0.1, far: 60}\n"
                                         "ambient: [0.1, 0.1, 0.1]\n"
                                         "lights:\n"
                                         "  - {name: sun, type: directional, direction: [0, -1, 0], color: [1, 1, 1], power: 2,"
                                         " shadow: {size: 512, depth_bias: 0.01, pcf_radius: 1}}\n"
                                         "  - {name: bulb, type: point, position: [0, 9, -2], color: [1, 1, 1], power: 0.5, range: 30,"
                                         " attenuation: [1, 0, 0], shadow: {size: 256, depth_bias: 0.01}}\n"
                                         "objects:\n"
                                         "  - {name: floor, mesh: {type: box, size: [30, 0.2, 30]}, material: data/materials/white_plastic.material.yaml,"
                                         " transform: {position: [0, -0.1, 0]}}\n"
                                         "  - {name: occluder, mesh: {type: box, size: [2, 0.4, 2]}, material: data/materials/white_plastic.material.yaml,"
                                         " transform: {position: [0, 8, -2]}}\n");
    auto r = load(scene);
    ASSERT_TRUE(r);
    r->render({kWidth, kHeight});
    const render::PassCounters* opaque = counters(*r, "opaque");
    ASSERT_NE(opaque, nullptr);
    EXPECT_EQ(opaque->culled, 1) << "the occluder is outside the camera's view";
    const render::PassCounters* sun = counters(*r, "shadow sun");
    ASSERT_NE(sun, nullptr);
    EXPECT_EQ(sun->culled, 0) << "the sun's view sees the occluder";
    EXPECT_EQ(sun->drawn, 2);
    const render::PassCounters* bulb = counters(*r, "shadow bulb");
    ASSERT_NE(bulb, nullptr);
    EXPECT_GE(bulb->drawn, 2) << "the bulb's cube faces see floor and occluder";

    // Under the occluder (world (0, 0, -2)) only ambient and the bulb's light arrive: far darker than beside it.
    const describe::Camera& c = r->scene().desc().camera;
    const glm::mat4 viewProjection = c.projection(static_cast<float>(kWidth) / kHeight) * c.view();
    auto at = [&](const std::vector<float>& image, glm::vec3 world) {
        const glm::vec4 p = viewProjection * glm::vec4(world, 1.0f);
        const int x = static_cast<int>((p.x / p.w * 0.5f + 0.5f) * kWidth), y = static_cast<int>((0.5f - p.y / p.w * 0.5f) * kHeight);
        return image[(static_cast<std::size_t>(y) * kWidth + static_cast<std::size_t>(x)) * 4];
    };
    const std::vector<float> image = hdr(*r);
    const float under = at(image, {0.0f, 0.0f, -2.0f}), beside = at(image, {3.0f, 0.0f, -2.0f});
    EXPECT_LT(under, 0.5f * beside) << "under " << under << ", beside " << beside;

    // The control: without the occluder's shadow the same pixel is lit.
    r->scene().setCastShadows(1, false);
    r->render({kWidth, kHeight});
    EXPECT_GT(at(hdr(*r), {0.0f, 0.0f, -2.0f}), 0.8f * beside);
}

TEST_F(RenderWorld, InstancedBatchesDrawTheSameImageAsOneDrawPerObject) {
    tools::SceneGenOptions options;
    options.objects = 300;
    options.layout = tools::SceneGenOptions::Layout::Scatter;
    options.pipeline = "tests/data/pipelines/hdr.pipeline.yaml";
    const std::string scene = writeScene("instanced.scene.yaml", tools::generateScene(options));
    auto r = load(scene);
    ASSERT_TRUE(r);
    r->render({kWidth, kHeight});
    const std::vector<float> instanced = hdr(*r);
    const render::PassCounters batched = *counters(*r, "opaque");
    EXPECT_GT(batched.drawn, 100);
    EXPECT_LT(batched.draws, 10) << "2 meshes x 3 materials (+ the ground) should make a handful of batches";

    r->scene().setInstancing(false);
    r->scene().invalidateShadows();  // the shadow maps drawn one by one too
    r->render({kWidth, kHeight});
    const render::PassCounters single = *counters(*r, "opaque");
    EXPECT_EQ(single.draws, single.drawn);
    EXPECT_EQ(single.drawn, batched.drawn);
    const std::vector<float> oneByOne = hdr(*r);
    ASSERT_EQ(instanced.size(), oneByOne.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < instanced.size(); ++i) differing += instanced[i] != oneByOne[i];
    EXPECT_EQ(differing, 0u) << "instanced and one-by-one paths differ";
    // The scene is not empty: objects cover a good part of the view.
    std::size_t lit = 0;
    for (std::size_t i = 0; i < instanced.size(); i += 4) lit += instanced[i] > 0.3f;
    EXPECT_GT(lit, instanced.size() / 40);
}

TEST_F(RenderWorld, GpuCullingDrawsExactlyWhatTheCpuPathDraws) {
    tools::SceneGenOptions options;
    options.objects = 600;
    options.layout = tools::SceneGenOptions::Layout::Scatter;
    options.view = tools::SceneGenOptions::View::Inside;  // about half the objects outside the view
    options.pipeline = "tests/data/pipelines/hdr.pipeline.yaml";
    auto r = load(writeScene("gpu_cull.scene.yaml", tools::generateScene(options)));
    ASSERT_TRUE(r);
    ASSERT_TRUE(r->scene().gpuCullingAvailable());
    r->render({kWidth, kHeight});
    const render::PassCounters cpu = *counters(*r, "opaque");
    const std::vector<float> cpuImage = hdr(*r);
    EXPECT_GT(cpu.culled, 100);
    EXPECT_GT(cpu.drawn, 100);

    ASSERT_TRUE(r->scene().setGpuCulling(true));
    r->scene().invalidateShadows();  // the shadow views culled on the GPU too
    r->render({kWidth, kHeight});
    (void)r->resolvedCounters();
    const render::PassCounters gpu = *counters(*r, "opaque");
    EXPECT_FALSE(gpu.gpuCommands.empty()) << "the opaque list went through the compute pass";
    EXPECT_EQ(gpu.candidates, cpu.candidates);
    EXPECT_EQ(gpu.culled, cpu.culled) << "the GPU's frustum test disagrees with the CPU's";
    EXPECT_EQ(gpu.draws, cpu.draws);
    const render::PassCounters* sun = counters(*r, "shadow sun");
    ASSERT_NE(sun, nullptr);
    EXPECT_FALSE(sun->gpuCommands.empty());
    const std::vector<float> gpuImage = hdr(*r);
    ASSERT_EQ(cpuImage.size(), gpuImage.size());
    std::size_t differing = 0;
    for (std::size_t i = 0; i < cpuImage.size(); ++i) differing += cpuImage[i] != gpuImage[i];
    EXPECT_EQ(differing, 0u) << "GPU-driven and CPU paths draw different images";
}

// Levels of detail (asset::buildLods): with lod_pixel_error 1 the far spheres of a field (seen from inside it) are
// drawn at coarser levels, the nearest whole, and the frame stays close to the one of full meshes; a much larger
// allowance moves it further (the control that the comparison can tell levels apart).
TEST_F(RenderWorld, LevelsOfDetailThinFarObjectsAndLeaveNearOnesWhole) {
    tools::SceneGenOptions options;
    options.objects = 400;
    options.meshes = 1;  // spheres of 224 triangles: levels of 112 and 56
    options.view = tools::SceneGenOptions::View::Inside;  // near spheres large on screen, far ones a few pixels
    options.pipeline = "tests/data/pipelines/hdr.pipeline.yaml";
    auto r = load(writeScene("lod.scene.yaml", tools::generateScene(options)));
    ASSERT_TRUE(r);
    const auto frame = [&](float pixels, long long& triangles) {
        r->frame().setLodPixelError(pixels);
        r->scene().invalidateShadows();
        r->render({kWidth, kHeight});
        triangles = counters(*r, "opaque")->triangles;
        return hdr(*r);
    };
    long long whole = 0, leveled = 0, coarse = 0;
    const std::vector<float> full = frame(0.0f, whole);
    const std::vector<float> onePixel = frame(1.0f, leveled);
    const std::vector<float> sixteen = frame(16.0f, coarse);
    EXPECT_LT(leveled * 10, whole * 8) << leveled << " of " << whole << " triangles";
    EXPECT_LT(coarse, leveled);
    // The nearest sphere whole, the farthest thinned (the render world's choice, seen from the camera).
    const glm::vec3 eye = r->scene().desc().camera.position;
    const render::RenderObject *nearest = nullptr, *farthest = nullptr;
    for (const render::RenderObject& o : r->scene().objects()) {
        if (o.mesh->lods.size() < 2) continue;
        const float d = glm::length((o.worldBounds.min + o.worldBounds.max) * 0.5f - eye);
        if (!nearest || d < glm::length((nearest->worldBounds.min + nearest->worldBounds.max) * 0.5f - eye)) nearest = &o;
        if (!farthest || d > glm::length((farthest->worldBounds.min + farthest->worldBounds.max) * 0.5f - eye)) farthest = &o;
    }
    ASSERT_TRUE(nearest && farthest);
    r->frame().setLodPixelError(1.0f);
    r->render({kWidth, kHeight});
    EXPECT_EQ(r->scene().world().lodOf(*nearest, eye), 0);
    EXPECT_GT(r->scene().world().lodOf(*farthest, eye), 0);
    const auto psnr = [](const std::vector<float>& a, const std::vector<float>& b) {
        double sum = 0.0;
        for (std::size_t i = 0; i < a.size(); ++i) {
            const double e = std::clamp(double(a[i]), 0.0, 1.0) - std::clamp(double(b[i]), 0.0, 1.0);
            sum += e * e;
        }
        return 10.0 * std::log10(1.0 / std::max(sum / double(a.size()), 1e-12));
    };
    ASSERT_EQ(full.size(), onePixel.size());
    const double fine = psnr(full, onePixel), rough = psnr(full, sixteen);
    std::printf("levels of detail: %lld / %lld / %lld triangles (whole, 1 px, 16 px), PSNR against whole %.1f dB (1 px) %.1f dB (16 px)\n", whole,
                leveled, coarse, fine, rough);
    // Measured here: 26.4 dB (1 px: coarser spheres shade a little differently, their shadows move by their error)
    // and 19.4 dB (16 px). An index range off by one level's offset draws garbage far below either.
    EXPECT_GT(fine, 24.0);
    EXPECT_LT(rough, fine - 3.0);
}

TEST_F(RenderWorld, MovingOneObjectUploadsOneBlock) {
    tools::SceneGenOptions options;
    options.objects = 50;
    options.pipeline = "tests/data/pipelines/hdr.pipeline.yaml";
    auto r = load(writeScene("upload.scene.yaml", tools::generateScene(options)));
    ASSERT_TRUE(r);
    r->render({kWidth, kHeight});
    EXPECT_EQ(r->scene().world().bytesUploaded(), r->scene().objects().size() * sizeof(render::ObjectBlock)) << "the first frame writes every block";
    r->render({kWidth, kHeight});
    EXPECT_EQ(r->scene().world().bytesUploaded(), 0u) << "nothing moved";
    const std::vector<float> before = hdr(*r);

    const render::RenderObject& moved = r->scene().objects()[7];
    ASSERT_EQ(moved.object, 7);
    const glm::vec3 oldCentre = (moved.worldBounds.min + moved.worldBounds.max) * 0.5f;
    editTransform(*r, 7, [](describe::Transform& t) { t.position.y += 0.8f; });
    r->render({kWidth, kHeight});
    EXPECT_EQ(r->scene().world().bytesUploaded(), sizeof(render::ObjectBlock)) << "one object moved: one block";
    const glm::vec3 newCentre = (moved.worldBounds.min + moved.worldBounds.max) * 0.5f;
    EXPECT_NEAR(newCentre.y - oldCentre.y, 0.8f, 1e-4f) << "its bounds follow its transform";
    EXPECT_NE(before, hdr(*r)) << "the moved object shows where it went";
    EXPECT_TRUE(moved.moved);
    r->render({kWidth, kHeight});
    EXPECT_EQ(r->scene().world().bytesUploaded(), sizeof(render::ObjectBlock)) << "the frame after: its block again, its motion back to still";
    EXPECT_FALSE(moved.moved);
    r->render({kWidth, kHeight});
    EXPECT_EQ(r->scene().world().bytesUploaded(), 0u);
}

TEST_F(RenderWorld, SolidBuiltinTexturesAreSampledNearestAndFilesAsDeclared) {
    mLibrary = freshLibrary();
    auto material = mLibrary->material("data/materials/stone.material.yaml");  // colour and normal maps from files, AO and roughness builtin
    ASSERT_TRUE(material.ok()) << material.diagnostics().str();
    state().invalidate();
    (*material)->bind(state());
    auto samplerAt = [](int unit) {
        glActiveTexture(static_cast<GLenum>(GL_TEXTURE0 + unit));
        GLint sampler = 0;
        glGetIntegerv(GL_SAMPLER_BINDING, &sampler);
        GLint minFilter = 0;
        glGetSamplerParameteriv(static_cast<GLuint>(sampler), GL_TEXTURE_MIN_FILTER, &minFilter);
        return minFilter;
    };
    int checked = 0;
    for (const effect::ParameterSlot& slot : (*material)->effect().slots()) {
        if (slot.textureUnit < 0) continue;
        const GLint filter = samplerAt(slot.textureUnit);
        if (slot.name == "colorMap" || slot.name == "normalMap") {
            EXPECT_EQ(filter, GL_LINEAR_MIPMAP_LINEAR) << slot.name;
        }
        if (slot.name == "aoMap" || slot.name == "roughnessMap") {
            EXPECT_EQ(filter, GL_NEAREST) << slot.name << " is a solid builtin";
        }
        ++checked;
    }
    EXPECT_EQ(checked, 4);
    glActiveTexture(GL_TEXTURE0);
    state().invalidate();
}

TEST_F(RenderWorld, SetMaterialChangesEveryPartOfAnObjectOrNothing) {
    // The edit API's material: the temple's pastry (a model of several parts) drawn with one material, the island (a
    // patch grid) refused a flat material with nothing changed.
    const std::string scene = writeScene("materials.scene.yaml",
                                         "schema: scene/1\n"
                                         "pipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                                         "camera: {position: [0, 1.5, 4], target: [0, 0.5, 0], fov: 40, near: 0.1, far: 50}\n"
                                         "ambient: [0.2, 0.2, 0.2]\n"
                                         "lights:\n"
                                         "  - {name: key, type: directional, direction: [0.3, -1, -0.5], color: [1, 1, 1], power: 2}\n"
                                         "objects:\n"
                                         "  - {name: island, mesh: {type: patch_grid, size: [8, 8], cells: [2, 2]}, material: data/materials/island.material.yaml,"
                                         " transform: {position: [0, -40, 0]}}\n"
                                         "  - {name: pastry, mesh: {type: model, file: data/models/pastry.obj}, material: data/materials/pastry.material.yaml,"
                                         " transform: {position: [0, 0.5, 0], scale: 1.3}}\n");
    auto r = load(scene);
    ASSERT_TRUE(r);
    const auto& objects = r->scene().desc().objects;
    std::size_t pastry = objects.size(), terrain = objects.size();
    for (std::size_t i = 0; i < objects.size(); ++i) {
        if (objects[i].name == "pastry") pastry = i;
        if (objects[i].name == "island") terrain = i;
    }
    ASSERT_LT(pastry, objects.size());
    ASSERT_LT(terrain, objects.size());
    auto stone = mLibrary->material("data/materials/stone.material.yaml");
    ASSERT_TRUE(stone) << stone.diagnostics().str();
    const auto materialsOf = [&](std::size_t object) {
        std::vector<const effect::Material*> out;
        for (const render::RenderObject& o : r->scene().objects())
            if (o.object == static_cast<int>(object)) out.push_back(o.material);
        return out;
    };
    const std::vector<const effect::Material*> terrainBefore = materialsOf(terrain);
    const Diagnostics refused = r->scene().setMaterial(terrain, *stone);
    EXPECT_TRUE(refused.hasErrors());
    EXPECT_NE(refused.str().find("object 'island'"), std::string::npos) << refused.str();
    EXPECT_EQ(materialsOf(terrain), terrainBefore) << "a refused material changes nothing";

    r->render({96, 54});
    const std::vector<float> before = hdr(*r);
    const std::vector<const effect::Material*> pastryBefore = materialsOf(pastry);
    ASSERT_GE(pastryBefore.size(), 1u);
    ASSERT_FALSE(r->scene().setMaterial(pastry, *stone).hasErrors());
    const std::vector<const effect::Material*> pastryAfter = materialsOf(pastry);
    ASSERT_EQ(pastryAfter.size(), pastryBefore.size());
    for (const effect::Material* m : pastryAfter) EXPECT_EQ(m, *stone);
    r->render({96, 54});
    EXPECT_NE(hdr(*r), before) << "the pastry drawn in stone";
}

}  // namespace
}  // namespace tessera::testing
