// libFuzzer target, structure-aware: a glTF document with its buffers embedded (data URIs) is mutated as JSON -
// a number swapped for an edge value, a key removed, an array element dropped or repeated, a string swapped for
// another glTF keyword, the bytes of a buffer mutated through its base64 text - so the inputs stay documents that get
// past the JSON parser into the preflight, the accessor checks, Assimp and the engine's own readers. Inputs that
// do not parse are mutated as bytes. Seeds: the project's and Khronos's .gltf files (scripts/fuzz.sh).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <unistd.h>
#include <vector>

#include <nlohmann/json.hpp>

#include "tessera/asset/model_import.hpp"

namespace fs = std::filesystem;
using Json = nlohmann::json;

extern "C" std::size_t LLVMFuzzerMutate(std::uint8_t* data, std::size_t size, std::size_t maxSize);

namespace {

// Every value of the document, parents before children (pointers stay valid while the document is not resized).
void collect(Json& value, std::vector<Json*>& out) {
    out.push_back(&value);
    if (value.is_object())
        for (auto& item : value.items()) collect(item.value(), out);
    else if (value.is_array())
        for (Json& item : value) collect(item, out);
}

const char* const kKeywords[] = {"CUBICSPLINE", "STEP", "LINEAR", "translation", "rotation", "scale", "weights", "pointer", "SCALAR", "VEC2",
                                 "VEC3", "VEC4", "MAT4", "BLEND", "MASK", "OPAQUE", "POSITION", "NORMAL", "TANGENT", "TEXCOORD_0", "JOINTS_0",
                                 "WEIGHTS_0", "COLOR_0", "../outside.bin", "/dev/zero", "a%2e%2e/b", "data:application/octet-stream;base64,AAAA",
                                 "KHR_texture_transform", "KHR_animation_pointer", "/materials/0/pbrMetallicRoughness/baseColorFactor", ""};
const double kNumbers[] = {0, 1, -1, 2, 3, 4, 0.5, 255, 256, 65535, 65536, 4294967295.0, 4294967296.0, 1e30, -1e30, 1e-30, 5120, 5121, 5123, 5125, 5126, 34962, 9728};

constexpr const char* kBase64Prefix = "base64,";

const char kBase64Alphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

// The bytes behind a base64 data URI, mutated through its text: characters replaced by others of the alphabet
// (6 bits each), four of them dropped or added (3 bytes), so the URI still decodes.
void mutateBase64(std::string& payload, std::mt19937& random) {
    if (payload.empty()) return;
    switch (random() % 4) {
        case 0:
            if (payload.size() >= 8) payload.erase(payload.size() - 4);
            break;
        case 1: payload += "AAAA"; break;
        default:
            for (unsigned i = 0, n = 1 + random() % 4; i < n; ++i) {
                char& c = payload[random() % payload.size()];
                if (c != '=') c = kBase64Alphabet[random() % 64];
            }
    }
}

// One structural edit; false when the chosen value offered none.
bool mutateOnce(Json& root, std::mt19937& random) {
    std::vector<Json*> values;
    collect(root, values);
    Json& v = *values[random() % values.size()];
    switch (v.type()) {
        case Json::value_t::number_integer:
        case Json::value_t::number_unsigned:
        case Json::value_t::number_float: {
            const unsigned pick = random() % 4;
            if (pick == 0) v = kNumbers[random() % std::size(kNumbers)];
            else if (pick == 1) v = v.get<double>() + static_cast<double>(static_cast<int>(random() % 5) - 2);
            else if (pick == 2) v = -v.get<double>();
            else v = static_cast<std::uint64_t>(random() % 8);
            return true;
        }
        case Json::value_t::string: {
            std::string s = v.get<std::string>();
            if (const std::size_t at = s.find(kBase64Prefix); s.rfind("data:", 0) == 0 && at != std::string::npos && random() % 2 == 0) {
                std::string payload = s.substr(at + std::strlen(kBase64Prefix));
                mutateBase64(payload, random);
                v = s.substr(0, at + std::strlen(kBase64Prefix)) + payload;
            } else {
                v = kKeywords[random() % std::size(kKeywords)];
            }
            return true;
        }
        case Json::value_t::object: {
            if (v.empty()) return false;
            auto it = v.begin();
            std::advance(it, static_cast<long>(random() % v.size()));
            if (random() % 3 == 0) v[it.key() + "_"] = *it;  // an unknown key beside a known one
            else v.erase(it);
            return true;
        }
        case Json::value_t::array: {
            if (v.empty()) {
                v.push_back(static_cast<std::uint64_t>(random() % 4));
                return true;
            }
            const std::size_t at = random() % v.size();
            if (random() % 2 == 0) v.erase(at);
            else v.push_back(v[at]);  // a repeated child, joint, channel...
            return true;
        }
        case Json::value_t::boolean: v = !v.get<bool>(); return true;
        default: return false;
    }
}

}  // namespace

extern "C" std::size_t LLVMFuzzerCustomMutator(std::uint8_t* data, std::size_t size, std::size_t maxSize, unsigned seed) {
    Json root = Json::parse(data, data + size, nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded() || !root.is_object()) return LLVMFuzzerMutate(data, size, maxSize);
    std::mt19937 random(seed);
    const unsigned edits = 1 + random() % 3;
    for (unsigned i = 0, tries = 0; i < edits && tries < 20; ++tries)
        if (mutateOnce(root, random)) ++i;
    const std::string text = root.dump();
    if (text.size() > maxSize) return LLVMFuzzerMutate(data, size, maxSize);
    std::memcpy(data, text.data(), text.size());
    return text.size();
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const fs::path folder = [] {
        const fs::path f = fs::temp_directory_path() / ("tessera_fuzz_gltf_" + std::to_string(::getpid()));
        fs::create_directories(f);
        return f;
    }();
    const fs::path path = folder / "m.gltf";
    std::ofstream(path, std::ios::binary).write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    tessera::asset::ModelImportLimits limits;
    limits.maxVertices = 200'000;
    (void)tessera::asset::importModel(path.string(), limits);
    return 0;
}
