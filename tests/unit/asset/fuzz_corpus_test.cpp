// The hostile inputs of issue #39 that seed fuzz_gltf and fuzz_hdr (tests/data/fuzz, written by make_corpus.py),
// replayed through the importer and the .hdr decoder: each gives its message (an error, or a warning where the
// model still loads), none crashes. Under ASan/UBSan in the sanitizer configuration.
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tessera/asset/hdr_image.hpp"
#include "tessera/asset/model_import.hpp"

namespace tessera::asset {
namespace {

namespace fs = std::filesystem;

struct Expected {
    bool loads;             // imports (with a warning), or is refused (an error)
    const char* message;    // in the diagnostics
};

TEST(FuzzCorpus, EveryHostileGltfGivesItsMessage) {
    const std::map<std::string, Expected> expected = {
        {"case01_texture_transform_offset_of_one_number.gltf", {false, "KHR_texture_transform 'offset' that is not two numbers"}},
        {"case02_skin_without_inverse_bind_matrices.gltf", {true, ""}},
        {"case03_node_chain_1002_deep.gltf", {false, "levels below its root"}},
        {"case04_cubicspline_with_one_value_per_key.gltf", {false, "CUBICSPLINE needs 3 per key"}},
        {"case08_buffer_of_5_gib.gltf", {false, "the engine reads buffers of up to 1024 MiB"}},
        {"case10_backslash_uri_out_of_the_folder.gltf", {false, "refers to '..\\secret.bin', which"}},
        {"case11_base64_with_junk.gltf", {false, "base64"}},
        {"case11_duplicate_keys.gltf", {false, "repeats the key 'scene'"}},
        {"case11_sparse_index_out_of_range.gltf", {false, "indices are out of range"}},
        {"case12_directional_light_on_a_zero_scale_node.gltf", {true, ""}},  // the scene leaves the light out (tests/gl)
        {"case13_nan_translation_key.gltf", {false, "is not finite"}},
        {"case17_negative_light.gltf", {true, "negative"}},
        {"case19_min_version_3.gltf", {false, "asset.minVersion"}},
        {"case19_nan_key_time.gltf", {false, "key time 1 is not finite"}},
        {"case19_shear_matrix.gltf", {false, "shears"}},
        {"case19_texture_index_into_nothing.gltf", {false, "texture 5"}},
        {"case19_zero_rotation.gltf", {false, "'rotation' of zero length"}},
        {"case20_missing_texture.gltf", {true, "it is drawn without it"}},
        {"case22_byte_order_mark.gltf", {false, "byte order mark"}},
        {"case22_glb_json_chunk_unpadded.glb", {false, "not a multiple of 4, and the binary chunk follows it unpadded"}},
        {"case22_key_times_decreasing.gltf", {false, "key time 2 (1 s) is not after key 1 (2 s)"}},
        {"case22_strip_of_one_index.gltf", {false, "has 1 indices for a triangle strip (expected at least 3)"}},
        {"case22_zfar_before_znear.gltf", {false, "zfar 1 is not greater than znear 10"}},
        {"case36_default_scene_without_nodes.gltf", {false, "model contains no meshes: the scene it draws, scenes[0], has no nodes (scenes[1] 'full' has: choose it with model: {scene: ...})"}},
    };
    std::size_t replayed = 0;
    for (const auto& entry : fs::directory_iterator("tests/data/fuzz/gltf")) {
        const std::string name = entry.path().filename().string();
        SCOPED_TRACE(name);
        const auto it = expected.find(name);
        ASSERT_NE(it, expected.end()) << "a seed without an expected message: add it to this table";
        const Result<ModelData> result = importModel(entry.path().string());
        EXPECT_EQ(result.ok(), it->second.loads) << result.diagnostics().str();
        if (*it->second.message) {
            EXPECT_TRUE(result.diagnostics().contains(it->second.message)) << "expected '" << it->second.message << "' in:\n" << result.diagnostics().str();
        }
        ++replayed;
    }
    EXPECT_EQ(replayed, expected.size());
}

TEST(FuzzCorpus, EveryHostileHdrGivesItsMessage) {
    const std::map<std::string, const char*> expected = {
        {"case14_flat_and_run_length_scanlines_mixed.hdr", ""},
        {"truncated_scanline.hdr", "the data ends at scanline 4 of 4 (truncated file)"},
        {"run_past_the_scanline.hdr", "scanline 1 of 4 has a run past its end"},
    };
    std::size_t replayed = 0;
    for (const auto& entry : fs::directory_iterator("tests/data/fuzz/hdr")) {
        const std::string name = entry.path().filename().string();
        SCOPED_TRACE(name);
        const auto it = expected.find(name);
        ASSERT_NE(it, expected.end()) << "a seed without an expected message: add it to this table";
        const Result<ImageData> image = loadHdrImage(entry.path().string());
        EXPECT_EQ(image.ok(), *it->second == '\0') << image.diagnostics().str();
        if (*it->second) {
            EXPECT_TRUE(image.diagnostics().contains(it->second)) << image.diagnostics().str();
        }
        if (image.ok()) {  // the mixed file: grey everywhere (128 x 2^(129-136) = 1)
            for (int y = 0; y < image->height; ++y)
                for (int x = 0; x < image->width; ++x) EXPECT_EQ(image->sample(x, y, 1), 1.0f) << x << "," << y;
        }
        ++replayed;
    }
    EXPECT_EQ(replayed, expected.size());
}

}  // namespace
}  // namespace tessera::asset
