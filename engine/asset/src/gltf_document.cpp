#include "gltf_document.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <set>

#include <assimp/scene.h>

#include "gltf_animation.hpp"
#include "gltf_json.hpp"
#include "json_locate.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/core/text.hpp"

namespace tessera::asset::detail {

namespace {

namespace fs = std::filesystem;
using namespace json;  // NOLINT(google-build-using-namespace): the document's value readers

int base64Value(char c) {
    if (c >= 'A' && c <= 'Z') return c - 'A';
    if (c >= 'a' && c <= 'z') return c - 'a' + 26;
    if (c >= '0' && c <= '9') return c - '0' + 52;
    if (c == '+' || c == '-') return 62;
    if (c == '/' || c == '_') return 63;
    return -1;
}

std::string decodeBase64(std::string_view payload) {
    std::string out;
    out.reserve(payload.size() / 4 * 3);
    unsigned bits = 0;
    int count = 0;
    for (char c : payload) {
        const int v = base64Value(c);
        if (v < 0) continue;  // padding, whitespace
        bits = (bits << 6) | static_cast<unsigned>(v);
        count += 6;
        if (count >= 8) {
            count -= 8;
            out += static_cast<char>((bits >> count) & 0xFFu);
        }
    }
    return out;
}

// The bytes of data URIs, buffers and buffer views, read once each.
class Reader {
public:
    Reader(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope, ModelData& model,
           Diagnostics& out)
        : mPath(path), mContents(contents), mDoc(doc), mScope(scope), mModel(model), mOut(out), mFolder(fs::path(path).parent_path()) {}

    // `uri` of a buffer or image: a data URI's payload, or nullptr for a file (then `file` is its path).
    std::shared_ptr<const std::string> dataUri(const std::string& uri) {
        if (uri.rfind("data:", 0) != 0) return nullptr;
        const std::size_t comma = uri.find(',');
        if (comma == std::string::npos) return std::make_shared<const std::string>();
        const std::string_view header(uri.data(), comma);
        const std::string_view payload(uri.data() + comma + 1, uri.size() - comma - 1);
        const bool base64 = header.size() >= 7 && header.substr(header.size() - 7) == ";base64";
        return std::make_shared<const std::string>(base64 ? decodeBase64(payload) : std::string(payload));
    }

    std::string file(const std::string& uri) const { return gltfUriFile(mFolder.string(), uri); }

    std::shared_ptr<const std::string> buffer(int index) {
        if (auto it = mBuffers.find(index); it != mBuffers.end()) return it->second;
        std::shared_ptr<const std::string> bytes;
        const Json& buffer = element(mDoc.root, "buffers", index);
        const std::string uri = text(buffer, "uri");
        if (uri.empty() && index == 0 && mDoc.hasBinary) {
            bytes = std::make_shared<const std::string>(mContents.substr(mDoc.binaryOffset, mDoc.binaryBytes));
        } else if (auto data = dataUri(uri)) {
            bytes = data;
        } else if (!uri.empty()) {
            std::string why;
            const std::string path = file(uri);
            if (auto read = readRegularFile(path, std::size_t{1} << 30, why)) bytes = std::make_shared<const std::string>(std::move(*read));
        }
        if (!bytes) bytes = std::make_shared<const std::string>();
        mBuffers[index] = bytes;
        return bytes;
    }

    // An image's name for ModelTexture::image: its file, or an EmbeddedImage made once.
    std::string image(int index, const std::string& where) {
        if (auto it = mImages.find(index); it != mImages.end()) return it->second;
        const Json& image = element(mDoc.root, "images", index);
        std::string name;
        const std::string uri = text(image, "uri");
        if (!uri.empty() && uri.rfind("data:", 0) != 0) {
            name = file(uri);
            // A texture that cannot be read is left out with a warning at the model's images (the material draws its
            // factor alone), not an error at the effect's parameter that failed the whole load (issue #39 case 20).
            const SourcePos at = gltfPosition(mPath, mDoc, "\"images\"");
            if (const std::string why = mScope.refuse(name); !why.empty()) {
                mOut.warning(at, where + " uses images[" + std::to_string(index) + "] '" + uri + "', which " + why + " (looked for " + name +
                                     "); it is drawn without it");
                name.clear();
            } else if (const std::string problem = imageFileProblem(name); !problem.empty()) {
                mOut.warning(at, where + " uses images[" + std::to_string(index) + "] '" + uri + "', but " + problem + "; it is drawn without it");
                name.clear();
            }
        } else {
            std::shared_ptr<const std::string> bytes = dataUri(uri);
            if (!bytes && image.contains("bufferView")) {
                const Json& view = element(mDoc.root, "bufferViews", integer(image, "bufferView", -1));
                const std::shared_ptr<const std::string> data = buffer(integer(view, "buffer", -1));
                const auto offset = static_cast<std::size_t>(integer(view, "byteOffset", 0));
                const auto length = static_cast<std::size_t>(integer(view, "byteLength", 0));
                if (offset <= data->size() && length <= data->size() - offset)
                    bytes = std::make_shared<const std::string>(data->substr(offset, length));
            }
            if (!bytes || bytes->empty()) {
                mOut.warning(gltfPosition(mPath, mDoc, "\"images\""), where + " uses images[" + std::to_string(index) + "], which has no data");
                mImages[index] = {};
                return {};
            }
            if (const std::string problem = encodedImageProblem(*bytes); !problem.empty()) {
                mOut.warning(gltfPosition(mPath, mDoc, "\"images\""),
                             where + " uses images[" + std::to_string(index) + "] (embedded), but " + problem + "; it is drawn without it");
                mImages[index] = {};
                return {};
            }
            name = mPath + "|image" + std::to_string(index);
            mModel.images.push_back({name, std::move(bytes)});
        }
        mImages[index] = name;
        return name;
    }

    ModelTexture texture(const Json& info, const std::string& where) {
        ModelTexture out;
        if (!info.is_object()) return out;
        const int index = integer(info, "index", -1);
        const Json& texture = element(mDoc.root, "textures", index);
        if (!texture.is_object()) return out;
        // EXT_texture_webp's image where there is one (decoded by libwebp; the plain source is its fallback), else the
        // plain source; KHR_texture_basisu's KTX2 image cannot be decoded (no Basis Universal decoder in Debian).
        const Json& extensions = child(texture, "extensions");
        int source = integer(child(extensions, "EXT_texture_webp"), "source", -1);
        if (source < 0) source = integer(texture, "source", -1);
        if (source < 0) {
            const bool basisu = child(extensions, "KHR_texture_basisu").is_object();
            mOut.warning(gltfPosition(mPath, mDoc, "\"textures\""),
                         where + ": textures[" + std::to_string(index) + "] has " +
                             (basisu ? std::string("only a KTX2 image (KHR_texture_basisu), which the engine cannot decode (there is no Basis Universal "
                                                   "decoder in Debian) and no PNG, JPEG or WebP fallback")
                                     : std::string("no image the engine can read (no 'source')")) +
                             "; it is drawn without it");
            return out;
        }
        out.image = image(source, where);
        out.uvSet = integer(info, "texCoord", 0);
        const Json& sampler = element(mDoc.root, "samplers", integer(texture, "sampler", -1));
        auto wrap = [](int mode) {
            return mode == 33071 ? TextureWrap::Clamp : mode == 33648 ? TextureWrap::Mirror : TextureWrap::Repeat;
        };
        out.sampling.wrapU = wrap(integer(sampler, "wrapS", 10497));
        out.sampling.wrapV = wrap(integer(sampler, "wrapT", 10497));
        const int mag = integer(sampler, "magFilter", 9729);
        out.sampling.magnify = mag == 9728 ? TextureFilter::Nearest : TextureFilter::Linear;
        const int min = integer(sampler, "minFilter", 9987);
        out.sampling.minify = min == 9728 ? TextureFilter::Nearest : min == 9729 ? TextureFilter::Linear : TextureFilter::Trilinear;
        const Json& transform = child(child(info, "extensions"), "KHR_texture_transform");
        if (transform.is_object()) {
            out.offset = numbers<2>(transform, "offset", glm::vec2(0.0f));
            out.scale = numbers<2>(transform, "scale", glm::vec2(1.0f));
            out.rotation = number(transform, "rotation", 0.0f);
            out.uvSet = integer(transform, "texCoord", out.uvSet);
        }
        if (out.uvSet > 1) {
            mOut.warning(SourcePos{mPath}, where + " reads TEXCOORD_" + std::to_string(out.uvSet) + "; only sets 0 and 1 are imported (set 0 is used)");
            out.uvSet = 0;
        }
        return out;
    }

private:
    const std::string& mPath;
    const std::string& mContents;
    const GltfJson& mDoc;
    const ModelFileScope& mScope;
    ModelData& mModel;
    Diagnostics& mOut;
    fs::path mFolder;
    std::map<int, std::shared_ptr<const std::string>> mBuffers;
    std::map<int, std::string> mImages;
};

std::string shortNumber(float v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%g", static_cast<double>(v));
    return buffer;
}

// A value glTF does not allow, said where the camera or light list starts (with its index and key), and what the
// engine uses instead.
struct Outside {
    SourcePos pos;
    std::string where;
    Diagnostics& out;
    void operator()(const char* key, float given, const std::string& allowed, const std::string& instead) const {
        std::string value = std::isfinite(given) ? shortNumber(given) : std::string("non-finite");
        out.warning(pos, where + "." + key + " is " + value + "; glTF allows " + allowed + ", so " + instead);
    }
};

ModelCamera readCamera(const Json& c, std::size_t index, const Outside& outside) {
    ModelCamera out;
    out.name = text(c, "name");
    if (out.name.empty()) out.name = "camera " + std::to_string(index);
    out.orthographic = text(c, "type") == "orthographic";
    const Json& p = child(c, out.orthographic ? "orthographic" : "perspective");
    const float yfov = number(p, "yfov", 0.8f), ymag = number(p, "ymag", 1.0f), znear = number(p, "znear", 0.1f), zfar = number(p, "zfar", 0.0f);
    out.yfov = std::clamp(yfov, 0.01f, 3.1f);
    if (!out.orthographic && !(yfov > 0.0f && yfov < 3.1415926f)) outside("yfov", yfov, "0 < yfov < pi", "the view uses " + shortNumber(out.yfov));
    out.aspect = std::max(0.0f, number(p, "aspectRatio", 0.0f));
    if (out.orthographic) {
        const float xmag = std::abs(number(p, "xmag", 0.0f));  // the frame's width / height is xmag / ymag
        out.aspect = xmag > 0.0f && std::abs(ymag) > 0.0f && std::isfinite(xmag / std::abs(ymag)) ? xmag / std::abs(ymag) : 0.0f;
    }
    out.ymag = std::max(1e-4f, std::abs(ymag));
    if (out.orthographic && !(ymag != 0.0f)) outside("ymag", ymag, "any value but 0", "the view uses " + shortNumber(out.ymag));
    out.znear = std::max(1e-4f, znear);
    if (!(znear > 0.0f) && !(out.orthographic && znear == 0.0f)) outside("znear", znear, "znear > 0", "the view uses " + shortNumber(out.znear));
    out.zfar = std::max(0.0f, zfar);
    if (out.zfar != 0.0f && out.zfar <= out.znear) {
        outside("zfar", zfar, "zfar > znear (" + shortNumber(out.znear) + ")", "the view's far plane is chosen to fit the model");
        out.zfar = 0.0f;
    }
    return out;
}

ModelLight readLight(const Json& l, std::size_t index, const Outside& outside) {
    ModelLight out;
    out.name = text(l, "name");
    if (out.name.empty()) out.name = "light " + std::to_string(index);
    const std::string type = text(l, "type");
    out.type = type == "directional" ? ModelLightType::Directional : type == "spot" ? ModelLightType::Spot : ModelLightType::Point;
    const glm::vec3 color = numbers<3>(l, "color", glm::vec3(1.0f));
    out.color = glm::clamp(color, 0.0f, 1.0f);
    for (int c = 0; c < 3; ++c)
        if (!(color[c] >= 0.0f && color[c] <= 1.0f)) {
            outside("color", color[c], "components in [0, 1]", "each is clamped into it (the light is [" + shortNumber(out.color.r) + ", " +
                                                                    shortNumber(out.color.g) + ", " + shortNumber(out.color.b) + "])");
            break;
        }
    const float intensity = number(l, "intensity", 1.0f);
    out.intensity = std::clamp(intensity, 0.0f, 1e9f);
    if (!(intensity >= 0.0f)) outside("intensity", intensity, "intensity >= 0", "the light gives no light");
    else if (intensity > 1e9f) outside("intensity", intensity, "any intensity >= 0 but the engine holds at most 1e9", "it is 1e9");
    const float range = number(l, "range", 0.0f);
    out.range = std::max(0.0f, range);
    if (child(l, "range").is_number() && !(range > 0.0f)) outside("range", range, "range > 0", "the range is infinite");
    const Json& spot = child(l, "spot");
    const float inner = number(spot, "innerConeAngle", 0.0f), outer = number(spot, "outerConeAngle", 0.7853982f);
    out.innerCone = std::clamp(inner, 0.0f, 1.5707963f);
    out.outerCone = std::clamp(outer, out.innerCone, 1.5707963f);
    if (out.type == ModelLightType::Spot) {
        if (!(inner >= 0.0f && inner < outer)) outside("spot.innerConeAngle", inner, "0 <= innerConeAngle < outerConeAngle", "it is " + shortNumber(out.innerCone));
        if (!(outer > 0.0f && outer <= 1.5707964f))
            outside("spot.outerConeAngle", outer, "0 < outerConeAngle <= pi/2", "it is " + shortNumber(out.outerCone));
    }
    return out;
}

// What the engine does not implement, said once per kind, at the first place it occurs (extensions: gltf_extensions.hpp).
void reportUnsupported(const std::string& path, const GltfJson& doc, Diagnostics& out) {
    const Json& root = doc.root;
    // Morph targets of attributes the engine does not draw (texture sets past 1, colours past 0, joints, custom ones).
    const Json& meshes = child(root, "meshes");
    for (std::size_t m = 0; meshes.is_array() && m < meshes.size(); ++m) {
        const Json& primitives = child(meshes[m], "primitives");
        for (std::size_t p = 0; primitives.is_array() && p < primitives.size(); ++p) {
            const Json& targets = child(primitives[p], "targets");
            for (std::size_t t = 0; targets.is_array() && t < targets.size(); ++t) {
                if (!targets[t].is_object()) continue;
                for (const auto& [semantic, accessor] : targets[t].items())
                    if (semantic != "POSITION" && semantic != "NORMAL" && semantic != "TANGENT" && semantic != "TEXCOORD_0" && semantic != "TEXCOORD_1" &&
                        semantic != "COLOR_0") {
                        out.warning(gltfPosition(path, doc, "\"targets\""), "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "].targets[" +
                                                                                 std::to_string(t) + "] displaces " + semantic +
                                                                                 ", which the engine does not morph (POSITION, NORMAL, TANGENT, TEXCOORD_0, TEXCOORD_1 and COLOR_0 are); it keeps its rest values");
                        return;  // once per file
                    }
            }
        }
    }
}

// The texture coordinate set each texture of a material reads (its texCoord, or KHR_texture_transform's), by the
// texture's key ("baseColorTexture", "clearcoatNormalTexture", ...), wherever it sits in the material.
void textureSets(const Json& value, const std::string& key, std::vector<std::pair<std::string, int>>& out) {
    if (value.is_object()) {
        if (key.size() > 7 && key.compare(key.size() - 7, 7, "Texture") == 0 && value.contains("index")) {
            int set = integer(value, "texCoord", 0);
            const Json& transform = child(child(value, "extensions"), "KHR_texture_transform");
            if (transform.is_object() && transform.contains("texCoord")) set = integer(transform, "texCoord", set);
            out.emplace_back(key, set);
        }
        for (const auto& [k, v] : value.items()) textureSets(v, k, out);
    } else if (value.is_array()) {
        for (const Json& v : value) textureSets(v, key, out);
    }
}

// A primitive drawn with a textured material but without the texture coordinates the texture reads (glTF-Validator:
// MESH_PRIMITIVE_TOO_FEW_TEXCOORDS): every vertex samples one texel. Said once per primitive.
void reportMissingTexcoords(const std::string& path, const GltfJson& doc, Diagnostics& out) {
    const Json& meshes = child(doc.root, "meshes");
    for (std::size_t m = 0; meshes.is_array() && m < meshes.size(); ++m) {
        const Json& primitives = child(meshes[m], "primitives");
        for (std::size_t p = 0; primitives.is_array() && p < primitives.size(); ++p) {
            const int materialIndex = integer(primitives[p], "material", -1);
            const Json& material = element(doc.root, "materials", materialIndex);
            if (!material.is_object()) continue;
            std::vector<std::pair<std::string, int>> sets;
            textureSets(material, "", sets);
            const Json& attributes = child(primitives[p], "attributes");
            for (const auto& [texture, set] : sets) {
                const std::string semantic = "TEXCOORD_" + std::to_string(set);
                if (attributes.is_object() && attributes.contains(semantic)) continue;
                const std::string message = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "] is drawn with materials[" +
                                            std::to_string(materialIndex) + "] ('" + text(material, "name") + "'), whose " + texture + " reads " + semantic +
                                            ", which the primitive does not have: every vertex samples the texture at (0, 0)";
                out.warning(gltfMessagePosition(path, doc.text, message), message);
                break;
            }
        }
    }
}

}  // namespace

SourcePos gltfPosition(const std::string& path, const GltfJson& doc, const std::string& needle) {
    const std::size_t at = doc.text.find(needle);
    if (at == std::string_view::npos) return SourcePos{path};
    SourcePos pos{path};
    pos.line = 1 + static_cast<int>(std::count(doc.text.begin(), doc.text.begin() + static_cast<std::ptrdiff_t>(at), '\n'));
    const std::size_t lineStart = doc.text.rfind('\n', at);
    pos.column = static_cast<int>(at - (lineStart == std::string_view::npos ? 0 : lineStart + 1)) + 1;
    return pos;
}

void readGltfDocument(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope,
                      ModelData& model, Diagnostics& out) {
    Reader reader(path, contents, doc, scope, model, out);
    const Json& root = doc.root;
    const Json& materials = child(root, "materials");
    for (std::size_t i = 0; materials.is_array() && i < materials.size(); ++i)
        model.pbrMaterials.push_back(readGltfMaterial([&reader](const Json& info, const std::string& where) { return reader.texture(info, where); }, materials[i], i));
    const Json& cameras = child(root, "cameras");
    const SourcePos camerasPos = gltfPosition(path, doc, "\"cameras\"");
    for (std::size_t i = 0; cameras.is_array() && i < cameras.size(); ++i)
        model.cameras.push_back(readCamera(cameras[i], i, Outside{camerasPos, "cameras[" + std::to_string(i) + "]", out}));
    const Json& lights = child(child(child(root, "extensions"), "KHR_lights_punctual"), "lights");
    const SourcePos lightsPos = gltfPosition(path, doc, "\"KHR_lights_punctual\"");
    for (std::size_t i = 0; lights.is_array() && i < lights.size(); ++i)
        model.lights.push_back(readLight(lights[i], i, Outside{lightsPos, "KHR_lights_punctual.lights[" + std::to_string(i) + "]", out}));
    for (const Json& buffer : child(root, "buffers")) {
        const std::string uri = text(buffer, "uri");
        if (!uri.empty() && uri.rfind("data:", 0) != 0) model.files.push_back(reader.file(uri));
    }
    reportUnsupported(path, doc, out);
    reportMissingTexcoords(path, doc, out);
}

GltfBuffers gltfBuffers(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope) {
    struct Held {
        ModelData unused;
        Diagnostics ignored;
        Reader reader;
        Held(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope)
            : reader(path, contents, doc, scope, unused, ignored) {}
    };
    auto held = std::make_shared<Held>(path, contents, doc, scope);
    return [held](int index) { return held->reader.buffer(index); };
}

void checkAccessorValues(const std::string& path, const std::string& contents, const GltfJson& doc, const ModelFileScope& scope, Diagnostics& out) {
    ModelData unused;
    Reader reader(path, contents, doc, scope, unused, out);
    const GltfBuffers buffers = [&reader](int index) { return reader.buffer(index); };
    // At the element each names (meshes[m].primitives[p], animations[a].samplers[s]).
    const auto say = [&](const std::string& message) { out.error(gltfMessagePosition(path, doc.text, message), message); };
    const Json& meshes = child(doc.root, "meshes");
    for (std::size_t m = 0; meshes.is_array() && m < meshes.size(); ++m) {
        const Json& primitives = child(meshes[m], "primitives");
        for (std::size_t p = 0; primitives.is_array() && p < primitives.size(); ++p) {
            const Json& primitive = primitives[p];
            const std::int64_t indices = integer(primitive, "indices", -1);
            const Json& position = element(doc.root, "accessors", integer(child(primitive, "attributes"), "POSITION", -1));
            if (indices < 0 || !position.is_object()) continue;
            const std::string what = "meshes[" + std::to_string(m) + "].primitives[" + std::to_string(p) + "]";
            const std::uint64_t vertices = static_cast<std::uint64_t>(integer(position, "count", 0));
            // As the importer reads them: sparse substitutions included (they bypassed this check before).
            std::string why;
            const std::optional<std::vector<double>> values = accessorValues(doc, indices, 1, buffers, why);
            if (!values) {
                say(what + ": its indices cannot be read: " + why);
                continue;
            }
            std::size_t bad = 0;
            double first = 0;
            std::size_t firstAt = 0;
            for (std::size_t i = 0; i < values->size(); ++i)
                if ((*values)[i] >= static_cast<double>(vertices) && bad++ == 0) {
                    first = (*values)[i];
                    firstAt = i;
                }
            if (bad > 0)
                say(what + ": " + std::to_string(bad) + " of " + std::to_string(values->size()) +
                                               " indices are out of range (the first, index " + std::to_string(firstAt) + ", is " +
                                               std::to_string(static_cast<std::uint64_t>(first)) + "; the primitive has " + std::to_string(vertices) +
                                               " vertices)");
        }
    }
    // Key times must increase (glTF: strictly): Assimp's validation refuses a file whose later key is earlier, in its
    // own words ("mPositionKeys[1].mTime (2000.00000) is larger than aiAnimation::mDuration"), so say it here.
    const auto seconds = [](double t) {
        char text[32];
        std::snprintf(text, sizeof text, "%g s", t);
        return std::string(text);
    };
    const Json& animations = child(doc.root, "animations");
    for (std::size_t a = 0; animations.is_array() && a < animations.size(); ++a) {
        const Json& samplers = child(animations[a], "samplers");
        for (std::size_t k = 0; samplers.is_array() && k < samplers.size(); ++k) {
            const std::string what = "animations[" + std::to_string(a) + "].samplers[" + std::to_string(k) + "]";
            std::string why;
            const std::optional<std::vector<double>> times = accessorValues(doc, integer(samplers[k], "input", -1), 1, buffers, why);
            if (!times) {
                say(what + ": its key times cannot be read: " + why);
                continue;
            }
            for (std::size_t i = 0; i < times->size(); ++i) {
                if (!std::isfinite((*times)[i])) {
                    say(what + ": key time " + std::to_string(i) + " is not finite (NaN or infinity)");
                    break;
                }
                if (i > 0 && !((*times)[i] > (*times)[i - 1])) {
                    say(what + ": key time " + std::to_string(i) + " (" + seconds((*times)[i]) + ") is not after key " +
                                                   std::to_string(i - 1) + " (" + seconds((*times)[i - 1]) + "); glTF requires key times to increase");
                    break;
                }
            }
        }
    }
}

std::vector<int> matchGltfNodes(const GltfJson& doc, const aiNode& root, std::size_t nodeCount) {
    std::vector<int> out(nodeCount, -1);
    const int sceneIndex = integer(doc.root, "scene", 0);
    const Json& roots = child(element(doc.root, "scenes", sceneIndex), "nodes");
    if (!roots.is_array() || roots.empty()) return out;
    // Pre-order, as the importer numbers its nodes, without recursion (trees can be a million deep).
    std::vector<std::pair<const aiNode*, int>> pending;
    auto pushChildren = [&](const aiNode& node, const Json& children) {
        for (unsigned i = node.mNumChildren; i-- > 0;) {
            const int gltf = children.is_array() && i < children.size() && children[i].is_number_integer() ? children[i].get<int>() : -1;
            pending.emplace_back(node.mChildren[i], gltf);
        }
    };
    if (roots.size() == 1 && roots[0].is_number_integer()) {
        pending.emplace_back(&root, roots[0].get<int>());
    } else {
        // Assimp adds a root above several scene roots.
        pushChildren(root, roots);
        out[0] = -1;
    }
    std::size_t next = pending.size() == 1 && roots.size() == 1 ? 0 : 1;
    while (!pending.empty()) {
        const auto [node, gltf] = pending.back();
        pending.pop_back();
        if (next < out.size()) out[next] = gltf;
        ++next;
        pushChildren(*node, child(element(doc.root, "nodes", gltf), "children"));
    }
    return out;
}

void attachGltfNodes(const GltfJson& doc, const std::vector<int>& gltfNode, ModelData& model) {
    for (std::size_t n = 0; n < gltfNode.size() && n < model.nodes.size(); ++n) {
        const Json& node = element(doc.root, "nodes", gltfNode[n]);
        if (!node.is_object()) continue;
        const int camera = integer(node, "camera", -1);
        if (camera >= 0 && static_cast<std::size_t>(camera) < model.cameras.size() && model.cameras[static_cast<std::size_t>(camera)].node < 0)
            model.cameras[static_cast<std::size_t>(camera)].node = static_cast<int>(n);
        const Json& visibility = child(child(node, "extensions"), "KHR_node_visibility");
        if (child(visibility, "visible").is_boolean()) model.nodes[n].visible = child(visibility, "visible").get<bool>();
        const int light = integer(child(child(node, "extensions"), "KHR_lights_punctual"), "light", -1);
        if (light >= 0 && static_cast<std::size_t>(light) < model.lights.size() && model.lights[static_cast<std::size_t>(light)].node < 0)
            model.lights[static_cast<std::size_t>(light)].node = static_cast<int>(n);
    }
    // A light no node places is not in the scene (cameras keep their glTF index for --camera; one without a
    // node cannot be picked).
    std::erase_if(model.lights, [](const ModelLight& l) { return l.node < 0; });
}

}  // namespace tessera::asset::detail
