#include "gltf_normalize.hpp"

#include <cstring>
#include <map>

#include <meshoptimizer.h>

#include "gltf_animation.hpp"
#include "gltf_document.hpp"
#include "json_locate.hpp"

namespace tessera::asset::detail {

namespace {

using Json = nlohmann::json;

constexpr std::uint64_t kMaxDecodedViewBytes = 1ull << 30;  // as buffers (gltf_checker.hpp)

std::string base64(const std::string& bytes) {
    static const char* kTable = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    std::string out;
    out.reserve((bytes.size() + 2) / 3 * 4);
    for (std::size_t i = 0; i < bytes.size(); i += 3) {
        const std::uint32_t n = (static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i])) << 16) |
                                (i + 1 < bytes.size() ? static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 1])) << 8 : 0u) |
                                (i + 2 < bytes.size() ? static_cast<std::uint32_t>(static_cast<std::uint8_t>(bytes[i + 2])) : 0u);
        out += kTable[(n >> 18) & 63];
        out += kTable[(n >> 12) & 63];
        out += i + 1 < bytes.size() ? kTable[(n >> 6) & 63] : '=';
        out += i + 2 < bytes.size() ? kTable[n & 63] : '=';
    }
    return out;
}

std::uint64_t unsignedOr(const Json& object, const char* key, std::uint64_t fallback) {
    return object.contains(key) && object[key].is_number_unsigned() ? object[key].get<std::uint64_t>() : fallback;
}

// Appends `bytes` to the document's decoded buffer (4-byte aligned); returns the offset.
std::size_t append(std::string& buffer, const void* bytes, std::size_t size) {
    while (buffer.size() % 4 != 0) buffer += '\0';
    const std::size_t at = buffer.size();
    buffer.append(static_cast<const char*>(bytes), size);
    return at;
}

// Decodes one compressed view into `decoded`; "" or why it cannot be.
std::string decodeView(const Json& ext, const GltfBuffers& buffers, std::string& decoded, std::size_t& offset) {
    const std::uint64_t count = unsignedOr(ext, "count", 0), stride = unsignedOr(ext, "byteStride", 0);
    const std::uint64_t source = unsignedOr(ext, "buffer", ~0ull), from = unsignedOr(ext, "byteOffset", 0), length = unsignedOr(ext, "byteLength", 0);
    const std::string mode = ext.contains("mode") && ext["mode"].is_string() ? ext["mode"].get<std::string>() : "";
    const std::string filter = ext.contains("filter") && ext["filter"].is_string() ? ext["filter"].get<std::string>() : "NONE";
    if (count == 0 || stride == 0) return "has no count or byteStride";
    if (count * stride > kMaxDecodedViewBytes || count > kMaxDecodedViewBytes) return "decodes to more than 1 GiB";
    if (mode == "ATTRIBUTES") {
        if (stride % 4 != 0 || stride > 256) return "has byteStride " + std::to_string(stride) + " (ATTRIBUTES take a multiple of 4 up to 256)";
    } else if (mode == "TRIANGLES" || mode == "INDICES") {
        if (stride != 2 && stride != 4) return "has byteStride " + std::to_string(stride) + " (" + mode + " take 2 or 4)";
        if (mode == "TRIANGLES" && count % 3 != 0) return "has a count of " + std::to_string(count) + " for TRIANGLES (expected a multiple of 3)";
    } else {
        return "has mode '" + mode + "' (expected ATTRIBUTES, TRIANGLES or INDICES)";
    }
    if (filter != "NONE" && mode != "ATTRIBUTES") return "has filter " + filter + " on " + mode + " (filters apply to ATTRIBUTES)";
    if ((filter == "OCTAHEDRAL" && stride != 4 && stride != 8) || (filter == "QUATERNION" && stride != 8))
        return "has filter " + filter + " with byteStride " + std::to_string(stride);
    if (filter != "NONE" && filter != "OCTAHEDRAL" && filter != "QUATERNION" && filter != "EXPONENTIAL")
        return "has filter '" + filter + "' (meshoptimizer " + std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." + std::to_string(MESHOPTIMIZER_VERSION % 1000 / 10) +
               " decodes NONE, OCTAHEDRAL, QUATERNION and EXPONENTIAL)";
    const std::shared_ptr<const std::string> bytes = buffers(static_cast<int>(std::min<std::uint64_t>(source, 1u << 30)));
    if (!bytes || from > bytes->size() || length > bytes->size() - from) return "reads past the end of buffer " + std::to_string(source);
    const auto* data = reinterpret_cast<const unsigned char*>(bytes->data() + from);
    std::string out(count * stride, '\0');
    int result = 0;
    if (mode == "ATTRIBUTES") result = meshopt_decodeVertexBuffer(out.data(), count, stride, data, length);
    else if (mode == "TRIANGLES") result = meshopt_decodeIndexBuffer(out.data(), count, stride, data, length);
    else result = meshopt_decodeIndexSequence(out.data(), count, stride, data, length);
    if (result != 0)
        return "cannot be decoded (meshoptimizer's decoder returned " + std::to_string(result) +
               ": damaged data, or a newer encoding than Debian's meshoptimizer reads)";
    if (filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), count, stride);
    else if (filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), count, stride);
    else if (filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), count, stride);
    offset = append(decoded, out.data(), out.size());
    return {};
}

// The vertex attribute accessors KHR_mesh_quantization lets be integers (POSITION, NORMAL, TANGENT, TEXCOORD_n,
// of primitives and their morph targets), with their component counts.
std::map<std::int64_t, int> quantizableAccessors(const Json& root) {
    std::map<std::int64_t, int> out;
    if (!root.contains("meshes") || !root["meshes"].is_array()) return out;
    auto add = [&](const Json& attributes) {
        if (!attributes.is_object()) return;
        for (const auto& [semantic, index] : attributes.items()) {
            if (!index.is_number_unsigned()) continue;
            const int width = semantic == "POSITION" || semantic == "NORMAL" ? 3 : semantic == "TANGENT" ? 4 : semantic.rfind("TEXCOORD_", 0) == 0 ? 2 : 0;
            if (width > 0) out[index.get<std::int64_t>()] = width;
        }
    };
    for (const Json& mesh : root["meshes"]) {
        if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
        for (const Json& primitive : mesh["primitives"]) {
            if (!primitive.is_object()) continue;
            if (primitive.contains("attributes")) add(primitive["attributes"]);
            if (primitive.contains("targets") && primitive["targets"].is_array())
                for (const Json& target : primitive["targets"]) add(target);
        }
    }
    return out;
}

}  // namespace

const Json* meshoptExtension(const Json& object) {
    if (!object.is_object() || !object.contains("extensions") || !object["extensions"].is_object()) return nullptr;
    for (const char* name : {"KHR_meshopt_compression", "EXT_meshopt_compression"})
        if (object["extensions"].contains(name) && object["extensions"][name].is_object()) return &object["extensions"][name];
    return nullptr;
}

bool isMeshoptFallback(const Json& buffer) {
    const Json* ext = meshoptExtension(buffer);
    return ext && ext->value("fallback", false) == true;
}

bool normalizeGltf(const std::string& path, const std::string& contents, GltfJson& doc, const ModelFileScope& scope, bool& changed, Diagnostics& out) {
    changed = false;
    Json& root = doc.root;
    if (!root.contains("bufferViews") || !root["bufferViews"].is_array() || !root.contains("buffers") || !root["buffers"].is_array()) return true;
    const GltfBuffers buffers = gltfBuffers(path, contents, doc, scope);
    std::string decoded;
    const std::size_t decodedIndex = root["buffers"].size();
    bool ok = true;
    Json& views = root["bufferViews"];
    std::vector<std::pair<std::size_t, std::size_t>> redirected;  // view, offset in the decoded buffer
    for (std::size_t v = 0; v < views.size(); ++v) {
        const Json* ext = meshoptExtension(views[v]);
        if (!ext) continue;
        std::size_t offset = 0;
        if (const std::string why = decodeView(*ext, buffers, decoded, offset); !why.empty()) {
            SourcePos pos{path};
            if (const auto at = jsonOffset(doc.text, {"bufferViews", std::to_string(v)})) lineAndColumn(doc.text, *at, pos.line, pos.column);
            out.error(pos, "bufferViews[" + std::to_string(v) + "]: its meshopt-compressed data " + why);
            ok = false;
            continue;
        }
        redirected.emplace_back(v, offset);
    }
    if (!ok) return false;
    for (const auto& [v, offset] : redirected) {
        views[v]["buffer"] = decodedIndex;
        views[v]["byteOffset"] = offset;
        views[v]["extensions"].erase("EXT_meshopt_compression");
        views[v]["extensions"].erase("KHR_meshopt_compression");
        if (views[v]["extensions"].empty()) views[v].erase("extensions");
    }
    // Dequantize: every integer vertex attribute accessor becomes floats in the decoded buffer (the views decoded
    // above are read from it, so buffers are re-read through the rewritten document).
    const std::map<std::int64_t, int> attributes = quantizableAccessors(root);
    if (!redirected.empty()) {
        root["buffers"].push_back({{"byteLength", decoded.size()}, {"uri", "data:application/octet-stream;base64," + base64(decoded)}});
        changed = true;
    }
    std::vector<std::pair<std::int64_t, std::vector<float>>> floats;
    const GltfBuffers current = changed ? gltfBuffers(path, contents, doc, scope) : buffers;
    for (const auto& [index, width] : attributes) {
        if (!root.contains("accessors") || !root["accessors"].is_array() || static_cast<std::size_t>(index) >= root["accessors"].size()) continue;
        const Json& accessor = root["accessors"][static_cast<std::size_t>(index)];
        if (!accessor.is_object() || unsignedOr(accessor, "componentType", 5126) == 5126) continue;
        std::string why;
        const std::optional<std::vector<double>> values = accessorValues(doc, index, width, current, why);
        if (!values) continue;  // the preflight has checked every accessor; nothing to convert
        floats.emplace_back(index, std::vector<float>(values->begin(), values->end()));
    }
    if (floats.empty()) return true;
    for (auto& [index, values] : floats) {
        const std::size_t offset = append(decoded, values.data(), values.size() * sizeof(float));
        views.push_back({{"buffer", decodedIndex}, {"byteOffset", offset}, {"byteLength", values.size() * sizeof(float)}});
        Json& accessor = root["accessors"][static_cast<std::size_t>(index)];
        const int width = attributes.at(index);
        // min and max as floats too (POSITION requires them; they bound the dequantized values).
        if (accessor.contains("min") || accessor.contains("max")) {
            Json low = Json::array(), high = Json::array();
            for (int c = 0; c < width; ++c) {
                float lo = values.empty() ? 0.0f : values[static_cast<std::size_t>(c)], hi = lo;
                for (std::size_t i = static_cast<std::size_t>(c); i < values.size(); i += static_cast<std::size_t>(width)) lo = std::min(lo, values[i]), hi = std::max(hi, values[i]);
                low.push_back(lo);
                high.push_back(hi);
            }
            accessor["min"] = low;
            accessor["max"] = high;
        }
        accessor["bufferView"] = views.size() - 1;
        accessor["byteOffset"] = 0;
        accessor["componentType"] = 5126;
        accessor.erase("normalized");
        accessor.erase("sparse");
    }
    if (!changed) root["buffers"].push_back(Json::object());
    root["buffers"][decodedIndex] = {{"byteLength", decoded.size()}, {"uri", "data:application/octet-stream;base64," + base64(decoded)}};
    changed = true;
    return true;
}

bool addMissingInverseBindMatrices(GltfJson& doc) {
    Json& root = doc.root;
    bool changed = false;
    if (!root.contains("skins") || !root["skins"].is_array()) return false;
    for (Json& skin : root["skins"]) {
        if (!skin.is_object() || skin.contains("inverseBindMatrices") || !skin.contains("joints") || !skin["joints"].is_array()) continue;
        const std::size_t joints = skin["joints"].size();
        std::string bytes(joints * 64, '\0');
        for (std::size_t j = 0; j < joints; ++j)
            for (int d = 0; d < 4; ++d) {
                const float one = 1.0f;
                std::memcpy(bytes.data() + j * 64 + static_cast<std::size_t>(d) * 20, &one, 4);
            }
        root["buffers"].push_back({{"byteLength", bytes.size()}, {"uri", "data:application/octet-stream;base64," + base64(bytes)}});
        root["bufferViews"].push_back({{"buffer", root["buffers"].size() - 1}, {"byteLength", bytes.size()}});
        root["accessors"].push_back({{"bufferView", root["bufferViews"].size() - 1}, {"componentType", 5126}, {"count", joints}, {"type", "MAT4"}});
        skin["inverseBindMatrices"] = root["accessors"].size() - 1;
        changed = true;
    }
    return changed;
}

std::string gltfBytes(const GltfJson& doc, const std::string& contents) {
    Json root = doc.root;
    // Fallback buffers of compressed views (no data: readers that understand the extension never read them) get an
    // empty data URI, so Assimp, which reads every buffer, finds one; no view reads them any more.
    if (root.contains("buffers") && root["buffers"].is_array())
        for (Json& buffer : root["buffers"])
            if (!buffer.contains("uri") && isMeshoptFallback(buffer)) {
                buffer["uri"] = "data:application/octet-stream;base64,";
                buffer["byteLength"] = 0;
            }
    // What Assimp 5.2 does not know and no longer needs to (the data is decoded).
    for (const char* list : {"extensionsUsed", "extensionsRequired"})
        if (root.contains(list) && root[list].is_array()) {
            Json kept = Json::array();
            for (const Json& name : root[list])
                if (!name.is_string() || (name != "EXT_meshopt_compression" && name != "KHR_meshopt_compression" && name != "KHR_mesh_quantization")) kept.push_back(name);
            root[list] = kept;
        }
    std::string text = root.dump();
    if (!doc.hasBinary) return text;
    // A .glb: the same binary chunk after the new JSON chunk.
    while (text.size() % 4 != 0) text += ' ';
    auto u32 = [](std::string& out, std::uint32_t v) {
        for (int i = 0; i < 4; ++i) out += static_cast<char>((v >> (8 * i)) & 0xFFu);
    };
    const std::string binary = contents.substr(doc.binaryOffset, doc.binaryBytes);
    std::string out;
    out += "glTF";
    u32(out, 2);
    u32(out, static_cast<std::uint32_t>(12 + 8 + text.size() + 8 + binary.size()));
    u32(out, static_cast<std::uint32_t>(text.size()));
    out += "JSON";
    out += text;
    u32(out, static_cast<std::uint32_t>(binary.size()));
    out += std::string("BIN\0", 4);
    out += binary;
    return out;
}

}  // namespace tessera::asset::detail
