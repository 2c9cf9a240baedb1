#include "gltf_preflight.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

#include "gltf_checker.hpp"
#include "gltf_extensions.hpp"
#include "gltf_normalize.hpp"
#include "json_locate.hpp"

namespace tessera::asset::detail {

namespace {

using namespace gltf;  // NOLINT(google-build-using-namespace): this file is the glTF preflight

constexpr std::uint32_t kGlbMagic = 0x46546C67;      // "glTF"
constexpr std::uint32_t kChunkJson = 0x4E4F534A;     // "JSON"
constexpr std::uint32_t kChunkBinary = 0x004E4942;   // "BIN\0"
constexpr int kMaxNesting = 64;       // real files nest about 6 deep; deep nesting only exhausts parser stacks

std::uint32_t readLittleEndian32(const std::string& bytes, std::size_t offset) {
    std::uint32_t value = 0;
    for (int i = 3; i >= 0; --i) value = (value << 8) | static_cast<std::uint8_t>(bytes[offset + static_cast<std::size_t>(i)]);
    return value;
}

std::string percentDecode(std::string_view text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        if (text[i] == '%' && i + 2 < text.size() && std::isxdigit(static_cast<unsigned char>(text[i + 1])) &&
            std::isxdigit(static_cast<unsigned char>(text[i + 2]))) {
            out += static_cast<char>(std::stoi(std::string(text.substr(i + 1, 2)), nullptr, 16));
            i += 2;
        } else {
            out += text[i];
        }
    }
    return out;
}

// Bracket depth outside strings; run before parsing so the parser never sees a stack-exhausting document.
int nestingDepth(std::string_view text) {
    int depth = 0;
    int deepest = 0;
    bool inString = false;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (inString) {
            if (c == '\\') ++i;
            else if (c == '"') inString = false;
        } else if (c == '"') {
            inString = true;
        } else if (c == '{' || c == '[') {
            deepest = std::max(deepest, ++depth);
        } else if (c == '}' || c == ']') {
            --depth;
        }
    }
    return deepest;
}


// A SAX pass over the JSON before it is parsed: a key repeated in one object is refused (this parser keeps the last,
// Assimp's the first, so the checks would read another document than the importer), and a syntax error is found with
// its byte offset.
class KeyCheck : public nlohmann::json_sax<Json> {
public:
    std::string duplicate;
    std::optional<std::size_t> errorByte;
    std::string errorWhat;
    bool null() override { return true; }
    bool boolean(bool) override { return true; }
    bool number_integer(number_integer_t) override { return true; }
    bool number_unsigned(number_unsigned_t) override { return true; }
    bool number_float(number_float_t, const string_t&) override { return true; }
    bool string(string_t&) override { return true; }
    bool binary(binary_t&) override { return true; }
    bool start_object(std::size_t) override {
        mOpen.emplace_back();
        return true;
    }
    bool key(string_t& k) override {
        if (!mOpen.back().insert(k).second) {
            duplicate = k;
            return false;
        }
        return true;
    }
    bool end_object() override {
        mOpen.pop_back();
        return true;
    }
    bool start_array(std::size_t) override { return true; }
    bool end_array() override { return true; }
    bool parse_error(std::size_t position, const std::string&, const nlohmann::detail::exception& e) override {
        errorByte = position;
        errorWhat = e.what();
        return false;
    }

private:
    std::vector<std::set<std::string>> mOpen;  // the keys of each object still open
};

// "line L, column C" of byte `offset` (1-based, as editors count).
std::string lineColumn(std::string_view text, std::size_t offset) {
    offset = std::min(offset, text.size());
    std::size_t line = 1, column = 1;
    for (std::size_t i = 0; i < offset; ++i) {
        if (text[i] == '\n') ++line, column = 1;
        else ++column;
    }
    return "line " + std::to_string(line) + ", column " + std::to_string(column);
}

std::uint64_t base64DecodedSize(std::string_view payload) {
    std::uint64_t size = payload.size() / 4 * 3;
    if (!payload.empty() && payload.back() == '=') --size;
    if (payload.size() > 1 && payload[payload.size() - 2] == '=') --size;
    return size;
}

void checkBuffers(Checker& check, Document& doc) {
    const auto buffers = check.objects(doc.root, "buffers", "");
    for (std::size_t i = 0; i < buffers.size(); ++i) {
        const Json& buffer = *buffers[i];
        const std::string what = "glTF buffer " + std::to_string(i);
        const std::uint64_t length = check.unsignedValue(buffer, "byteLength", what).value_or(0);
        doc.bufferBytes.push_back(length);
        if (length == 0) {
            check.error(what + " has no positive 'byteLength'");
            continue;
        }
        if (length > kMaxBufferBytes) {
            check.error(what + " says " + std::to_string(length) + " bytes (the engine reads buffers of up to " + std::to_string(kMaxBufferBytes >> 20) + " MiB)");
            continue;
        }
        if (!buffer.contains("uri")) {
            if (isMeshoptFallback(buffer)) continue;  // decoded from the compressed views' own data (gltf_normalize.hpp)
            if (i != 0 || !doc.binaryChunkBytes)
                check.error(what + " has no 'uri' and is not the binary chunk of a .glb file");
            else if (length > *doc.binaryChunkBytes)
                check.error(what + " says " + std::to_string(length) + " bytes but the binary chunk holds " +
                            std::to_string(*doc.binaryChunkBytes));
            continue;
        }
        if (!buffer["uri"].is_string()) {
            check.error(what + " has a 'uri' that is not a string");
            continue;
        }
        const std::string uri = buffer["uri"].get<std::string>();
        if (uri.rfind("data:", 0) == 0) {
            const std::size_t comma = uri.find(',');
            if (comma == std::string::npos) {
                check.error(what + " has a malformed data URI (no ',')");
                continue;
            }
            const std::string_view header(uri.data(), comma);
            const std::string_view payload(uri.data() + comma + 1, uri.size() - comma - 1);
            const bool base64 = header.size() >= 7 && header.substr(header.size() - 7) == ";base64";
            if (base64) {
                // Decoders differ on anything else (the engine's skipped it, Assimp's does not): the checks would read other bytes.
                const auto junk = std::find_if(payload.begin(), payload.end(), [](char c) {
                    return !(std::isalnum(static_cast<unsigned char>(c)) || c == '+' || c == '/' || c == '=');
                });
                if (junk != payload.end()) {
                    check.error(what + " has a base64 data URI with a character that is not base64 at character " +
                                std::to_string(junk - payload.begin()) + " of its data");
                    continue;
                }
            }
            const std::uint64_t available = base64 ? base64DecodedSize(payload) : payload.size();
            if (available < length)
                check.error(what + " says " + std::to_string(length) + " bytes but its data URI holds " +
                            std::to_string(available));
            continue;
        }
        const fs::path file = gltfUriFile(doc.folder.string(), uri);
        if (const std::string why = doc.scope.refuse(file.string()); !why.empty()) {
            check.error(what + " refers to '" + uri + "', which " + why + " (looked for " + file.lexically_normal().string() + ")");
            continue;
        }
        std::error_code error;
        const std::uint64_t size = fs::file_size(file, error);
        if (error || size < length)
            check.error(what + " says " + std::to_string(length) + " bytes but '" + uri + "' has " +
                        std::to_string(size));
    }
}

void checkBufferViews(Checker& check, Document& doc) {
    const auto views = check.objects(doc.root, "bufferViews", "");
    for (std::size_t i = 0; i < views.size(); ++i) {
        const Json& view = *views[i];
        const std::string what = "glTF bufferView " + std::to_string(i);
        const auto buffer = check.reference(view, "buffer", doc.bufferBytes.size(), what, "buffer");
        const std::uint64_t offset = check.unsignedValue(view, "byteOffset", what).value_or(0);
        const std::uint64_t length = check.unsignedValue(view, "byteLength", what).value_or(0);
        const std::uint64_t stride = check.unsignedValue(view, "byteStride", what).value_or(0);
        doc.viewBytes.push_back(length);
        doc.viewStride.push_back(stride);
        if (!buffer) {
            if (!view.contains("buffer")) check.error(what + " has no 'buffer'");
            continue;
        }
        if (length == 0) check.error(what + " has no positive 'byteLength'");
        const auto& buffers = doc.root["buffers"];
        if (!meshoptExtension(view) && *buffer < buffers.size() && isMeshoptFallback(buffers[*buffer]) && !buffers[*buffer].contains("uri"))
            check.error(what + " reads buffer " + std::to_string(*buffer) + ", a meshopt fallback buffer that holds no data, without being compressed itself");
        if (view.contains("byteStride") && (stride < 4 || stride > 252 || stride % 4 != 0))
            check.error(what + " has byteStride " + std::to_string(stride) + " (expected a multiple of 4 in 4..252)");
        // Both terms are below 2^64 / 2 for any file that passed the size check, so the sum cannot wrap.
        if (offset > doc.bufferBytes[*buffer] || length > doc.bufferBytes[*buffer] - offset)
            check.error(what + " covers bytes " + std::to_string(offset) + ".." + std::to_string(offset + length) +
                        " of buffer " + std::to_string(*buffer) + ", which has only " +
                        std::to_string(doc.bufferBytes[*buffer]));
    }
}

// Does [offset, offset + stride * (count - 1) + elementBytes) fit in `available` bytes? Computed in long double
// style steps that cannot overflow because count is already bounded.
bool fits(std::uint64_t offset, std::uint64_t stride, std::uint64_t count, std::uint64_t elementBytes,
          std::uint64_t available) {
    if (count == 0) return offset <= available;
    if (offset > available) return false;
    const std::uint64_t room = available - offset;
    if (elementBytes > room) return false;
    return stride == 0 || (count - 1) <= (room - elementBytes) / stride;
}

void checkSparse(Checker& check, Document& doc, const Json& sparse, const AccessorInfo& info,
                 std::uint64_t elementBytes, const std::string& what) {
    const std::uint64_t count = check.unsignedValue(sparse, "count", what + " sparse").value_or(0);
    if (count == 0 || count > info.count) {
        check.error(what + " has a sparse count of " + std::to_string(count) + " (expected 1.." +
                    std::to_string(info.count) + ")");
        return;
    }
    const char* parts[] = {"indices", "values"};
    for (const char* part : parts) {
        const std::string partWhat = what + " sparse " + part;
        if (!sparse.contains(part) || !sparse[part].is_object()) {
            check.error(partWhat + " is missing");
            continue;
        }
        const Json& block = sparse[part];
        const auto view = check.reference(block, "bufferView", doc.viewBytes.size(), partWhat, "bufferView");
        if (!view) {
            if (!block.contains("bufferView")) check.error(partWhat + " has no 'bufferView'");
            continue;
        }
        std::uint64_t bytes = elementBytes;
        if (std::strcmp(part, "indices") == 0) {
            const std::uint64_t type = check.unsignedValue(block, "componentType", partWhat).value_or(0);
            if (type != 5121 && type != 5123 && type != 5125) {
                check.error(partWhat + " has componentType " + std::to_string(type) + " (expected an unsigned integer type)");
                continue;
            }
            bytes = static_cast<std::uint64_t>(gltfComponentSize(type));
        }
        const std::uint64_t offset = check.unsignedValue(block, "byteOffset", partWhat).value_or(0);
        if (!fits(offset, bytes, count, bytes, doc.viewBytes[*view]))
            check.error(partWhat + " reads past the end of bufferView " + std::to_string(*view));
    }
}

void checkAccessors(Checker& check, Document& doc) {
    const auto accessors = check.objects(doc.root, "accessors", "");
    for (std::size_t i = 0; i < accessors.size(); ++i) {
        const Json& accessor = *accessors[i];
        const std::string what = "glTF accessor " + std::to_string(i);
        AccessorInfo info;
        info.componentType = check.unsignedValue(accessor, "componentType", what).value_or(0);
        info.count = check.unsignedValue(accessor, "count", what).value_or(0);
        if (accessor.contains("type") && accessor["type"].is_string()) info.type = accessor["type"].get<std::string>();
        doc.accessors.push_back(info);

        const int size = gltfComponentSize(info.componentType);
        const int components = gltfComponentCount(info.type);
        if (size == 0) check.error(what + " has unknown componentType " + std::to_string(info.componentType));
        if (components == 0) check.error(what + " has unknown type '" + info.type + "'");
        if (info.count == 0 || info.count > doc.maxElements) {
            check.error(what + " has count " + std::to_string(info.count) + " (expected 1.." +
                        std::to_string(doc.maxElements) + ")");
            continue;
        }
        if (size == 0 || components == 0) continue;
        const auto elementBytes = static_cast<std::uint64_t>(size) * static_cast<std::uint64_t>(components);
        const std::uint64_t offset = check.unsignedValue(accessor, "byteOffset", what).value_or(0);
        if (accessor.contains("bufferView")) {
            const auto view = check.reference(accessor, "bufferView", doc.viewBytes.size(), what, "bufferView");
            if (!view) continue;
            if (offset % static_cast<std::uint64_t>(size) != 0)
                check.error(what + " has byteOffset " + std::to_string(offset) + ", not a multiple of its component size");
            const std::uint64_t stride = doc.viewStride[*view] != 0 ? doc.viewStride[*view] : elementBytes;
            if (!fits(offset, stride, info.count, elementBytes, doc.viewBytes[*view]))
                check.error(what + " needs " + std::to_string(info.count) + " elements of " + std::to_string(elementBytes) +
                            " bytes from byte " + std::to_string(offset) + " of bufferView " + std::to_string(*view) +
                            ", which has only " + std::to_string(doc.viewBytes[*view]) + " bytes");
        }
        if (accessor.contains("sparse")) {
            if (!accessor["sparse"].is_object()) check.error(what + " has a 'sparse' that is not an object");
            else checkSparse(check, doc, accessor["sparse"], info, elementBytes, what);
        }
    }
}

// The accessor types Assimp assumes for each attribute; anything else makes it misread the buffer.
void checkDocument(Checker& check, Document& doc) {
    if (!doc.root.is_object()) {
        check.error("glTF document is not a JSON object");
        return;
    }
    const Json* asset = doc.root.contains("asset") ? &doc.root["asset"] : nullptr;
    if (!asset || !asset->is_object() || !asset->contains("version") || !(*asset)["version"].is_string()) {
        check.error("glTF document has no 'asset.version'");
        return;
    }
    const std::string version = (*asset)["version"].get<std::string>();
    if (version.rfind("2.", 0) != 0) {
        check.error("glTF version '" + version + "' is not supported (only glTF 2)");
        return;
    }
    // A file that says it needs a later glTF than 2.0 to be read right (asset.minVersion) is not read as 2.0.
    if (asset->contains("minVersion")) {
        const Json& min = (*asset)["minVersion"];
        if (!min.is_string() || (min.get<std::string>() != "2.0" && min.get<std::string>() != "2.0.0")) {
            check.error("glTF document needs glTF " + (min.is_string() ? min.get<std::string>() : min.dump()) +
                        " to be read (asset.minVersion); only 2.0 is supported");
            return;
        }
    }
    checkBuffers(check, doc);
    checkBufferViews(check, doc);
    checkAccessors(check, doc);
    checkMeshes(check, doc);
    checkNodes(check, doc);
    checkCameras(check, doc);
    checkSkinsAndAnimations(check, doc);
}

}  // namespace

GltfContainer sniffGltf(const std::string& contents) {
    if (contents.size() >= 4 && readLittleEndian32(contents, 0) == kGlbMagic) return GltfContainer::Binary;
    std::size_t i = contents.rfind("\xEF\xBB\xBF", 0) == 0 ? 3 : 0;  // UTF-8 byte order mark
    while (i < contents.size() && std::isspace(static_cast<unsigned char>(contents[i]))) ++i;
    return i < contents.size() && contents[i] == '{' ? GltfContainer::Text : GltfContainer::None;
}

std::optional<GltfJson> preflightGltf(const std::string& path, const std::string& contents, GltfContainer container,
                                      std::uint64_t maxElements, const ModelFileScope& scope, Diagnostics& out) {
    Checker check(path, out);
    std::string_view text = contents;
    std::optional<std::uint64_t> binaryChunkBytes;
    std::size_t binaryOffset = 0;
    if (container == GltfContainer::Binary) {
        const std::uint64_t fileBytes = contents.size();
        if (fileBytes < 20) {
            check.error("truncated binary glTF: " + std::to_string(fileBytes) + " bytes, shorter than the header");
            return std::nullopt;
        }
        const std::uint32_t version = readLittleEndian32(contents, 4);
        const std::uint32_t total = readLittleEndian32(contents, 8);
        if (version != 2) {
            check.error("binary glTF version " + std::to_string(version) + " is not supported (only glTF 2)");
            return std::nullopt;
        }
        if (total > fileBytes || total < 20) {
            check.error("truncated binary glTF: the header says " + std::to_string(total) + " bytes but the file has " +
                        std::to_string(fileBytes));
            return std::nullopt;
        }
        const std::uint32_t jsonBytes = readLittleEndian32(contents, 12);
        if (readLittleEndian32(contents, 16) != kChunkJson || jsonBytes > total - 20) {
            check.error("truncated binary glTF: the JSON chunk (" + std::to_string(jsonBytes) +
                        " bytes) does not fit in the file's " + std::to_string(total) + " bytes");
            return std::nullopt;
        }
        text = std::string_view(contents.data() + 20, jsonBytes);
        const std::uint64_t next = 20ull + jsonBytes + (4 - jsonBytes % 4) % 4;  // chunks are 4-byte aligned
        if (next + 8 <= total) {
            const std::uint32_t binBytes = readLittleEndian32(contents, static_cast<std::size_t>(next));
            const std::uint32_t type = readLittleEndian32(contents, static_cast<std::size_t>(next + 4));
            if (type == kChunkBinary) {
                if (binBytes > total - next - 8) {
                    check.error("truncated binary glTF: the binary chunk says " + std::to_string(binBytes) +
                                " bytes but only " + std::to_string(total - next - 8) + " remain");
                    return std::nullopt;
                }
                binaryChunkBytes = binBytes;
                binaryOffset = static_cast<std::size_t>(next + 8);
            } else if (jsonBytes % 4 != 0 && 20ull + jsonBytes + 8 <= total &&
                       readLittleEndian32(contents, static_cast<std::size_t>(20ull + jsonBytes + 4)) == kChunkBinary) {
                // Readers skip to the next 4-byte boundary for the binary chunk (Assimp then found no buffer data).
                check.error("binary glTF: the JSON chunk is " + std::to_string(jsonBytes) +
                            " bytes, not a multiple of 4, and the binary chunk follows it unpadded; the .glb format pads the JSON "
                            "chunk with spaces to a multiple of 4 (write the file again with a conforming exporter)");
                return std::nullopt;
            }
        }
    }
    if (text.size() >= 3 && text.substr(0, 3) == "\xEF\xBB\xBF") {  // Assimp then finds "no suitable reader" (issue #39 case 22)
        check.error("glTF JSON starts with a UTF-8 byte order mark, which glTF forbids: save the file without it (its first 3 bytes)");
        return std::nullopt;
    }
    if (nestingDepth(text) > kMaxNesting) {
        check.error("glTF JSON nests deeper than " + std::to_string(kMaxNesting) + " levels");
        return std::nullopt;
    }
    KeyCheck keys;
    (void)Json::sax_parse(text.begin(), text.end(), &keys, nlohmann::detail::input_format_t::json, /*strict=*/true);
    if (keys.errorByte) {
        // nlohmann counts the byte after the offending one; its message names what it expected.
        const std::size_t at = *keys.errorByte > 0 ? *keys.errorByte - 1 : 0;
        std::string what = keys.errorWhat;
        if (const auto colon = what.find("syntax error"); colon != std::string::npos) what = what.substr(colon);
        check.error("glTF JSON does not parse at " + lineColumn(text, at) + ": " + what);
        return std::nullopt;
    }
    if (!keys.duplicate.empty()) {
        check.error("glTF JSON repeats the key '" + keys.duplicate + "' in one object (readers disagree on which one counts: keep one)");
        return std::nullopt;
    }
    Json root = Json::parse(text.begin(), text.end(), nullptr, /*allow_exceptions=*/false);
    if (root.is_discarded()) {
        check.error("glTF JSON does not parse");
        return std::nullopt;
    }
    check.setText(text);
    Document doc{root, fs::path(path).parent_path(), scope, binaryChunkBytes, maxElements, {}, {}, {}, {}};
    checkDocument(check, doc);
    const bool extensionsOk = checkGltfExtensions(path, text, root, out);
    if (check.failed() || !extensionsOk) return std::nullopt;
    return GltfJson{std::move(root), text, binaryOffset, static_cast<std::size_t>(binaryChunkBytes.value_or(0)), binaryChunkBytes.has_value()};
}

std::string gltfUriFile(const std::string& folder, const std::string& uri) {
    std::string decoded = percentDecode(uri);
    std::replace(decoded.begin(), decoded.end(), '\\', '/');
    fs::path p(decoded);
    if (p.is_relative()) p = fs::path(folder) / p;
    return p.lexically_normal().string();
}

int gltfComponentSize(std::uint64_t componentType) {
    switch (componentType) {
        case 5120: case 5121: return 1;  // BYTE, UNSIGNED_BYTE
        case 5122: case 5123: return 2;  // SHORT, UNSIGNED_SHORT
        case 5125: case 5126: return 4;  // UNSIGNED_INT, FLOAT
        default: return 0;
    }
}

int gltfComponentCount(const std::string& type) {
    if (type == "SCALAR") return 1;
    if (type == "VEC2") return 2;
    if (type == "VEC3") return 3;
    if (type == "VEC4") return 4;
    if (type == "MAT2") return 4;
    if (type == "MAT3") return 9;
    if (type == "MAT4") return 16;
    return 0;
}


}  // namespace tessera::asset::detail
