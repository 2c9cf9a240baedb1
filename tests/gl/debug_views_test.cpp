// Debug views (Renderer::setDebugViews, data/effects/debug): the wireframe's lines lie on the mesh's triangle
// edges and the normals' lines along its normals, checked against the mesh projected on the CPU with glm,
// not against the renderer's own pictures: every pixel the view changes is near a projected edge or normal,
// and every visible edge and front-facing normal changed the pixels it crosses. Turning a view off gives the
// very frame back; a view does not cast, pick or leave with a wrong object.
#include <filesystem>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "tessera/core/text.hpp"
#include "tessera/geometry/procedural.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr int kWidth = 320, kHeight = 180;

struct Segment {
    glm::vec2 a, b;
};

float distanceToSegment(const glm::vec2& p, const Segment& s) {
    const glm::vec2 ab = s.b - s.a;
    const float t = glm::clamp(glm::dot(p - s.a, ab) / std::max(glm::dot(ab, ab), 1e-9f), 0.0f, 1.0f);
    return glm::length(p - (s.a + ab * t));
}

class DebugViews : public GlTest {
protected:
    void SetUp() override {
        GlTest::SetUp();
        mDir = fs::temp_directory_path() / "tessera_debug_views";
        fs::create_directories(mDir);
    }
    void TearDown() override {
        mRenderer.reset();
        fs::remove_all(mDir);
        GlTest::TearDown();
    }
    // One object on an empty background (opaque then transparent queue, no post processing).
    void load(const std::string& mesh, const std::string& rotation, const std::string& more = {}) {
        const std::string scene = "schema: scene/1\npipeline: tests/data/pipelines/hdr_blend.pipeline.yaml\n"
                                  "camera: {position: [2.2, 1.8, 2.6], target: [0.0, 0.0, 0.0], fov: 45}\nambient: [0.3, 0.3, 0.3]\n"
                                  "lights:\n  - {name: sun, type: directional, direction: [-0.5, -0.8, -0.6], color: [1, 1, 1], power: 1.5, shadow: {size: 512}}\n"
                                  "objects:\n  - {name: subject, mesh: " + mesh + ", material: data/materials/white_plastic.material.yaml,\n"
                                  "     transform: {rotation: " + rotation + "}}\n" + more;
        const std::string path = (mDir / "debug.scene.yaml").string();
        ASSERT_TRUE(writeFileAtomically(path, scene));
        auto r = render::Renderer::create(library(), state(), path, logger());
        ASSERT_TRUE(r) << r.diagnostics().str();
        mRenderer = r.take();
    }
    asset::ImageData frame() {
        mRenderer->render({kWidth, kHeight});
        return mRenderer->readOutput();
    }
    glm::mat4 viewProjection() const {
        const describe::Camera& c = mRenderer->scene().desc().camera;
        return glm::perspective(glm::radians(c.fovDegrees), float(kWidth) / float(kHeight), 0.1f, 100.0f) * glm::lookAt(c.position, c.target, glm::vec3(0, 1, 0));
    }
    glm::vec2 toPixels(const glm::vec3& world) const {
        const glm::vec4 c = viewProjection() * glm::vec4(world, 1.0f);
        return {(c.x / c.w * 0.5f + 0.5f) * kWidth, (0.5f - c.y / c.w * 0.5f) * kHeight};
    }
    static bool changed(const asset::ImageData& a, const asset::ImageData& b, int x, int y) {
        if (x < 0 || y < 0 || x >= a.width || y >= a.height) return false;
        const std::size_t i = (static_cast<std::size_t>(y) * a.width + x) * 4;
        return a.bytes[i] != b.bytes[i] || a.bytes[i + 1] != b.bytes[i + 1] || a.bytes[i + 2] != b.bytes[i + 2];
    }
    static bool changedNear(const asset::ImageData& a, const asset::ImageData& b, const glm::vec2& p) {
        for (int dy = -1; dy <= 1; ++dy)
            for (int dx = -1; dx <= 1; ++dx)
                if (changed(a, b, static_cast<int>(p.x) + dx, static_cast<int>(p.y) + dy)) return true;
        return false;
    }
    // Every changed pixel's centre is within `reach` pixels of a segment; returns how many changed.
    static int expectChangesOnlyNear(const asset::ImageData& a, const asset::ImageData& b, const std::vector<Segment>& segments, float reach) {
        int n = 0, stray = 0;
        for (int y = 0; y < a.height; ++y)
            for (int x = 0; x < a.width; ++x) {
                if (!changed(a, b, x, y)) continue;
                ++n;
                const glm::vec2 p(x + 0.5f, y + 0.5f);
                float nearest = 1e9f;
                for (const Segment& s : segments) nearest = std::min(nearest, distanceToSegment(p, s));
                if (nearest > reach && ++stray <= 5) ADD_FAILURE() << "pixel " << x << "," << y << " changed " << nearest << " px from every line";
            }
        EXPECT_EQ(stray, 0);
        return n;
    }

    fs::path mDir;
    std::unique_ptr<render::Renderer> mRenderer;
};

TEST_F(DebugViews, WireframeLinesLieOnTheProjectedTriangleEdges) {
    load("{type: box, size: [1.4, 1.4, 1.4]}", "[10, 25, 0]");
    const asset::ImageData shaded = frame();
    const unsigned wire = render::debugViewBit(render::DebugView::Wireframe);
    ASSERT_FALSE(mRenderer->scene().setDebugViews(0, wire).hasErrors());
    EXPECT_EQ(mRenderer->scene().debugViews(0), wire);
    const asset::ImageData lined = frame();
    writeArtifact(lined, "debug_views_wireframe");
    // The mesh on the CPU: the edges of the triangles that face the camera (the others are behind the box).
    const describe::Object& o = mRenderer->scene().desc().objects[0];
    const asset::MeshData mesh = geometry::makeMesh(o.mesh);
    const glm::mat4 model = o.transform.matrix();
    const glm::vec3 eye = mRenderer->scene().desc().camera.position;
    std::vector<Segment> edges;
    for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
        glm::vec3 p[3];
        for (int k = 0; k < 3; ++k) p[k] = glm::vec3(model * glm::vec4(mesh.vertices[mesh.indices[t + k]].position, 1.0f));
        const glm::vec3 n = glm::cross(p[1] - p[0], p[2] - p[0]);
        if (glm::dot(n, eye - p[0]) <= 0.0f) continue;
        for (int k = 0; k < 3; ++k) edges.push_back({toPixels(p[k]), toPixels(p[(k + 1) % 3])});
    }
    ASSERT_GE(edges.size(), 3u * 6u) << "three faces of the box face the camera";
    // Lines of 1.5 px faded over half a pixel each side: a fragment at its pixel centre covers nothing beyond
    // 0.75 + 0.5 px of the nearest edge (edgeDistance is exact there); 0.25 px for float rounding.
    const int n = expectChangesOnlyNear(shaded, lined, edges, 0.75f + 0.5f + 0.25f);
    EXPECT_GT(n, 200);
    // And every visible edge is drawn: the pixels at a quarter, half and three quarters of it changed.
    int missing = 0;
    for (const Segment& e : edges)
        for (const float t : {0.25f, 0.5f, 0.75f})
            if (!changedNear(shaded, lined, glm::mix(e.a, e.b, t))) ++missing;
    EXPECT_EQ(missing, 0);
    // Off again: the very frame without it.
    ASSERT_FALSE(mRenderer->scene().setDebugViews(0, 0).hasErrors());
    EXPECT_EQ(mRenderer->scene().debugViews(0), 0u);
    EXPECT_EQ(frame().bytes, shaded.bytes);
}

TEST_F(DebugViews, NormalLinesRunAlongTheProjectedNormalsAndTangents) {
    load("{type: sphere, radius: 0.8, segments: 12, rings: 6}", "[0, 0, 0]");
    const asset::ImageData shaded = frame();
    ASSERT_FALSE(mRenderer->scene().setDebugViews(0, render::debugViewBit(render::DebugView::Normals)).hasErrors());
    const asset::ImageData lined = frame();
    writeArtifact(lined, "debug_views_normals");
    const describe::Object& o = mRenderer->scene().desc().objects[0];
    const asset::MeshData mesh = geometry::makeMesh(o.mesh);
    const glm::mat4 model = o.transform.matrix();
    const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(model)));
    const glm::vec3 eye = mRenderer->scene().desc().camera.position;
    const float length = 0.15f;  // the effect's default lineLength
    std::vector<Segment> lines;
    std::vector<glm::vec2> mustShow;
    for (const asset::Vertex& v : mesh.vertices) {
        const glm::vec3 p = glm::vec3(model * glm::vec4(v.position, 1.0f));
        const glm::vec3 n = glm::normalize(normalMatrix * v.normal), t = glm::normalize(glm::mat3(model) * v.tangent);
        lines.push_back({toPixels(p), toPixels(p + n * length)});
        lines.push_back({toPixels(p), toPixels(p + t * length)});
        // A normal towards the camera leaves a convex surface on the camera's side: nothing hides its tip.
        if (glm::dot(n, glm::normalize(eye - p)) > 0.3f) mustShow.push_back(toPixels(p + n * length * 0.75f));
    }
    // One-pixel lines light the pixels whose centre diamond they cross: within 0.5 px; 0.5 more for where
    // the rasterizer puts the ends.
    const int n = expectChangesOnlyNear(shaded, lined, lines, 1.0f);
    EXPECT_GT(n, 100);
    ASSERT_GT(mustShow.size(), 10u);
    int missing = 0;
    for (const glm::vec2& p : mustShow)
        if (!changedNear(shaded, lined, p)) ++missing;
    EXPECT_EQ(missing, 0);
}

TEST_F(DebugViews, AViewNeitherCastsNorPicksAndGoesWithItsObject) {
    load("{type: box, size: [1.4, 1.4, 1.4]}", "[0, 30, 0]");
    const std::size_t objects = mRenderer->scene().objects().size();
    const unsigned both = render::debugViewBit(render::DebugView::Wireframe) | render::debugViewBit(render::DebugView::Normals);
    ASSERT_FALSE(mRenderer->scene().setDebugViews(0, both).hasErrors());
    EXPECT_EQ(mRenderer->scene().debugViews(0), both);
    EXPECT_EQ(mRenderer->scene().objects().size(), objects * 3);
    for (const render::RenderObject& r : mRenderer->scene().objects())
        if (r.debugView >= 0) {
            EXPECT_FALSE(r.castShadows);
            EXPECT_EQ(r.queue, describe::Queue::Transparent);
            EXPECT_EQ(r.material->drawProgram(describe::PassKind::Shadow), nullptr) << "a debug view has no shadow variant";
        }
    (void)frame();
    // Picking the box's centre finds the box, and the overlays are not candidates.
    const glm::vec2 centre = toPixels(glm::vec3(0.0f));
    mRenderer->requestPick(static_cast<int>(centre.x), static_cast<int>(centre.y));
    EXPECT_EQ(mRenderer->frame().pickCandidates(), static_cast<int>(objects));
    EXPECT_EQ(mRenderer->pickResult(true), 0);
    mRenderer->scene().removeObject(0);
    EXPECT_TRUE(mRenderer->scene().objects().empty()) << "the views leave with their object";
    (void)frame();
}

// A hidden object is gone from every pass: the frame is the frame of the scene without it (its shadow on the
// floor included, through the shadow cache), nothing picks it, and showing it gives the very frame back.
TEST_F(DebugViews, AHiddenObjectLeavesTheFrameAndItsShadowAsIfRemoved) {
    load("{type: box, size: [0.8, 0.8, 0.8]}", "[0, 30, 0]",
         "  - {name: floor, mesh: {type: box, size: [6.0, 0.1, 6.0]}, material: data/materials/white_plastic.material.yaml, transform: {position: [0, -0.45, 0]}}\n");
    const asset::ImageData shown = frame();
    mRenderer->scene().setHidden(0, true);
    EXPECT_TRUE(mRenderer->scene().hidden(0));
    const asset::ImageData hidden = frame();
    const glm::vec2 centre = toPixels(glm::vec3(0.0f));
    mRenderer->requestPick(static_cast<int>(centre.x), static_cast<int>(centre.y));
    EXPECT_EQ(mRenderer->pickResult(true), 1) << "the floor behind it, not the hidden box";
    mRenderer->scene().setHidden(0, false);
    EXPECT_EQ(frame().bytes, shown.bytes) << "shown again: the very frame";
    mRenderer->scene().removeObject(0);
    const asset::ImageData removed = frame();
    ASSERT_NE(shown.bytes, removed.bytes) << "the box must show in the frame for this test to mean anything";
    EXPECT_EQ(hidden.bytes, removed.bytes) << "hidden must look as removed, shadow included";
}

}  // namespace
}  // namespace tessera::testing
