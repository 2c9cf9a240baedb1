#include <cmath>
#include <filesystem>
#include <map>
#include <utility>

#include <sys/stat.h>

#include <gtest/gtest.h>

#include "tessera/asset/image_data.hpp"
#include "tessera/asset/model_import.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

using test::freshTempFolder;
using test::writeFile;
namespace fs = std::filesystem;

// Checks every invariant importModel promises for each mesh.
void expectWellFormed(const ModelData& model) {
    ASSERT_FALSE(model.meshes.empty());
    ASSERT_EQ(model.meshMaterial.size(), model.meshes.size());
    for (const MeshData& mesh : model.meshes) {
        ASSERT_FALSE(mesh.vertices.empty());
        ASSERT_EQ(mesh.indices.size() % 3, 0u);
        EXPECT_EQ(mesh.topology, Topology::Triangles);
        for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertices.size());
        for (const Vertex& v : mesh.vertices) {
            ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-3f);
            ASSERT_NEAR(glm::length(v.tangent), 1.0f, 1e-3f);
            ASSERT_NEAR(glm::length(v.bitangent), 1.0f, 1e-3f);
            ASSERT_NEAR(glm::dot(v.normal, v.tangent), 0.0f, 1e-3f);
            ASSERT_NEAR(glm::dot(v.normal, v.bitangent), 0.0f, 1e-3f);
            ASSERT_NEAR(glm::dot(v.tangent, v.bitangent), 0.0f, 1e-3f);
            ASSERT_TRUE(std::isfinite(v.uv.x) && std::isfinite(v.uv.y));
        }
    }
}

void expectPastry(const std::string& path) {
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().empty()) << result.diagnostics().str();
    const ModelData& model = result.value();
    expectWellFormed(model);
    const MeshData& mesh = model.meshes.front();
    EXPECT_GT(mesh.vertices.size(), 1000u);
    EXPECT_GT(mesh.indices.size() / 3, 2000u);

    // UVs present: spread over 0..1, not the zeros a missing channel gives.
    glm::vec2 lowUv(1e9f), highUv(-1e9f);
    for (const Vertex& v : mesh.vertices) {
        lowUv = glm::min(lowUv, v.uv);
        highUv = glm::max(highUv, v.uv);
    }
    EXPECT_NEAR(lowUv.x, 0.0f, 1e-4f);
    EXPECT_NEAR(highUv.x, 1.0f, 1e-4f);
    EXPECT_NEAR(lowUv.y, 0.0f, 1e-4f);
    EXPECT_NEAR(highUv.y, 1.0f, 1e-4f);

    const Bounds bounds = mesh.bounds();
    EXPECT_NEAR(bounds.min.y, 0.0f, 1e-4f);  // rests on the ground
    for (int axis = 0; axis < 3; ++axis) {
        EXPECT_LT(bounds.min[axis], bounds.max[axis]);
        EXPECT_GT(bounds.min[axis], -3.0f);
        EXPECT_LT(bounds.max[axis], 3.0f);
    }

    // Counter-clockwise winding agrees with the stored normals.
    std::size_t agreeing = 0;
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const Vertex& a = mesh.vertices[mesh.indices[t]];
        const Vertex& b = mesh.vertices[mesh.indices[t + 1]];
        const Vertex& c = mesh.vertices[mesh.indices[t + 2]];
        if (glm::dot(glm::cross(b.position - a.position, c.position - a.position), a.normal + b.normal + c.normal) > 0.0f) ++agreeing;
    }
    EXPECT_GT(agreeing, mesh.indices.size() / 3 * 99 / 100);

    ASSERT_GE(model.meshMaterial.front(), 0);
    const ModelMaterialTextures& material = model.materials.at(static_cast<std::size_t>(model.meshMaterial.front()));
    EXPECT_TRUE(material.color.ends_with("pastry_color.png")) << material.color;
    EXPECT_TRUE(std::filesystem::is_regular_file(material.color)) << material.color;
    EXPECT_TRUE(material.normal.empty());
}

TEST(ModelImport, PastryObj) { expectPastry("data/models/pastry.obj"); }
TEST(ModelImport, PastryGltf) { expectPastry("data/models/pastry.gltf"); }

// OBJ stores v bottom-up and glTF top-down; after import both must give the same UVs for the same corners.
// Every pastry vertex has its own UV (a grid of 1/64 by 1/32 steps), so UVs identify vertices exactly.
TEST(ModelImport, ObjAndGltfAgreeOnUvConvention) {
    const auto byUv = [](const MeshData& mesh) {
        std::map<std::pair<long, long>, glm::vec3> positions;
        for (const Vertex& v : mesh.vertices) positions[{std::lround(v.uv.x * 2048.0f), std::lround(v.uv.y * 2048.0f)}] = v.position;
        return positions;
    };
    const Result<ModelData> obj = importModel("data/models/pastry.obj");
    const Result<ModelData> gltf = importModel("data/models/pastry.gltf");
    ASSERT_TRUE(obj.ok() && gltf.ok());
    const auto fromObj = byUv(obj->meshes.front());
    const auto fromGltf = byUv(gltf->meshes.front());
    ASSERT_EQ(fromObj.size(), obj->meshes.front().vertices.size());
    ASSERT_EQ(fromObj.size(), fromGltf.size());
    for (const auto& [uv, position] : fromObj) {
        const auto match = fromGltf.find(uv);
        ASSERT_NE(match, fromGltf.end());
        ASSERT_LT(glm::length(match->second - position), 1e-5f);
    }
}

TEST(ModelImport, MissingNormalsAndUvsAreGenerated) {
    const std::string path = writeFile(freshTempFolder() / "quad.obj",
                                       "o quad\nv 0 0 0\nv 1 0 0\nv 1 0 1\nv 0 0 1\nf 1 4 3 2\n");
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    expectWellFormed(result.value());
    const MeshData& mesh = result->meshes.front();
    EXPECT_EQ(mesh.indices.size(), 6u);  // the quad was triangulated
    for (const Vertex& v : mesh.vertices) {
        EXPECT_NEAR(v.normal.y, 1.0f, 1e-4f);
        EXPECT_EQ(v.uv, glm::vec2(0.0f));
    }
}

// A 1x1 PNG: the importer reads a texture's header to check that it can be used.
std::string tinyPng() {
    const std::vector<std::uint8_t> png = encodePng(ImageData::allocate(1, 1, 3, PixelType::U8));
    return {png.begin(), png.end()};
}

TEST(ModelImport, MaterialTexturesResolveRelativeToTheModel) {
    const auto folder = freshTempFolder();
    writeFile(folder / "tex" / "c.png", tinyPng());
    writeFile(folder / "tex" / "n.png", tinyPng());
    writeFile(folder / "tex" / "r.png", tinyPng());
    writeFile(folder / "models" / "m.mtl", "newmtl shiny\nmap_Kd ../tex/c.png\nmap_Bump ..\\tex\\n.png\nmap_Pr ../tex/r.png\n");
    const std::string path = writeFile(folder / "models" / "m.obj",
                                       "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl shiny\nf 1/1 2/2 3/3\n");
    // ../tex is outside the model's folder but inside the project (the asset root): read.
    const AssetRoots project(folder.string());
    const Result<ModelData> result = importModel(path, {.roots = &project});
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    EXPECT_FALSE(result.diagnostics().contains("outside")) << result.diagnostics().str();
    const ModelMaterialTextures& material = result->materials.at(static_cast<std::size_t>(result->meshMaterial.front()));
    EXPECT_EQ(material.name, "shiny");
    EXPECT_EQ(material.color, (folder / "tex" / "c.png").string());
    EXPECT_EQ(material.normal, (folder / "tex" / "n.png").string());
    EXPECT_EQ(material.roughness, (folder / "tex" / "r.png").string());
    EXPECT_TRUE(material.ambientOcclusion.empty());
}

// Issue #20: a model names files only in its own folder (and below) or inside the asset roots.
TEST(ModelImport, TexturesOutsideTheModelsFolderAndTheRootsAreNotRead) {
    const auto folder = freshTempFolder();
    writeFile(folder / "tex" / "c.png", "");
    writeFile(folder / "models" / "m.mtl", "newmtl shiny\nmap_Kd ../tex/c.png\nmap_Bump /etc/passwd\n");
    const std::string path = writeFile(folder / "models" / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl shiny\nf 1 2 3\n");
    const AssetRoots elsewhere((folder / "project").string());
    const Result<ModelData> result = importModel(path, {.roots = &elsewhere});
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    const ModelMaterialTextures& material = result->materials.at(static_cast<std::size_t>(result->meshMaterial.front()));
    EXPECT_TRUE(material.color.empty()) << material.color;
    EXPECT_TRUE(material.normal.empty()) << material.normal;
    const std::string models = (folder / "models").string();
    EXPECT_TRUE(result.diagnostics().contains((folder / "models" / "m.mtl").string() + ":2:8: warning: material 'shiny' names texture '../tex/c.png', which is outside the model's folder " +
                                              models + " and the asset roots"))
        << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains("names texture '/etc/passwd', which is outside the model's folder")) << result.diagnostics().str();
    // No roots given: only the model's folder.
    const Result<ModelData> alone = importModel(path);
    ASSERT_TRUE(alone.ok()) << alone.diagnostics().str();
    EXPECT_TRUE(alone->materials.at(0).color.empty() && alone->materials.back().color.empty());
}

TEST(ModelImport, AMaterialLibraryOutsideOrNotARegularFileIsNotOpened) {
    const auto folder = freshTempFolder();
    writeFile(folder / "secret.mtl", "newmtl secret\nKd 1 0 0\n");
    const std::string path = writeFile(folder / "models" / "m.obj", "mtllib ../secret.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl secret\nf 1 2 3\n");
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains("secret.mtl', which is outside the model's folder " + (folder / "models").string()))
        << result.diagnostics().str();
    // Assimp names a default material after `usemtl`; the library's red was never read.
    for (const ModelMaterial& m : result->pbrMaterials) EXPECT_NE(m.baseColor, glm::vec4(1, 0, 0, 1)) << m.name;
    // A FIFO as the library: Assimp would block in open() forever; refused by the file's type.
    const fs::path fifo = folder / "models" / "pipe.mtl";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    const std::string piped = writeFile(folder / "models" / "p.obj", "mtllib pipe.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    const Result<ModelData> blocked = importModel(piped);
    ASSERT_TRUE(blocked.ok()) << blocked.diagnostics().str();
    EXPECT_TRUE(blocked.diagnostics().contains("pipe.mtl', which is a FIFO, not a regular file; it is not read")) << blocked.diagnostics().str();
}

TEST(ModelImport, GltfBuffersOutsideTheModelsFolderOrNotFilesAreErrors) {
    const auto folder = freshTempFolder();
    writeFile(folder / "outside.bin", std::string(36, '\0'));
    auto gltf = [&](const std::string& uri) {
        return writeFile(folder / "models" / "b.gltf", R"({"asset": {"version": "2.0"}, "buffers": [{"uri": ")" + uri + R"(", "byteLength": 36}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3", "min": [0,0,0], "max": [0,0,0]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}], "scenes": [{"nodes": [0]}]})");
    };
    const std::string outside = gltf("../outside.bin");
    EXPECT_TRUE(importModel(outside).diagnostics().contains("glTF buffer 0 refers to '../outside.bin', which is outside the model's folder"))
        << importModel(outside).diagnostics().str();
    // Inside a root given on purpose, the same file is read.
    const AssetRoots project(folder.string());
    EXPECT_FALSE(importModel(outside, {.roots = &project}).diagnostics().contains("outside")) << importModel(outside, {.roots = &project}).diagnostics().str();
    EXPECT_TRUE(importModel(gltf("/dev/zero")).diagnostics().contains("refers to '/dev/zero', which is outside the model's folder"));
    const AssetRoots everything("/");
    EXPECT_TRUE(importModel(gltf("/dev/zero"), {.roots = &everything}).diagnostics().contains("'/dev/zero', which is a device, not a regular file"))
        << importModel(gltf("/dev/zero"), {.roots = &everything}).diagnostics().str();
    EXPECT_TRUE(importModel(gltf(".")).diagnostics().contains("refers to '.', which is a directory, not a file"))
        << importModel(gltf(".")).diagnostics().str();
}

// Issue #20: geometry Assimp drops or repairs is said, mesh by mesh; small but sound triangles are kept.
TEST(ModelImport, DegenerateFacesAreWarnedAndSmallTrianglesKept) {
    const auto folder = freshTempFolder();
    const std::string path = writeFile(folder / "d.obj",
                                       "o parts\nv 0 0 0\nv 0.0001 0 0\nv 0 0.0001 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 1 0 0\n"
                                       "f 1 2 3\n"       // area 5e-9: small, not degenerate
                                       "f 4 5 6\n"
                                       "f 1 1 2\n"       // two corners at one index: dropped
                                       "f 4 5 7\n"       // vertices 4 and 7 share a position: dropped
                                       "f 4 5 6 1 1\n"); // a polygon whose repeated corner is removed: repaired
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains(path + ": warning: mesh 'parts': 2 of 5 faces have two corners at one position and are dropped"))
        << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains(path + ": warning: mesh 'parts': 1 of 5 faces repeat a corner's position; the repeated corner is removed"))
        << result.diagnostics().str();
    std::size_t triangles = 0;
    for (const MeshData& mesh : result->meshes) triangles += mesh.indices.size() / 3;
    EXPECT_EQ(triangles, 2u + 2u);  // the small and the large triangle, and the repaired quad's two
}

// Issue #39 case 20 (OBJ): a missing or undecodable texture is a warning at the .mtl line that names it, and the
// material draws without it (before: an error at data/effects/pbr.effect.yaml:45:3 that failed the load).
TEST(ModelImport, MissingTextureIsAWarningAtTheMaterialLibraryLine) {
    const auto folder = freshTempFolder();
    writeFile(folder / "broken.png", "not a PNG at all, only text");
    writeFile(folder / "ok.png", tinyPng());
    const std::string mtl = writeFile(folder / "m.mtl", "# two materials\nnewmtl dull\nKd 1 1 1\nmap_Kd gone.png\n\nnewmtl odd\n  map_Kd -s 1 1 1 broken.png\nmap_Bump ok.png\n");
    const std::string path = writeFile(folder / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nusemtl dull\nf 1 2 3\nusemtl odd\nf 2 4 3\n");
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains(mtl + ":4:8: warning: material 'dull' names texture 'gone.png', which does not exist"))
        << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains(mtl + ":7:19: warning: material 'odd' names texture 'broken.png', but it cannot be decoded"))
        << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains("it is drawn without it")) << result.diagnostics().str();
    std::map<std::string, const ModelMaterialTextures*> byName;
    for (const ModelMaterialTextures& m : result->materials) byName[m.name] = &m;
    ASSERT_TRUE(byName.count("dull") && byName.count("odd"));
    EXPECT_TRUE(byName["dull"]->color.empty());
    EXPECT_TRUE(byName["odd"]->color.empty());
    EXPECT_EQ(byName["odd"]->normal, (folder / "ok.png").string()) << "the usable texture is kept";
}

TEST(ModelImport, VertexLimitIsEnforced) {
    ModelImportLimits limits;
    limits.maxVertices = 100;
    const Result<ModelData> result = importModel("data/models/pastry.obj", limits);
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(result.diagnostics().contains("data/models/pastry.obj: error: model has")) << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains("over the limit of 100"));
}

TEST(ModelImport, FileSizeLimitIsEnforced) {
    ModelImportLimits limits;
    limits.maxFileBytes = 1000;
    const Result<ModelData> result = importModel("data/models/pastry.gltf", limits);
    ASSERT_FALSE(result.ok());
    EXPECT_TRUE(result.diagnostics().contains("pastry.gltf: error: model file is")) << result.diagnostics().str();
}

TEST(MeshData, BoundsOfEmptyAndFilledMeshes) {
    MeshData mesh;
    EXPECT_EQ(mesh.bounds().min, glm::vec3(0.0f));
    EXPECT_EQ(mesh.bounds().max, glm::vec3(0.0f));
    mesh.vertices.resize(2);
    mesh.vertices[0].position = {-1.0f, 2.0f, 3.0f};
    mesh.vertices[1].position = {4.0f, -5.0f, 6.0f};
    EXPECT_EQ(mesh.bounds().min, glm::vec3(-1.0f, -5.0f, 3.0f));
    EXPECT_EQ(mesh.bounds().max, glm::vec3(4.0f, 2.0f, 6.0f));
}

}  // namespace
}  // namespace tessera::asset
