#include <cmath>
#include <filesystem>
#include <map>
#include <utility>

#include <gtest/gtest.h>

#include "tessera/asset/model_import.hpp"
#include "test_files.hpp"

namespace tessera::asset {
namespace {

using test::freshTempFolder;
using test::writeFile;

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

TEST(ModelImport, MaterialTexturesResolveRelativeToTheModel) {
    const auto folder = freshTempFolder();
    writeFile(folder / "tex" / "c.png", "not read by the importer");
    writeFile(folder / "tex" / "n.png", "");
    writeFile(folder / "tex" / "r.png", "");
    writeFile(folder / "models" / "m.mtl", "newmtl shiny\nmap_Kd ../tex/c.png\nmap_Bump ..\\tex\\n.png\nmap_Pr ../tex/r.png\n");
    const std::string path = writeFile(folder / "models" / "m.obj",
                                       "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nusemtl shiny\nf 1/1 2/2 3/3\n");
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    const ModelMaterialTextures& material = result->materials.at(static_cast<std::size_t>(result->meshMaterial.front()));
    EXPECT_EQ(material.name, "shiny");
    EXPECT_EQ(material.color, (folder / "tex" / "c.png").string());
    EXPECT_EQ(material.normal, (folder / "tex" / "n.png").string());
    EXPECT_EQ(material.roughness, (folder / "tex" / "r.png").string());
    EXPECT_TRUE(material.ambientOcclusion.empty());
}

TEST(ModelImport, MissingTextureIsAWarningNamingIt) {
    const auto folder = freshTempFolder();
    writeFile(folder / "m.mtl", "newmtl dull\nmap_Kd gone.png\n");
    const std::string path = writeFile(folder / "m.obj", "mtllib m.mtl\nv 0 0 0\nv 1 0 0\nv 0 1 0\nusemtl dull\nf 1 2 3\n");
    const Result<ModelData> result = importModel(path);
    ASSERT_TRUE(result.ok()) << result.diagnostics().str();
    EXPECT_TRUE(result.diagnostics().contains(path + ": warning: material 'dull' names texture 'gone.png', which does not exist"))
        << result.diagnostics().str();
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
