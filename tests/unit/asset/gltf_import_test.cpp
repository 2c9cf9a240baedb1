// glTF import beyond meshes, on Khronos sample models from Debian's assimp-testmodels and the generated lantern:
// the node tree, materials in glTF's terms (matched to Assimp's reordered ones), samplers, texture transforms,
// embedded images, cameras, lights, animation, what is not supported (said with a position), and the
// package's invalid models (each a clean error or a safe load).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <glm/gtc/quaternion.hpp>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <webp/encode.h>

#include "tessera/asset/image_data.hpp"
#include "tessera/asset/model_import.hpp"

namespace tessera::asset {
namespace {

std::string sample(const std::string& relative) {
    const std::string path = "/usr/share/assimp/models/glTF2/" + relative;
    EXPECT_TRUE(std::filesystem::exists(path)) << path << " is missing: install Debian's assimp-testmodels (scripts/setup.sh does)";
    return path;
}

ModelData load(const std::string& path) {
    Result<ModelData> r = importModel(path);
    EXPECT_TRUE(r.ok()) << r.diagnostics().str();
    return r.ok() ? r.take() : ModelData{};
}

const ModelMaterial* material(const ModelData& m, const std::string& name) {
    for (const ModelMaterial& x : m.pbrMaterials)
        if (x.name == name) return &x;
    return nullptr;
}

int node(const ModelData& m, const std::string& name) {
    for (std::size_t i = 0; i < m.nodes.size(); ++i)
        if (m.nodes[i].name == name) return static_cast<int>(i);
    return -1;
}

// The material a node's first mesh draws with, by name.
std::string materialOfNode(const ModelData& m, const std::string& nodeName) {
    const int n = node(m, nodeName);
    if (n < 0 || m.nodes[static_cast<std::size_t>(n)].meshes.empty()) return "(no node)";
    const int mat = m.meshMaterial[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(n)].meshes.front())];
    return mat < 0 ? "(default)" : m.pbrMaterials[static_cast<std::size_t>(mat)].name;
}

TEST(GltfImport, MaterialsFollowTheDocumentNotAssimpsOrder) {
    // Assimp lists this file's materials in another order than the document; each node must still draw with its own.
    const ModelData m = load(sample("textureTransform/TextureTransformTest.gltf"));
    ASSERT_EQ(m.pbrMaterials.size(), 9u);
    EXPECT_EQ(m.pbrMaterials[3].name, "Rotation");  // the document's order
    for (const char* name : {"Offset U", "Offset V", "Offset UV", "Rotation", "Scale", "All"}) EXPECT_EQ(materialOfNode(m, name), name);
    EXPECT_EQ(materialOfNode(m, "Rotation - Correct"), "Correct");
    EXPECT_EQ(materialOfNode(m, "Rotation - Error"), "Error");
    const ModelMaterial* rotation = material(m, "Rotation");
    ASSERT_NE(rotation, nullptr);
    EXPECT_FLOAT_EQ(rotation->baseColorTexture.rotation, 0.39269908f);
    EXPECT_EQ(rotation->baseColorTexture.scale, glm::vec2(1.0f));
    const ModelMaterial* all = material(m, "All");
    ASSERT_NE(all, nullptr);
    EXPECT_EQ(all->baseColorTexture.offset, glm::vec2(-0.2f, -0.1f));
    EXPECT_EQ(all->baseColorTexture.scale, glm::vec2(1.5f));
    EXPECT_FLOAT_EQ(all->baseColorTexture.rotation, 0.3f);
    // The sampler: clamp both ways, linear without mipmaps.
    EXPECT_EQ(all->baseColorTexture.sampling.wrapU, TextureWrap::Clamp);
    EXPECT_EQ(all->baseColorTexture.sampling.wrapV, TextureWrap::Clamp);
    EXPECT_EQ(all->baseColorTexture.sampling.minify, TextureFilter::Linear);
    EXPECT_TRUE(all->baseColorTexture.image.ends_with("Arrow.png")) << all->baseColorTexture.image;
    // The node tree: the markers are children of their quads.
    const int marker = node(m, "Rotation - Correct");
    ASSERT_GE(marker, 0);
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(m.nodes[static_cast<std::size_t>(marker)].parent)].name, "Rotation");
    const glm::vec3 world(m.worldTransforms()[static_cast<std::size_t>(marker)][3]);
    EXPECT_NEAR(glm::length(world - glm::vec3(-1.1f - 0.0790482f, -0.55f - 0.5162675f, 0.01f)), 0.0f, 1e-5f);
}

// 2CylinderEngine repeats materials under a few names (34 materials, 8 names) and Assimp lists them in its own
// order: the colours drawn, counted over every mesh instance, must be the document's.
TEST(GltfImport, RepeatedMaterialNamesKeepTheirPrimitives) {
    const std::string path = sample("2CylinderEngine-glTF-Binary/2CylinderEngine.glb");
    std::ifstream in(path, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint32_t jsonBytes = 0;
    std::memcpy(&jsonBytes, bytes.data() + 12, 4);
    const nlohmann::json doc = nlohmann::json::parse(bytes.substr(20, jsonBytes));
    auto key = [](const glm::vec4& c) { return std::to_string(int(c.r * 1000)) + "," + std::to_string(int(c.g * 1000)) + "," + std::to_string(int(c.b * 1000)); };
    std::map<std::string, int> want, got;
    for (const auto& n : doc["nodes"]) {
        if (!n.contains("mesh")) continue;
        for (const auto& p : doc["meshes"][n["mesh"].get<std::size_t>()]["primitives"]) {
            const auto& c = doc["materials"][p["material"].get<std::size_t>()]["pbrMetallicRoughness"]["baseColorFactor"];
            ++want[key({c[0].get<float>(), c[1].get<float>(), c[2].get<float>(), 1.0f})];
        }
    }
    const ModelData m = load(path);
    for (const ModelNode& n : m.nodes)
        for (int mesh : n.meshes) {
            const int mat = m.meshMaterial[static_cast<std::size_t>(mesh)];
            ASSERT_GE(mat, 0);
            ++got[key(m.pbrMaterials[static_cast<std::size_t>(mat)].baseColor)];
        }
    EXPECT_EQ(got, want);
}

TEST(GltfImport, EmbeddedImagesAndSamplers) {
    const ModelData glb = load(sample("BoxTextured-glTF-Binary/BoxTextured.glb"));
    ASSERT_EQ(glb.images.size(), 1u);
    EXPECT_EQ(glb.images[0].name, glb.path + "|image0");
    ASSERT_GE(glb.images[0].encoded->size(), 8u);
    EXPECT_EQ(glb.images[0].encoded->substr(1, 3), "PNG");
    ASSERT_EQ(glb.pbrMaterials.size(), 1u);
    const ModelTexture& t = glb.pbrMaterials[0].baseColorTexture;
    EXPECT_EQ(t.image, glb.images[0].name);
    EXPECT_EQ(t.sampling.wrapU, TextureWrap::Repeat);
    EXPECT_EQ(t.sampling.minify, TextureFilter::Trilinear);  // NEAREST_MIPMAP_LINEAR: mipmapped
    EXPECT_EQ(t.sampling.magnify, TextureFilter::Linear);

    const ModelData gltf = load(sample("BoxTextured-glTF/BoxTextured.gltf"));
    EXPECT_TRUE(gltf.images.empty());
    const ModelTexture& file = gltf.pbrMaterials[0].baseColorTexture;
    EXPECT_EQ(file.image, "/usr/share/assimp/models/glTF2/BoxTextured-glTF/CesiumLogoFlat.png");
    EXPECT_EQ(file.sampling.wrapU, TextureWrap::Mirror);
    EXPECT_EQ(file.sampling.wrapV, TextureWrap::Clamp);
    // The buffer file is one of the model's files (hot reload watches it).
    EXPECT_NE(std::find(gltf.files.begin(), gltf.files.end(), "/usr/share/assimp/models/glTF2/BoxTextured-glTF/BoxTextured0.bin"), gltf.files.end());
    // The root node turns the Z-up mesh to Y-up: -90 degrees about X.
    ASSERT_EQ(gltf.nodes.size(), 2u);
    EXPECT_EQ(gltf.nodes[1].parent, 0);
    const glm::vec3 up = glm::vec3(gltf.nodes[0].local() * glm::vec4(0, 0, 1, 0));
    EXPECT_NEAR(glm::length(up - glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
}

TEST(GltfImport, TwoUvSetsAndDoubleSided) {
    const ModelData m = load(sample("BoxTexcoords-glTF/boxTexcoords.gltf"));
    ASSERT_EQ(m.pbrMaterials.size(), 1u);
    const ModelMaterial& mat = m.pbrMaterials[0];
    EXPECT_TRUE(mat.doubleSided);
    EXPECT_EQ(mat.baseColorTexture.uvSet, 0);
    EXPECT_EQ(mat.metallicRoughnessTexture.uvSet, 1);
    // TEXCOORD_1 arrives as the second set, apart from the first.
    std::size_t differ = 0, total = 0;
    for (const MeshData& mesh : m.meshes)
        for (const Vertex& v : mesh.vertices) {
            ++total;
            differ += glm::length(v.uv1 - v.uv) > 1e-3f;
        }
    EXPECT_GT(total, 0u);
    EXPECT_GT(differ, total / 4) << "uv1 is not a copy of uv";
}

TEST(GltfImport, ClearCoatFactorsAndTextures) {
    const ModelData m = load(sample("ClearCoat-glTF/ClearCoatTest.gltf"));
    const ModelMaterial* base = material(m, "Simple_Base");
    const ModelMaterial* coated = material(m, "Simple_Coated");
    const ModelMaterial* partial = material(m, "Partial_Coated");
    const ModelMaterial* normals = material(m, "CoatNorm_Coated");
    ASSERT_TRUE(base && coated && partial && normals);
    EXPECT_FALSE(base->clearcoat);
    EXPECT_TRUE(coated->clearcoat);
    EXPECT_FLOAT_EQ(coated->clearcoatFactor, 1.0f);
    EXPECT_FLOAT_EQ(coated->clearcoatRoughness, 0.03f);
    EXPECT_TRUE(partial->clearcoatTexture.present());
    EXPECT_TRUE(normals->clearcoatNormalTexture.present());
    EXPECT_FALSE(normals->clearcoatTexture.present());
}

TEST(GltfImport, CamerasAttachToTheirNodes) {
    const ModelData m = load(sample("cameras/Cameras.gltf"));
    ASSERT_EQ(m.cameras.size(), 2u);
    EXPECT_FALSE(m.cameras[0].orthographic);
    EXPECT_FLOAT_EQ(m.cameras[0].yfov, 0.7f);
    EXPECT_FLOAT_EQ(m.cameras[0].znear, 0.01f);
    EXPECT_FLOAT_EQ(m.cameras[0].zfar, 100.0f);
    EXPECT_FLOAT_EQ(m.cameras[0].aspect, 1.0f);  // aspectRatio
    EXPECT_TRUE(m.cameras[1].orthographic);
    EXPECT_FLOAT_EQ(m.cameras[1].ymag, 1.0f);
    EXPECT_FLOAT_EQ(m.cameras[1].aspect, 1.0f);  // xmag / ymag
    for (const ModelCamera& c : m.cameras) {
        ASSERT_GE(c.node, 0);
        const glm::vec3 at(m.worldTransforms()[static_cast<std::size_t>(c.node)][3]);
        EXPECT_NEAR(glm::length(at - glm::vec3(0.5f, 0.5f, 3.0f)), 0.0f, 1e-5f);
    }
}

TEST(GltfImport, LanternTreeLightCameraAndAnimation) {
    const ModelData m = load("data/models/lantern.gltf");
    const int globe = node(m, "globe"), arm = node(m, "arm"), root = node(m, "lantern");
    ASSERT_TRUE(globe >= 0 && arm >= 0 && root >= 0);
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(globe)].parent, arm);
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(arm)].parent, root);
    ASSERT_EQ(m.lights.size(), 1u);
    EXPECT_EQ(m.lights[0].node, globe);
    EXPECT_EQ(m.lights[0].type, ModelLightType::Point);
    EXPECT_FLOAT_EQ(m.lights[0].intensity, 2.0f);
    EXPECT_FLOAT_EQ(m.lights[0].range, 6.0f);
    ASSERT_EQ(m.cameras.size(), 1u);
    EXPECT_EQ(m.nodes[static_cast<std::size_t>(m.cameras[0].node)].name, "viewer");
    const ModelMaterial* glow = material(m, "Glow");
    ASSERT_NE(glow, nullptr);
    EXPECT_FLOAT_EQ(glow->emissiveStrength, 2.0f);
    ASSERT_EQ(m.animations.size(), 1u);
    const ModelAnimation& swing = m.animations[0];
    EXPECT_EQ(swing.name, "swing");
    EXPECT_FLOAT_EQ(swing.duration, 2.0f);
    ASSERT_EQ(swing.channels.size(), 1u);
    EXPECT_EQ(swing.channels[0].node, arm);
    EXPECT_EQ(swing.channels[0].property, AnimationChannel::Property::Rotation);
    ASSERT_EQ(swing.channels[0].times.size(), 5u);
    // Sampled between keys: slerp, 45 degrees at 0.25 s; looping past the end.
    for (const auto& [t, degrees] : {std::pair{0.25f, 45.0f}, std::pair{1.25f, 225.0f}, std::pair{2.25f, 45.0f}}) {
        std::vector<ModelNode> pose = m.nodes;
        sampleAnimation(swing, t, pose);
        const glm::vec3 x = glm::mat3_cast(pose[static_cast<std::size_t>(arm)].rotation) * glm::vec3(1, 0, 0);
        const float angle = glm::degrees(std::atan2(-x.z, x.x));
        EXPECT_NEAR(std::remainder(angle - degrees, 360.0f), 0.0f, 1e-3f) << "t = " << t;
    }
}

TEST(GltfImport, UnsupportedFeaturesAreSaidOnceWithAPosition) {
    // Skins are supported (animation_test.cpp): no word about them.
    auto skin = importModel(sample("simple_skin/simple_skin.gltf"));
    ASSERT_TRUE(skin.ok()) << skin.diagnostics().str();
    EXPECT_EQ(skin.diagnostics().str(), "");
    EXPECT_TRUE(std::any_of(skin->meshSkins.begin(), skin->meshSkins.end(), [](const ModelSkin& s) { return !s.joints.empty(); }));

    auto morph = importModel(sample("glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf"));
    ASSERT_TRUE(morph.ok()) << morph.diagnostics().str();
    EXPECT_EQ(morph.diagnostics().str(), "") << "morph targets are supported (animation_test.cpp)";
    EXPECT_TRUE(std::any_of(morph->meshes.begin(), morph->meshes.end(), [](const MeshData& m) { return m.morphTargets.size() == 2; }));

}

// KHR_materials_pbrSpecularGlossiness (archived, still in older files) is converted on import: a dielectric with
// KHR_materials_specular whose f0 is the specular colour (specularColorFactor = specular / 0.04, above 1 as that
// extension allows), roughness 1 - glossiness, the diffuse colour and texture as the base colour's. Nothing to warn of.
TEST(GltfImport, SpecularGlossinessBecomesMetalRoughnessWithSpecular) {
    auto specGloss = importModel(sample("BoxTextured-glTF-pbrSpecularGlossiness/BoxTextured.gltf"));
    ASSERT_TRUE(specGloss.ok()) << specGloss.diagnostics().str();
    EXPECT_EQ(specGloss.diagnostics().str(), "");
    ASSERT_EQ(specGloss->pbrMaterials.size(), 1u);
    const ModelMaterial& m = specGloss->pbrMaterials[0];
    EXPECT_TRUE(m.specularGlossiness);
    EXPECT_TRUE(m.specular);
    EXPECT_EQ(m.metallic, 0.0f);
    EXPECT_NEAR(m.roughness, 0.0f, 1e-6f);  // glossiness 1
    EXPECT_NEAR(m.specularColor.r, 0.2f / 0.04f, 1e-4f);  // f0 0.2 = 0.04 x 5
    EXPECT_NEAR(m.ior, 1.5f, 1e-6f);
    EXPECT_TRUE(m.baseColorTexture.present());
    EXPECT_EQ(m.baseColor, glm::vec4(1.0f));
    EXPECT_FALSE(m.specularGlossinessTexture.present());
}

// The package's invalid models: each is refused with a message naming the file, or loads safely.
TEST(GltfImport, InvalidSampleModelsAreCleanErrors) {
    struct Case {
        const char* file;
        const char* message;  // empty: it loads
    };
    const Case cases[] = {
        {"IndexOutOfRange/IndexOutOfRange.gltf", "meshes[0].primitives[0]: 1 of 36 indices are out of range"},
        {"IndexOutOfRange/AllIndicesOutOfRange.gltf", "36 of 36 indices are out of range"},
        {"BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb", "non-finite coordinate"},
        {"MissingBin/BoxTextured.gltf", "refers to 'BoxTextured0.bin', which does not exist"},
        {"RecursiveNodes/RecursiveNodes.gltf", "cycle"},
        {"TestNoRootNode/NoScene.gltf", "scene 0"},
        {"TestNoRootNode/SceneWithoutNodes.gltf", "no meshes"},
        {"wrongTypes/badArray.gltf", "'primitives' is not an array"},
        {"wrongTypes/badExtension.gltf", "KHR_texture_transform"},
        {"wrongTypes/badNumber.gltf", "\"scale\" was not of type \"number\""},
        {"wrongTypes/badObject.gltf", "pbrMetallicRoughness"},
        {"wrongTypes/badString.gltf", "\"name\" was not of type \"string\""},
        {"wrongTypes/badUint.gltf", "not a non-negative integer"},
        {"SchemaFailures/sceneWrongType.gltf", "'scene' that is not a non-negative integer"},
        {"IncorrectVertexArrays/Cube.gltf", "which has only 514"},
        {"issue_3269/texcoord_crash.gltf", "TEXCOORD_1"},
        {"BoxBadNormals-glTF-Binary/BoxBadNormals.glb", ""},
        {"draco/2CylinderEngine.gltf", ""},
    };
    for (const Case& c : cases) {
        const std::string path = sample(c.file);
        auto r = importModel(path);
        if (c.message[0] == '\0') {
            EXPECT_TRUE(r.ok()) << c.file << ": " << r.diagnostics().str();
            continue;
        }
        ASSERT_FALSE(r.ok()) << c.file << " loaded";
        EXPECT_NE(r.diagnostics().str().find(c.message), std::string::npos) << c.file << ": " << r.diagnostics().str();
        for (const Diagnostic& d : r.diagnostics().items()) EXPECT_EQ(d.pos.file, path) << c.file << ": every message names the file";
    }
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// KHR_draco_mesh_compression (decoded by Debian's Assimp): every mesh of the Draco sample has the uncompressed
// sample's vertices (the same 2CylinderEngine, as a .glb), each within half the position quantization step per axis.
TEST(GltfImport, DracoCompressedMeshesDecodeToTheUncompressedVertices) {
    const Result<ModelData> draco = importModel(sample("draco/2CylinderEngine.gltf"));
    ASSERT_TRUE(draco.ok()) << draco.diagnostics().str();
    EXPECT_FALSE(draco.diagnostics().contains("KHR_draco_mesh_compression")) << draco.diagnostics().str();
    const ModelData plain = load(sample("2CylinderEngine-glTF-Binary/2CylinderEngine.glb"));
    ASSERT_EQ(draco->meshes.size(), plain.meshes.size());
    double worstSteps = 0.0;
    std::size_t compared = 0, dropped = 0;
    for (std::size_t m = 0; m < plain.meshes.size(); ++m) {
        const MeshData& a = draco->meshes[m];
        const MeshData& b = plain.meshes[m];
        // Quantizing can put two corners of a thin triangle on one grid point; the importer drops such triangles.
        EXPECT_LE(a.indices.size(), b.indices.size()) << "mesh " << m;
        EXPECT_GE(a.indices.size() * 100, b.indices.size() * 99) << "mesh " << m;
        dropped += (b.indices.size() - std::min(a.indices.size(), b.indices.size())) / 3;
        const Bounds box = b.bounds();
        const glm::vec3 extent = box.max - box.min;
        const float extentMax = std::max({extent.x, extent.y, extent.z});
        // Draco quantizes positions on a grid over the mesh's largest extent; the sample was written by gltf-pipeline,
        // whose default is 11 bits. Rounding to the grid moves a vertex by at most half a step per axis.
        const float step = extentMax / float((1 << 11) - 1);
        for (const Vertex& v : a.vertices) {
            float nearest = 1e30f;
            for (const Vertex& w : b.vertices) nearest = std::min(nearest, glm::length(v.position - w.position));
            worstSteps = std::max(worstSteps, double(nearest / step));
            ++compared;
        }
    }
    std::printf("Draco: %zu vertices of %zu meshes, worst distance to the uncompressed mesh %.2f quantization steps; %zu triangles "
                "made degenerate by quantization\n", compared, plain.meshes.size(), worstSteps, dropped);
    EXPECT_GT(compared, 1000u);
    EXPECT_LE(worstSteps, std::sqrt(3.0) / 2.0 + 0.01);
}

// KHR_materials_ior and KHR_materials_specular as the generated grid writes them; absent, the core's values.
TEST(GltfImport, IorAndSpecularAreReadAsWritten) {
    const ModelData m = load("data/models/ior_specular_grid.gltf");
    ASSERT_EQ(m.pbrMaterials.size(), 20u);
    const ModelMaterial& smoothIor3 = m.pbrMaterials[4];
    EXPECT_TRUE(smoothIor3.specular);
    EXPECT_FLOAT_EQ(smoothIor3.ior, 3.0f);
    EXPECT_FLOAT_EQ(smoothIor3.specularFactor, 1.0f);
    const ModelMaterial& weak = m.pbrMaterials[11];
    EXPECT_TRUE(weak.specular);
    EXPECT_FLOAT_EQ(weak.ior, 1.5f);
    EXPECT_FLOAT_EQ(weak.specularFactor, 0.25f);
    const ModelMaterial& red = m.pbrMaterials[15];
    EXPECT_FLOAT_EQ(red.ior, 2.0f);
    EXPECT_EQ(red.specularColor, glm::vec3(1.0f, 0.1f, 0.1f));
    const ModelData plain = load(sample("BoxTextured-glTF/BoxTextured.gltf"));
    ASSERT_FALSE(plain.pbrMaterials.empty());
    EXPECT_FALSE(plain.pbrMaterials[0].specular);
    EXPECT_FLOAT_EQ(plain.pbrMaterials[0].ior, 1.5f);
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// Texture sources beyond PNG and JPEG: EXT_texture_webp's image is preferred to the plain fallback (decoded by
// libwebp); a KHR_texture_basisu (KTX2) image cannot be decoded, so its fallback is used, and a texture with only a
// KTX2 image is left out with a warning that says why.
TEST(GltfImport, WebpTexturesAreReadAndKtx2OnesFallBack) {
    namespace fs = std::filesystem;
    const fs::path from = fs::path(sample("BoxTextured-glTF/BoxTextured.gltf")).parent_path();
    const fs::path folder = fs::temp_directory_path() / "tessera_gltf_texture_sources";
    fs::create_directories(folder);
    for (const char* file : {"BoxTextured0.bin", "CesiumLogoFlat.png"}) fs::copy_file(from / file, folder / file, fs::copy_options::overwrite_existing);
    {
        const std::uint8_t rgb[6] = {200, 40, 10, 20, 220, 30};  // 2 x 1, encoded by libwebp
        std::uint8_t* encoded = nullptr;
        const std::size_t size = WebPEncodeLosslessRGB(rgb, 2, 1, 6, &encoded);
        ASSERT_GT(size, 0u);
        std::ofstream(folder / "logo.webp", std::ios::binary).write(reinterpret_cast<const char*>(encoded), static_cast<std::streamsize>(size));
        WebPFree(encoded);
    }
    std::ofstream(folder / "logo.ktx2", std::ios::binary) << "\xabKTX 20\xbb\r\n\x1a\n";
    nlohmann::json doc = nlohmann::json::parse(std::ifstream(from / "BoxTextured.gltf"));
    doc["images"].push_back({{"uri", "logo.webp"}});
    doc["images"].push_back({{"uri", "logo.ktx2"}});
    auto load = [&](const std::string& name) {
        std::ofstream(folder / name) << doc.dump(1);
        return importModel((folder / name).string());
    };
    doc["extensionsUsed"] = {"EXT_texture_webp"};
    doc["textures"][0]["extensions"] = {{"EXT_texture_webp", {{"source", 1}}}};
    auto webp = load("webp.gltf");
    ASSERT_TRUE(webp.ok()) << webp.diagnostics().str();
    EXPECT_EQ(webp.diagnostics().str(), "");
    EXPECT_EQ(fs::path(webp->pbrMaterials[0].baseColorTexture.image).filename(), "logo.webp");
    const Result<ImageData> pixels = loadImage(webp->pbrMaterials[0].baseColorTexture.image);
    ASSERT_TRUE(pixels.ok()) << pixels.diagnostics().str();
    EXPECT_EQ(pixels->width, 2);
    EXPECT_EQ(pixels->sample(1, 0, 1), 220.0f / 255.0f);

    doc["extensionsUsed"] = {"KHR_texture_basisu"};
    doc["textures"][0]["extensions"] = {{"KHR_texture_basisu", {{"source", 2}}}};
    auto fallback = load("basisu_fallback.gltf");
    ASSERT_TRUE(fallback.ok()) << fallback.diagnostics().str();
    EXPECT_EQ(fs::path(fallback->pbrMaterials[0].baseColorTexture.image).filename(), "CesiumLogoFlat.png");
    EXPECT_TRUE(fallback.diagnostics().contains("KHR_texture_basisu, which the engine does not implement: KTX2")) << fallback.diagnostics().str();

    doc["extensionsRequired"] = {"KHR_texture_basisu"};
    doc["textures"][0].erase("source");
    EXPECT_FALSE(load("basisu_required.gltf").ok()) << "a required extension the engine lacks";
    doc.erase("extensionsRequired");
    auto only = load("basisu_only.gltf");
    ASSERT_TRUE(only.ok()) << only.diagnostics().str();
    EXPECT_FALSE(only->pbrMaterials[0].baseColorTexture.present());
    EXPECT_TRUE(only.diagnostics().contains("has only a KTX2 image (KHR_texture_basisu), which the engine cannot decode")) << only.diagnostics().str();
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

glm::mat4 worldOf(const ModelData& m, int node) {
    glm::mat4 world(1.0f);
    for (int n = node; n >= 0; n = m.nodes[static_cast<std::size_t>(n)].parent) world = m.nodes[static_cast<std::size_t>(n)].local() * world;
    return world;
}

// KHR_mesh_quantization and EXT_meshopt_compression (tests/data/models/meshopt, written by gltfpack from the pastry):
// every vertex, in world space (gltfpack dequantizes through the node's scale), lies within half a quantization step
// per axis of one of the uncompressed pastry's, its normal within the 8-bit quantization of one there, and the
// triangles are all there.
TEST(GltfImport, QuantizedAndMeshoptCompressedFilesDecodeToTheUncompressedMesh) {
    const ModelData original = load("data/models/pastry.gltf");
    ASSERT_EQ(original.meshes.size(), 1u);
    const MeshData& reference = original.meshes[0];
    const Bounds box = reference.bounds();
    const glm::vec3 extent = box.max - box.min;
    const float step = std::max({extent.x, extent.y, extent.z}) / float((1 << 14) - 1);  // gltfpack -vp 14 (its default)
    for (const char* file : {"pastry_quantized.gltf", "pastry_meshopt.glb", "pastry_meshopt_cc.gltf"}) {
        Result<ModelData> packed = importModel(std::string("tests/data/models/meshopt/") + file);
        ASSERT_TRUE(packed.ok()) << file << ": " << packed.diagnostics().str();
        EXPECT_EQ(packed.diagnostics().str(), "") << file;
        ASSERT_EQ(packed->meshes.size(), 1u);
        const MeshData& mesh = packed->meshes[0];
        EXPECT_EQ(mesh.indices.size(), reference.indices.size()) << file;
        int node = -1;
        for (std::size_t n = 0; n < packed->nodes.size(); ++n)
            if (!packed->nodes[n].meshes.empty()) node = static_cast<int>(n);
        ASSERT_GE(node, 0);
        const glm::mat4 world = worldOf(*packed, node);
        const glm::mat3 normalMatrix = glm::transpose(glm::inverse(glm::mat3(world)));
        double worstSteps = 0.0, worstNormalDegrees = 0.0;
        for (const Vertex& v : mesh.vertices) {
            const glm::vec3 p = glm::vec3(world * glm::vec4(v.position, 1.0f));
            const glm::vec3 n = glm::normalize(normalMatrix * v.normal);
            float nearest = 1e30f;
            const Vertex* match = nullptr;
            for (const Vertex& w : reference.vertices)
                if (const float d = glm::length(p - w.position); d < nearest) nearest = d, match = &w;
            worstSteps = std::max(worstSteps, double(nearest / step));
            worstNormalDegrees = std::max(worstNormalDegrees, double(glm::degrees(std::acos(std::clamp(glm::dot(n, match->normal), -1.0f, 1.0f)))));
        }
        std::printf("%s: %zu vertices, worst %.2f quantization steps from the uncompressed mesh, normals within %.2f degrees\n", file,
                    mesh.vertices.size(), worstSteps, worstNormalDegrees);
        EXPECT_LE(worstSteps, std::sqrt(3.0) / 2.0 + 0.01) << file;
        // An 8-bit signed component is within 1/254 of the true one: under a degree for a unit normal. gltfpack -cc
        // stores normals octahedrally in 8 bits a component: half a grid step (1/255) on each axis of the octahedron,
        // stretched up to twice where it folds, is 2 sqrt(2) / 255 rad = 1.27 degrees.
        EXPECT_LT(worstNormalDegrees, std::string(file) == "pastry_meshopt_cc.gltf" ? 1.27 : 1.0) << file;
    }
}

// Compressed data that cannot be decoded is an error at its buffer view, not a mesh of zeros.
TEST(GltfImport, MeshoptDataThatCannotBeDecodedIsAnErrorAtItsView) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::temp_directory_path() / "tessera_meshopt_damaged";
    fs::create_directories(folder);
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("tests/data/models/meshopt/pastry_meshopt_cc.gltf"));
    std::ifstream in("tests/data/models/meshopt/pastry_meshopt_cc.bin", std::ios::binary);
    std::string bin((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    bin[0] = 0;  // the first view's stream header (meshoptimizer's vertex codec starts with 0xA0)
    std::ofstream(folder / "pastry_meshopt_cc.bin", std::ios::binary) << bin;
    std::ofstream(folder / "damaged.gltf") << doc.dump(1);
    const Result<ModelData> damaged = importModel((folder / "damaged.gltf").string());
    ASSERT_FALSE(damaged.ok());
    EXPECT_TRUE(damaged.diagnostics().contains("bufferViews[0]: its meshopt-compressed data cannot be decoded")) << damaged.diagnostics().str();
    EXPECT_GT(damaged.diagnostics().items().front().pos.line, 0) << damaged.diagnostics().str();

    doc["bufferViews"][1]["extensions"]["EXT_meshopt_compression"]["filter"] = "SPIRAL";
    std::ofstream(folder / "pastry_meshopt_cc.bin", std::ios::binary) << std::ifstream("tests/data/models/meshopt/pastry_meshopt_cc.bin", std::ios::binary).rdbuf();
    std::ofstream(folder / "filter.gltf") << doc.dump(1);
    const Result<ModelData> filter = importModel((folder / "filter.gltf").string());
    ASSERT_FALSE(filter.ok());
    EXPECT_TRUE(filter.diagnostics().contains("bufferViews[1]: its meshopt-compressed data has filter 'SPIRAL'")) << filter.diagnostics().str();
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// EXT_mesh_gpu_instancing: each instance a child of its node with the instance's transform and the node's mesh (the
// node drawing none itself); KHR_node_visibility: the file's visible flags, and the pointer that animates one.
TEST(GltfImport, GpuInstancesBecomeChildNodesAndVisibilityIsRead) {
    const ModelData m = load("data/models/node_extensions.gltf");
    const int boxes = node(m, "boxes"), lamp = node(m, "lamp"), bulb = node(m, "bulb");
    ASSERT_GE(boxes, 0);
    ASSERT_GE(lamp, 0);
    ASSERT_GE(bulb, 0);
    EXPECT_TRUE(m.nodes[static_cast<std::size_t>(boxes)].meshes.empty()) << "the instanced node draws only through its instances";
    const glm::vec3 translations[] = {{-3, 0, 0}, {-1, 0, 0}, {1, 0, 0}, {3, 0, 0}};
    const glm::vec3 scales[] = {{1, 1, 1}, {1, 1, 1}, {0.5f, 0.5f, 0.5f}, {1, 2, 1}};
    for (int i = 0; i < 4; ++i) {
        const int n = node(m, "boxes instance " + std::to_string(i));
        ASSERT_GE(n, 0) << i;
        const ModelNode& instance = m.nodes[static_cast<std::size_t>(n)];
        EXPECT_EQ(instance.parent, boxes);
        EXPECT_EQ(instance.meshes.size(), 1u);
        EXPECT_EQ(instance.translation, translations[i]);
        EXPECT_EQ(instance.scale, scales[i]);
        EXPECT_NEAR(glm::degrees(glm::angle(instance.rotation)), i == 1 ? 45.0f : 0.0f, 1e-3f) << i;
    }
    EXPECT_FALSE(m.nodes[static_cast<std::size_t>(lamp)].visible);
    EXPECT_TRUE(m.nodes[static_cast<std::size_t>(bulb)].visible);
    ASSERT_EQ(m.animations.size(), 1u);
    ASSERT_EQ(m.animations[0].channels.size(), 1u);
    const AnimationChannel& show = m.animations[0].channels[0];
    EXPECT_EQ(show.property, AnimationChannel::Property::Visible);
    EXPECT_EQ(show.node, lamp);
    std::vector<ModelNode> pose = m.nodes;
    sampleAnimationAt(m.animations[0], 0.5f, pose);
    EXPECT_FALSE(pose[static_cast<std::size_t>(lamp)].visible);
    sampleAnimationAt(m.animations[0], 1.5f, pose);
    EXPECT_TRUE(pose[static_cast<std::size_t>(lamp)].visible);
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// KHR_materials_transmission and KHR_materials_volume as the generated grid writes them (volume only with transmission).
TEST(GltfImport, TransmissionAndVolumeAreReadAsWritten) {
    const ModelData m = load("data/models/transmission_grid.gltf");
    ASSERT_EQ(m.pbrMaterials.size(), 16u);  // 15 spheres and the board
    const ModelMaterial& half = m.pbrMaterials[2];
    EXPECT_TRUE(half.transmission);
    EXPECT_FLOAT_EQ(half.transmissionFactor, 0.5f);
    EXPECT_FLOAT_EQ(half.thickness, 0.0f) << "thin-walled without KHR_materials_volume";
    const ModelMaterial& orange = m.pbrMaterials[11];
    EXPECT_FLOAT_EQ(orange.thickness, 0.9f);
    EXPECT_FLOAT_EQ(orange.attenuationDistance, 0.6f);
    EXPECT_EQ(orange.attenuationColor, glm::vec3(1.0f, 0.55f, 0.2f));
    EXPECT_FALSE(orange.specular);
    EXPECT_TRUE(m.pbrMaterials[14].specular) << "the ior 2 sphere";
    EXPECT_FLOAT_EQ(m.pbrMaterials[14].ior, 2.0f);
    EXPECT_FALSE(m.pbrMaterials[15].transmission) << "the board";
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

TEST(GltfImport, SheenIsReadAsWritten) {
    const ModelData m = load("data/models/sheen_grid.gltf");
    ASSERT_EQ(m.pbrMaterials.size(), 20u);
    const ModelMaterial& red = m.pbrMaterials[7];
    EXPECT_TRUE(red.sheen);
    EXPECT_EQ(red.sheenColor, glm::vec3(1.0f, 0.2f, 0.1f));
    EXPECT_FLOAT_EQ(red.sheenRoughness, 0.5f);
    EXPECT_FALSE(load(sample("BoxTextured-glTF/BoxTextured.gltf")).pbrMaterials[0].sheen);
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

TEST(GltfImport, VariantsMapPrimitivesToMaterials) {
    const ModelData m = load("data/models/variants.gltf");
    EXPECT_EQ(m.variants, (std::vector<std::string>{"green", "blue", "red again"}));
    ASSERT_EQ(m.meshVariants.size(), 1u);
    EXPECT_EQ(m.meshVariants[0], (std::vector<int>{1, 2, -1}));
    EXPECT_EQ(m.pbrMaterials[1].name, "green");
}

}  // namespace
}  // namespace tessera::asset

namespace tessera::asset {
namespace {

// Every scene of a file: ModelImportLimits::scene (a scene's `model: {scene: ...}`) imports that scene's nodes, by name
// or index; an unknown one is an error listing what the file has.
TEST(GltfImport, AChosenSceneIsImported) {
    namespace fs = std::filesystem;
    const fs::path folder = fs::temp_directory_path() / "tessera_gltf_scenes";
    fs::create_directories(folder);
    nlohmann::json doc = nlohmann::json::parse(std::ifstream("data/models/interpolation.gltf"));
    const std::size_t nodes = doc["scenes"][0]["nodes"].size();
    ASSERT_GT(nodes, 2u);
    doc["scenes"][0]["name"] = "all";
    doc["scenes"].push_back({{"name", "first two"}, {"nodes", {doc["scenes"][0]["nodes"][0], doc["scenes"][0]["nodes"][1]}}});
    const std::string path = (folder / "scenes.gltf").string();
    std::ofstream(path) << doc.dump(1);
    const ModelData all = load(path);
    auto meshNodes = [](const ModelData& m) {
        return std::count_if(m.nodes.begin(), m.nodes.end(), [](const ModelNode& n) { return !n.meshes.empty(); });
    };
    for (const char* choice : {"first two", "1"}) {
        Result<ModelData> two = importModel(path, {.scene = choice});
        ASSERT_TRUE(two.ok()) << two.diagnostics().str();
        EXPECT_EQ(meshNodes(*two), 2) << choice;
        EXPECT_GT(meshNodes(all), 2) << choice;
    }
    const Result<ModelData> none = importModel(path, {.scene = "second"});
    ASSERT_FALSE(none.ok());
    EXPECT_TRUE(none.diagnostics().contains("model has no scene 'second' (it has 0 'all', 1 'first two')")) << none.diagnostics().str();
}

}  // namespace
}  // namespace tessera::asset
