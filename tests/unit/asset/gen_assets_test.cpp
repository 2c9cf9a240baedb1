#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "tessera/asset/image_data.hpp"
#include "tessera/asset/model_import.hpp"
#include "tessera/gen_assets/generate.hpp"
#include "tessera/gen_assets/pastry.hpp"
#include "tessera/gen_assets/textures.hpp"
#include "tessera/core/text.hpp"
#include "test_files.hpp"

namespace tessera::gen_assets {
namespace {

using asset::ImageData;
using asset::PixelType;

TEST(GenAssets, IslandHeightIsDeterministic) {
    const ImageData first = generateIslandHeight(256);
    const ImageData second = generateIslandHeight(256);
    EXPECT_EQ(first.type, PixelType::U16);
    EXPECT_EQ(first.channels, 1);
    EXPECT_EQ(first.bytes, second.bytes);
    EXPECT_EQ(asset::encodePng(first), asset::encodePng(second));
}

TEST(GenAssets, IslandIsSurroundedBySea) {
    for (int size : {64, 256}) {
        const ImageData height = generateIslandHeight(size);
        for (int i = 0; i < size; ++i) {
            ASSERT_LT(height.sample(i, 0, 0), 0.5f);
            ASSERT_LT(height.sample(i, size - 1, 0), 0.5f);
            ASSERT_LT(height.sample(0, i, 0), 0.5f);
            ASSERT_LT(height.sample(size - 1, i, 0), 0.5f);
        }
        EXPECT_GT(height.sample(size / 2, size / 2, 0), 0.5f);
        // Most of the land is low enough for beach and grass, not a plateau of rock.
        int land = 0, lowland = 0;
        for (int y = 0; y < size; ++y)
            for (int x = 0; x < size; ++x) {
                const float h = height.sample(x, y, 0);
                land += h > 0.5f;
                lowland += h > 0.5f && h < 0.7f;
            }
        EXPECT_GT(land, size * size / 8);
        EXPECT_GT(lowland, land / 2);
    }
}

TEST(GenAssets, EverythingIsDeterministicAndSmall) {
    const std::vector<GeneratedFile> first = generateAll();
    const std::vector<GeneratedFile> second = generateAll();
    ASSERT_EQ(first.size(), second.size());
    std::size_t pngTotal = 0;
    for (std::size_t i = 0; i < first.size(); ++i) {
        EXPECT_EQ(first[i].path, second[i].path);
        EXPECT_EQ(first[i].bytes, second[i].bytes) << first[i].path;
        EXPECT_FALSE(first[i].bytes.empty()) << first[i].path;
        if (first[i].path.ends_with(".png")) {
            EXPECT_LT(first[i].bytes.size(), 200u * 1024u) << first[i].path;
            pngTotal += first[i].bytes.size();
        }
    }
    EXPECT_LT(pngTotal, 2u * 1024u * 1024u);
}

TEST(GenAssets, ReadmesListEveryFile) {
    const std::vector<GeneratedFile> files = generateAll();
    std::map<std::string, std::string> readmes;
    for (const GeneratedFile& file : files)
        if (file.path.ends_with("README.md")) readmes[file.path] = std::string(file.bytes.begin(), file.bytes.end());
    ASSERT_EQ(readmes.size(), 3u);  // textures, models, environments
    for (const GeneratedFile& file : files) {
        if (file.path.ends_with("README.md")) continue;
        const std::string folder = file.path.substr(0, file.path.find('/'));
        const std::string name = file.path.substr(folder.size() + 1);
        EXPECT_NE(readmes[folder + "/README.md"].find("`" + name + "`"), std::string::npos) << file.path;
    }
    EXPECT_NE(readmes["textures/README.md"].find("tessera_gen_assets --out data"), std::string::npos);
}

// The committed data/ must be what the generator writes. Pixels may differ by one step if a different
// compiler rounds a float differently; anything more means someone changed the generator without
// rerunning it (see data/textures/README.md).
TEST(GenAssets, CommittedDataMatchesTheGenerator) {
    for (const GeneratedFile& file : generateAll()) {
        const std::string path = "data/" + file.path;
        if (!file.path.ends_with(".png")) {
            if (file.path.ends_with("README.md")) {
                const auto committed = readTextFile(path);
                ASSERT_TRUE(committed.has_value()) << path;
                EXPECT_EQ(*committed, std::string(file.bytes.begin(), file.bytes.end())) << path;
            }
            continue;
        }
        const auto committed = asset::loadImage(path);
        ASSERT_TRUE(committed.ok()) << committed.diagnostics().str();
        const std::string scratch = (asset::test::freshTempFolder() / "generated.png").string();
        ASSERT_TRUE(writeFileAtomically(scratch, std::string_view(reinterpret_cast<const char*>(file.bytes.data()), file.bytes.size())));
        const auto generated = asset::loadImage(scratch);
        ASSERT_TRUE(generated.ok());
        ASSERT_EQ(committed->width, generated->width) << path;
        ASSERT_EQ(committed->height, generated->height) << path;
        ASSERT_EQ(committed->channels, generated->channels) << path;
        ASSERT_EQ(committed->type, generated->type) << path;
        const float step = committed->type == PixelType::U16 ? 1.0f / 65535.0f : 1.0f / 255.0f;
        float worst = 0.0f;
        for (int y = 0; y < committed->height; ++y)
            for (int x = 0; x < committed->width; ++x)
                for (int c = 0; c < committed->channels; ++c)
                    worst = std::max(worst, std::fabs(committed->sample(x, y, c) - generated->sample(x, y, c)));
        EXPECT_LE(worst, step * 1.5f) << path << " is stale: rerun build/tools/gen_assets/tessera_gen_assets --out data";
    }
}

TEST(GenAssets, NormalMapsHoldUnitVectors) {
    const BrickTextures brick = generateBrick(64);
    const SurfaceTextures stone = generateStone(64);
    for (const ImageData* map : {&brick.normal, &stone.normal}) {
        for (int y = 0; y < map->height; ++y)
            for (int x = 0; x < map->width; ++x) {
                const glm::vec3 n(map->sample(x, y, 0) * 2.0f - 1.0f, map->sample(x, y, 1) * 2.0f - 1.0f, map->sample(x, y, 2) * 2.0f - 1.0f);
                ASSERT_NEAR(glm::length(n), 1.0f, 0.02f);
                ASSERT_GT(n.z, 0.0f);
            }
    }
}

TEST(GenAssets, NormalMapFollowsTheDocumentedConvention) {
    // Height rising towards +U (right) tilts the normal towards -U: red below 0.5. Rising towards +V (up
    // the image: row 0 is v = 1) gives green below 0.5.
    constexpr int kSize = 8;
    std::vector<float> alongU(kSize * kSize), alongV(kSize * kSize);
    for (int y = 0; y < kSize; ++y)
        for (int x = 0; x < kSize; ++x) {
            alongU[static_cast<std::size_t>(y * kSize + x)] = 0.1f * static_cast<float>(x);
            alongV[static_cast<std::size_t>(y * kSize + x)] = 0.1f * static_cast<float>(kSize - 1 - y);
        }
    const ImageData u = normalMapFromHeight(alongU, kSize, 1.0f);
    const ImageData v = normalMapFromHeight(alongV, kSize, 1.0f);
    EXPECT_LT(u.sample(3, 3, 0), 0.5f);
    EXPECT_NEAR(u.sample(3, 3, 1), 0.5f, 0.01f);
    EXPECT_LT(v.sample(3, 3, 1), 0.5f);
    EXPECT_NEAR(v.sample(3, 3, 0), 0.5f, 0.01f);
}

TEST(GenAssets, PastryMeshIsWellFormed) {
    const asset::MeshData mesh = generatePastry();
    EXPECT_GT(mesh.indices.size() / 3, 2000u);
    EXPECT_LT(mesh.indices.size() / 3, 10000u);
    for (std::uint32_t index : mesh.indices) ASSERT_LT(index, mesh.vertices.size());
    for (std::size_t t = 0; t < mesh.indices.size(); t += 3) {
        const auto& a = mesh.vertices[mesh.indices[t]].position;
        const auto& b = mesh.vertices[mesh.indices[t + 1]].position;
        const auto& c = mesh.vertices[mesh.indices[t + 2]].position;
        ASSERT_GT(glm::length(glm::cross(b - a, c - a)), 0.0f) << "degenerate triangle " << t / 3;
    }
    for (const asset::Vertex& v : mesh.vertices) {
        ASSERT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
        ASSERT_NEAR(glm::dot(v.normal, v.tangent), 0.0f, 1e-4f);
    }
    EXPECT_NEAR(mesh.bounds().min.y, 0.0f, 1e-6f);
}

TEST(GenAssets, WrittenModelsImport) {
    const auto folder = asset::test::freshTempFolder();
    ASSERT_FALSE(writeAll(generateAll(), folder.string()).has_value());
    for (const char* model : {"models/pastry.obj", "models/pastry.gltf"}) {
        const auto result = asset::importModel((folder / model).string());
        ASSERT_TRUE(result.ok()) << result.diagnostics().str();
        const asset::MeshData pastry = generatePastry();
        // The tip rings each hold one vertex that no triangle uses; the importer drops those.
        const std::set<std::uint32_t> used(pastry.indices.begin(), pastry.indices.end());
        EXPECT_EQ(result->meshes.front().vertices.size(), used.size()) << model;
    }
}

}  // namespace
}  // namespace tessera::gen_assets
