// Normal mapping on a mesh whose file has no tangents (glTF says: generate MikkTSpace ones), in its hardest case,
// as Khronos's NormalTangentMirrorTest: texture coordinates mirrored across a seam, the two halves sharing the
// seam's vertices. The normal map encodes a height field h(u, v); the shading normals the engine writes into its
// G-buffer are checked against the normals of the surface that height field describes in world space, computed
// here by finite differences of h through the uv mapping - no tangent frame involved.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

#include <glm/gtc/matrix_transform.hpp>

#include "gl_fixture.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/asset/mesh_tangents.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

constexpr double kTwoPi = 6.283185307179586;

// The height in metres at texture coordinates (u, v), v up (GL convention).
double height(double u, double v) { return 0.03 * std::sin(kTwoPi * 1.5 * u) * std::cos(kTwoPi * v) + 0.02 * v * v; }

// The quad's uv at world (x, y): u = 1 + x on the left half, 1 - x on the right (mirrored at x = 0), v = y + 0.5.
glm::dvec2 uvAt(double x, double y) { return {x < 0.0 ? 1.0 + x : 1.0 - x, y + 0.5}; }

// The world normal of the displaced surface z = h(uv(x, y)) at (x, y), by central differences in world space.
glm::dvec3 surfaceNormal(double x, double y) {
    const double e = 1e-4;
    auto H = [](double px, double py) {
        const glm::dvec2 uv = uvAt(px, py);
        return height(uv.x, uv.y);
    };
    const double dx = (H(x + e, y) - H(x - e, y)) / (2 * e), dy = (H(x, y + e) - H(x, y - e)) / (2 * e);
    return glm::normalize(glm::dvec3(-dx, -dy, 1.0));
}

// Writes the model: a 2 x 1 m quad facing +Z of 2 x 1 cells, its middle column of vertices shared by both halves,
// no TANGENT attribute, a normal map of the height field (tangent space, +X along +u, +Y up the image).
std::string writeMirroredQuad(const fs::path& folder) {
    fs::create_directories(folder);
    const int size = 256;
    asset::ImageData map = asset::ImageData::allocate(size, size, 3, asset::PixelType::U8);
    for (int row = 0; row < size; ++row)
        for (int column = 0; column < size; ++column) {
            const double u = (column + 0.5) / size, v = 1.0 - (row + 0.5) / size;  // rows top first, v up
            const double e = 1e-4;
            const double du = (height(u + e, v) - height(u - e, v)) / (2 * e), dv = (height(u, v + e) - height(u, v - e)) / (2 * e);
            const glm::dvec3 n = glm::normalize(glm::dvec3(-du, -dv, 1.0));
            for (int c = 0; c < 3; ++c) map.setSample(column, row, c, float(n[c] * 0.5 + 0.5));
        }
    EXPECT_TRUE(asset::writePng((folder / "mirror_normal.png").string(), map));
    // Vertices: x in {-1, 0, 1}, y in {-0.5, 0.5}; the x = 0 column once (u = 1 from both sides).
    std::vector<float> data;
    std::vector<std::uint16_t> indices;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
            const double x = i - 1.0, y = j - 0.5;
            const glm::dvec2 uv = uvAt(x, y);
            const double u = i == 1 ? 1.0 : uv.x;
            data.insert(data.end(), {float(x), float(y), 0.0f, 0.0f, 0.0f, 1.0f, float(u), float(1.0 - uv.y)});  // glTF v down
        }
    for (int i = 0; i < 2; ++i) indices.insert(indices.end(), {std::uint16_t(i), std::uint16_t(i + 1), std::uint16_t(i + 4), std::uint16_t(i), std::uint16_t(i + 4), std::uint16_t(i + 3)});
    std::string bin(reinterpret_cast<const char*>(data.data()), data.size() * 4);
    bin.append(reinterpret_cast<const char*>(indices.data()), indices.size() * 2);
    std::ofstream(folder / "mirror.bin", std::ios::binary) << bin;
    const std::string vertexBytes = std::to_string(data.size() * 4), indexCount = std::to_string(indices.size());
    const std::string gltf = R"({"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
  "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "NORMAL": 1, "TEXCOORD_0": 2}, "indices": 3, "material": 0}]}],
  "materials": [{"pbrMetallicRoughness": {"metallicFactor": 0.0, "roughnessFactor": 1.0}, "normalTexture": {"index": 0}}],
  "textures": [{"source": 0, "sampler": 0}], "samplers": [{"magFilter": 9729, "minFilter": 9729, "wrapS": 33071, "wrapT": 33071}], "images": [{"uri": "mirror_normal.png"}],
  "buffers": [{"uri": "mirror.bin", "byteLength": )" + std::to_string(bin.size()) + R"(}],
  "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": )" + vertexBytes + R"(, "byteStride": 32},
                  {"buffer": 0, "byteOffset": )" + vertexBytes + R"(, "byteLength": )" + std::to_string(indices.size() * 2) + R"(}],
  "accessors": [{"bufferView": 0, "byteOffset": 0, "componentType": 5126, "count": 6, "type": "VEC3", "min": [-1, -0.5, 0], "max": [1, 0.5, 0]},
                {"bufferView": 0, "byteOffset": 12, "componentType": 5126, "count": 6, "type": "VEC3"},
                {"bufferView": 0, "byteOffset": 24, "componentType": 5126, "count": 6, "type": "VEC2"},
                {"bufferView": 1, "componentType": 5123, "count": )" + indexCount + R"(, "type": "SCALAR"}]})";
    std::ofstream(folder / "mirror.gltf") << gltf;
    return (folder / "mirror.gltf").string();
}

class Tangents : public GlTest {};

TEST_F(Tangents, NormalMapOnMirroredUvsMatchesTheHeightFieldItEncodes) {
    const fs::path folder = fs::path(::testing::TempDir()) / "tessera_tangents";
    const std::string model = writeMirroredQuad(folder);
    const fs::path scene = folder / "mirror.scene.yaml";
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr_deferred.pipeline.yaml\n"
                            "camera: {position: [0, 0, 2.6], target: [0, 0, 0], fov: 45}\nambient: [0, 0, 0]\n"
                            "environment: {color: [0.5, 0.5, 0.5]}\nlights: []\nobjects:\n  - name: quad\n    model: '"
                         << model << "'\n";
    const int w = 200, h = 100;
    const std::vector<float> normals = renderTargetFloat(scene.string(), "gbuffer1", w, h);
    ASSERT_EQ(normals.size(), std::size_t(w * h * 4));
    const glm::dmat4 inverse =
        glm::inverse(glm::perspective(glm::radians(45.0), double(w) / h, 0.1, 500.0) * glm::lookAt(glm::dvec3(0, 0, 2.6), glm::dvec3(0), glm::dvec3(0, 1, 0)));
    int compared = 0, mirroredWrong = 0;
    double worst = 0.0, sum = 0.0;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            const glm::dvec2 ndc((x + 0.5) / w * 2.0 - 1.0, 1.0 - (y + 0.5) / h * 2.0);
            const glm::dvec4 a = inverse * glm::dvec4(ndc, -1.0, 1.0), b = inverse * glm::dvec4(ndc, 1.0, 1.0);
            const glm::dvec3 p0 = glm::dvec3(a) / a.w, p1 = glm::dvec3(b) / b.w;
            const glm::dvec3 P = p0 + (p1 - p0) * (-p0.z / (p1.z - p0.z));
            // Inside the quad, away from its border and from the seam (half a pixel either side).
            if (std::abs(P.x) > 0.97 || std::abs(P.y) > 0.47 || std::abs(P.x) < 0.01) continue;
            const glm::dvec3 want = surfaceNormal(P.x, P.y);
            const float* g = &normals[std::size_t((y * w + x) * 4)];
            const glm::dvec3 got = glm::normalize(glm::dvec3(g[0], g[1], g[2]));
            const double degrees = glm::degrees(std::acos(std::clamp(glm::dot(got, want), -1.0, 1.0)));
            // What a frame that is not mirrored with the uvs would give: the tangent-space x taken the other way.
            const glm::dvec3 unmirrored = glm::normalize(glm::dvec3(-want.x, want.y, want.z));
            if (P.x > 0.0 && glm::degrees(std::acos(std::clamp(glm::dot(unmirrored, want), -1.0, 1.0))) > 5.0) ++mirroredWrong;
            worst = std::max(worst, degrees);
            sum += degrees;
            ++compared;
            EXPECT_LT(degrees, 2.0) << "pixel " << x << "," << y << " at (" << P.x << ", " << P.y << "): engine (" << got.x << ", " << got.y << ", " << got.z
                                    << "), height field (" << want.x << ", " << want.y << ", " << want.z << ")";
        }
    std::printf("mirrored normal map: %d pixels, mean %.3f, worst %.3f degrees from the height field's normals\n", compared, sum / compared, worst);
    EXPECT_GT(compared, 3000);
    // The case can fail: on the mirrored half, most pixels would be off by more than 5 degrees with an unmirrored frame.
    EXPECT_GT(mirroredWrong, compared / 4);
}

// The generator itself on the same quad: the seam's shared vertices are split (one copy per orientation), the
// tangent runs along +u on each side and the bitangent along +v, whichever way the uvs wind.
TEST(MeshTangents, MirroredSeamIsSplitAndEachSideFollowsItsUvs) {
    asset::MeshData mesh;
    for (int j = 0; j < 2; ++j)
        for (int i = 0; i < 3; ++i) {
            asset::Vertex v;
            v.position = {i - 1.0f, j - 0.5f, 0.0f};
            v.normal = {0.0f, 0.0f, 1.0f};
            v.uv = {i == 1 ? 1.0f : float(uvAt(i - 1.0, 0).x), float(j)};
            mesh.vertices.push_back(v);
        }
    mesh.indices = {0, 1, 4, 0, 4, 3, 1, 2, 5, 1, 5, 4};
    EXPECT_EQ(asset::generateTangents(mesh), 2u);  // vertices 1 and 4, once more for the right half
    ASSERT_EQ(mesh.vertices.size(), 8u);
    for (std::size_t t = 0; t < 4; ++t)
        for (int k = 0; k < 3; ++k) {
            const asset::Vertex& v = mesh.vertices[mesh.indices[t * 3 + k]];
            const float side = t < 2 ? 1.0f : -1.0f;  // u grows with x on the left, against it on the right
            EXPECT_NEAR(v.tangent.x, side, 1e-6f) << "triangle " << t;
            EXPECT_NEAR(v.bitangent.y, 1.0f, 1e-6f) << "triangle " << t;
            EXPECT_NEAR(glm::dot(v.tangent, v.normal), 0.0f, 1e-6f);
        }
}

}  // namespace
}  // namespace tessera::testing
