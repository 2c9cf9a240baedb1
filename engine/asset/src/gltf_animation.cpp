// glTF animations read from the document itself (Assimp 5.2 reads every sampler as LINEAR, drops the weights path
// and the interpolation): samplers, channels, the node they target, and morph weights' defaults.
#include "gltf_animation.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "model_validate.hpp"

namespace tessera::asset::detail {

namespace {

using Json = nlohmann::json;

const Json& child(const Json& object, const char* key) {
    static const Json kNull;
    if (!object.is_object() || !object.contains(key)) return kNull;
    return object[key];
}

std::int64_t integer(const Json& object, const char* key, std::int64_t fallback) {
    const Json& v = child(object, key);
    return v.is_number_integer() ? v.get<std::int64_t>() : fallback;
}

// One component as glTF defines it: floats as they are, normalised integers mapped to [0, 1] or [-1, 1] (in float,
// as a float reader would), other integers exactly (a double holds every 32-bit value).
double component(const unsigned char* p, std::int64_t type, bool normalized) {
    switch (type) {
        case 5126: { float f; std::memcpy(&f, p, 4); return f; }
        case 5120: { const auto v = static_cast<std::int8_t>(p[0]); return normalized ? std::max(v / 127.0f, -1.0f) : static_cast<double>(v); }
        case 5121: return normalized ? p[0] / 255.0f : static_cast<double>(p[0]);
        case 5122: { std::int16_t v; std::memcpy(&v, p, 2); return normalized ? std::max(v / 32767.0f, -1.0f) : static_cast<double>(v); }
        case 5123: { std::uint16_t v; std::memcpy(&v, p, 2); return normalized ? v / 65535.0f : static_cast<double>(v); }
        case 5125: { std::uint32_t v; std::memcpy(&v, p, 4); return static_cast<double>(v); }
        default: return 0.0;
    }
}

// `count` elements of `width` components starting `offset` bytes into buffer view `view` (its stride, or packed).
bool readElements(const Json& root, std::int64_t view, std::size_t offset, std::size_t count, int width, std::int64_t type, bool normalized,
                  const GltfBuffers& buffers, std::vector<double>& out, std::size_t first, std::string& why) {
    const Json& views = child(root, "bufferViews");
    if (!views.is_array() || view < 0 || static_cast<std::size_t>(view) >= views.size()) {
        why = "names bufferView " + std::to_string(view) + ", which does not exist";
        return false;
    }
    const Json& v = views[static_cast<std::size_t>(view)];
    const std::shared_ptr<const std::string> bytes = buffers(static_cast<int>(integer(v, "buffer", -1)));
    const auto size = static_cast<std::size_t>(gltfComponentSize(static_cast<std::uint64_t>(type)));
    const std::size_t element = size * static_cast<std::size_t>(width);
    const std::size_t stride = integer(v, "byteStride", 0) > 0 ? static_cast<std::size_t>(integer(v, "byteStride", 0)) : element;
    const std::size_t start = static_cast<std::size_t>(std::max<std::int64_t>(0, integer(v, "byteOffset", 0))) + offset;
    const std::size_t length = static_cast<std::size_t>(std::max<std::int64_t>(0, integer(v, "byteLength", 0)));
    if (size == 0 || !bytes || (count > 0 && ((count - 1) * stride + element > length - std::min(length, offset) || start + (count - 1) * stride + element > bytes->size()))) {
        why = "reads past the end of its data";
        return false;
    }
    const auto* data = reinterpret_cast<const unsigned char*>(bytes->data());
    for (std::size_t i = 0; i < count; ++i)
        for (int c = 0; c < width; ++c)
            out[(first + i) * static_cast<std::size_t>(width) + static_cast<std::size_t>(c)] =
                component(data + start + i * stride + static_cast<std::size_t>(c) * size, type, normalized);
    return true;
}

}  // namespace

std::optional<std::vector<double>> accessorValues(const GltfJson& doc, std::int64_t index, int width, const GltfBuffers& buffers, std::string& why) {
    const Json& accessors = child(doc.root, "accessors");
    if (!accessors.is_array() || index < 0 || static_cast<std::size_t>(index) >= accessors.size()) {
        why = "accessor " + std::to_string(index) + " does not exist";
        return std::nullopt;
    }
    const Json& a = accessors[static_cast<std::size_t>(index)];
    const std::string type = child(a, "type").is_string() ? child(a, "type").get<std::string>() : "";
    if (gltfComponentCount(type) != width) {
        why = "accessor " + std::to_string(index) + " is " + (type.empty() ? std::string("of no type") : type) + ", not of " + std::to_string(width) +
              " component(s)";
        return std::nullopt;
    }
    const std::int64_t componentType = integer(a, "componentType", 0);
    const bool normalized = child(a, "normalized").is_boolean() && child(a, "normalized").get<bool>();
    const auto count = static_cast<std::size_t>(std::max<std::int64_t>(0, integer(a, "count", 0)));
    std::vector<double> out(count * static_cast<std::size_t>(width), 0.0);  // no bufferView: zeros (then sparse values)
    std::string reason;
    if (a.contains("bufferView") &&
        !readElements(doc.root, integer(a, "bufferView", -1), static_cast<std::size_t>(std::max<std::int64_t>(0, integer(a, "byteOffset", 0))), count,
                      width, componentType, normalized, buffers, out, 0, reason)) {
        why = "accessor " + std::to_string(index) + " " + reason;
        return std::nullopt;
    }
    if (const Json& sparse = child(a, "sparse"); sparse.is_object()) {
        const auto n = static_cast<std::size_t>(std::max<std::int64_t>(0, integer(sparse, "count", 0)));
        const Json& indices = child(sparse, "indices");
        const Json& values = child(sparse, "values");
        std::vector<double> at(n);
        std::vector<double> replaced(n * static_cast<std::size_t>(width));
        if (!readElements(doc.root, integer(indices, "bufferView", -1), static_cast<std::size_t>(std::max<std::int64_t>(0, integer(indices, "byteOffset", 0))), n, 1,
                          integer(indices, "componentType", 5125), false, buffers, at, 0, reason) ||
            !readElements(doc.root, integer(values, "bufferView", -1), static_cast<std::size_t>(std::max<std::int64_t>(0, integer(values, "byteOffset", 0))), n, width,
                          componentType, normalized, buffers, replaced, 0, reason)) {
            why = "accessor " + std::to_string(index) + "'s sparse part " + reason;
            return std::nullopt;
        }
        for (std::size_t i = 0; i < n; ++i) {
            const auto element = static_cast<std::size_t>(at[i]);
            if (at[i] < 0.0 || element >= count) {
                why = "accessor " + std::to_string(index) + "'s sparse index " + std::to_string(i) + " is past its " + std::to_string(count) + " elements";
                return std::nullopt;
            }
            std::copy_n(replaced.begin() + static_cast<std::ptrdiff_t>(i * static_cast<std::size_t>(width)), width,
                        out.begin() + static_cast<std::ptrdiff_t>(element * static_cast<std::size_t>(width)));
        }
    }
    return out;
}

std::optional<std::vector<float>> accessorFloats(const GltfJson& doc, std::int64_t index, int width, const GltfBuffers& buffers, std::string& why) {
    const std::optional<std::vector<double>> values = accessorValues(doc, index, width, buffers, why);
    if (!values) return std::nullopt;
    return std::vector<float>(values->begin(), values->end());  // exact: every value was a float or a smaller integer
}

std::string badKeyValue(AnimationChannel::Property property, const float* v, int width) {
    using P = AnimationChannel::Property;
    for (int i = 0; i < width; ++i)
        if (!std::isfinite(v[i])) return "is not finite (NaN or infinity)";
    if (property == P::Weights || property == P::Pointer || property == P::Visible) return {};
    const float largest = std::max({std::abs(v[0]), std::abs(v[1]), std::abs(v[2])});
    if (property == P::Translation && largest > kMaxCoordinate) return "moves the node beyond the coordinate limit of 1e12";
    if (property == P::Scale && largest > 1e6f) return "scales the node by more than a million";
    if (property == P::Rotation && v[0] * v[0] + v[1] * v[1] + v[2] * v[2] + v[3] * v[3] < 1e-12f) return "is a rotation of zero length";
    return {};
}

namespace {

// A JSON pointer's reference tokens ("/a/b~1c" -> a, b/c).
std::vector<std::string> pointerTokens(const std::string& pointer) {
    std::vector<std::string> out;
    if (pointer.empty() || pointer[0] != '/') return out;
    std::string token;
    for (std::size_t i = 1; i <= pointer.size(); ++i) {
        if (i == pointer.size() || pointer[i] == '/') {
            out.push_back(token);
            token.clear();
        } else if (pointer[i] == '~' && i + 1 < pointer.size() && (pointer[i + 1] == '0' || pointer[i + 1] == '1')) {
            token += pointer[++i] == '0' ? '~' : '/';
        } else {
            token += pointer[i];
        }
    }
    return out;
}

std::optional<int> indexToken(const std::string& token) {
    if (token.empty() || token.size() > 9 || !std::all_of(token.begin(), token.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
    return std::stoi(token);
}

// What a KHR_animation_pointer pointer animates, as the engine holds it: a node property (into `ch`'s property), or a
// material, light or camera property (ch.pointer), with the value's width. Empty on success, else why it is not
// supported. Indices are checked against the document's arrays.
std::string readPointer(const std::string& pointer, const Json& root, const std::vector<int>& toModel, AnimationChannel& ch) {
    using P = AnimationChannel::Property;
    using K = AnimationPointer::Kind;
    const std::vector<std::string> t = pointerTokens(pointer);
    auto count = [&](const Json& array) { return array.is_array() ? array.size() : 0; };
    auto joined = [&](std::size_t from) {
        std::string out;
        for (std::size_t i = from; i < t.size(); ++i) out += (out.empty() ? "" : "/") + t[i];
        return out;
    };
    if (t.size() >= 3 && t[0] == "nodes") {
        const auto n = indexToken(t[1]);
        if (!n || static_cast<std::size_t>(*n) >= toModel.size()) return "names a node the file does not have";
        if (t.size() == 5 && t[2] == "extensions" && t[3] == "KHR_node_visibility" && t[4] == "visible") {
            ch.property = P::Visible, ch.width = 1;
            ch.node = toModel[static_cast<std::size_t>(*n)];
            return ch.node < 0 ? "names a node outside the scene" : "";
        }
        if (t.size() != 3) return "animates a node property other than translation, rotation, scale, weights or KHR_node_visibility's visible";
        if (t[2] == "translation") ch.property = P::Translation, ch.width = 3;
        else if (t[2] == "rotation") ch.property = P::Rotation, ch.width = 4;
        else if (t[2] == "scale") ch.property = P::Scale, ch.width = 3;
        else if (t[2] == "weights") ch.property = P::Weights, ch.width = 0;
        else return "animates a node property other than translation, rotation, scale or weights";
        ch.node = toModel[static_cast<std::size_t>(*n)];
        return ch.node < 0 ? "names a node outside the scene" : "";
    }
    ch.property = P::Pointer;
    if (t.size() >= 3 && t[0] == "materials") {
        const auto m = indexToken(t[1]);
        if (!m || static_cast<std::size_t>(*m) >= count(child(root, "materials"))) return "names a material the file does not have";
        ch.pointer = {K::Material, *m, "", 0};
        const std::string rest = joined(2);
        static const std::pair<const char*, std::pair<const char*, int>> kFactors[] = {
            {"pbrMetallicRoughness/baseColorFactor", {"baseColorFactor", 4}},
            {"pbrMetallicRoughness/metallicFactor", {"metallicFactor", 1}},
            {"pbrMetallicRoughness/roughnessFactor", {"roughnessFactor", 1}},
            {"emissiveFactor", {"emissiveFactor", 3}},
            {"alphaCutoff", {"alphaCutoff", 1}},
            {"normalTexture/scale", {"normalScale", 1}},
            {"occlusionTexture/strength", {"occlusionStrength", 1}},
            {"extensions/KHR_materials_emissive_strength/emissiveStrength", {"emissiveStrength", 1}},
            {"extensions/KHR_materials_clearcoat/clearcoatFactor", {"clearcoatFactor", 1}},
            {"extensions/KHR_materials_clearcoat/clearcoatRoughnessFactor", {"clearcoatRoughnessFactor", 1}},
            {"extensions/KHR_materials_clearcoat/clearcoatNormalTexture/scale", {"clearcoatNormalScale", 1}},
            {"extensions/KHR_materials_ior/ior", {"ior", 1}},
            {"extensions/KHR_materials_specular/specularFactor", {"specularFactor", 1}},
            {"extensions/KHR_materials_specular/specularColorFactor", {"specularColorFactor", 3}},
            {"extensions/KHR_materials_transmission/transmissionFactor", {"transmissionFactor", 1}},
            {"extensions/KHR_materials_volume/thicknessFactor", {"thicknessFactor", 1}},
            {"extensions/KHR_materials_volume/attenuationDistance", {"attenuationDistance", 1}},
            {"extensions/KHR_materials_volume/attenuationColor", {"attenuationColor", 3}},
            {"extensions/KHR_materials_sheen/sheenColorFactor", {"sheenColorFactor", 3}},
            {"extensions/KHR_materials_sheen/sheenRoughnessFactor", {"sheenRoughnessFactor", 1}},
            {"extensions/KHR_materials_dispersion/dispersion", {"dispersion", 1}},
            {"extensions/KHR_materials_anisotropy/anisotropyStrength", {"anisotropyStrength", 1}},
            {"extensions/KHR_materials_anisotropy/anisotropyRotation", {"anisotropyRotation", 1}},
            {"extensions/KHR_materials_iridescence/iridescenceFactor", {"iridescenceFactor", 1}},
            {"extensions/KHR_materials_iridescence/iridescenceIor", {"iridescenceIor", 1}},
            {"extensions/KHR_materials_iridescence/iridescenceThicknessMinimum", {"iridescenceThicknessMinimum", 1}},
            {"extensions/KHR_materials_iridescence/iridescenceThicknessMaximum", {"iridescenceThicknessMaximum", 1}},
            {"extensions/KHR_materials_diffuse_transmission/diffuseTransmissionFactor", {"diffuseTransmissionFactor", 1}},
            {"extensions/KHR_materials_diffuse_transmission/diffuseTransmissionColorFactor", {"diffuseTransmissionColorFactor", 3}}};
        for (const auto& [path, target] : kFactors)
            if (rest == path) {
                ch.pointer.property = target.first;
                ch.width = target.second;
                return "";
            }
        // A texture's KHR_texture_transform: offset (xy of <prefix>UvTransform), scale (zw), rotation.
        static const std::pair<const char*, const char*> kTextures[] = {
            {"pbrMetallicRoughness/baseColorTexture", "baseColor"},
            {"pbrMetallicRoughness/metallicRoughnessTexture", "metallicRoughness"},
            {"normalTexture", "normal"},
            {"occlusionTexture", "occlusion"},
            {"emissiveTexture", "emissive"},
            {"extensions/KHR_materials_clearcoat/clearcoatTexture", "clearcoat"},
            {"extensions/KHR_materials_clearcoat/clearcoatRoughnessTexture", "clearcoatRoughness"},
            {"extensions/KHR_materials_clearcoat/clearcoatNormalTexture", "clearcoatNormal"},
            {"extensions/KHR_materials_specular/specularTexture", "specular"},
            {"extensions/KHR_materials_specular/specularColorTexture", "specularColor"},
            {"extensions/KHR_materials_transmission/transmissionTexture", "transmission"},
            {"extensions/KHR_materials_volume/thicknessTexture", "thickness"},
            {"extensions/KHR_materials_sheen/sheenColorTexture", "sheenColor"},
            {"extensions/KHR_materials_sheen/sheenRoughnessTexture", "sheenRoughness"},
            {"extensions/KHR_materials_anisotropy/anisotropyTexture", "anisotropy"},
            {"extensions/KHR_materials_iridescence/iridescenceTexture", "iridescence"},
            {"extensions/KHR_materials_iridescence/iridescenceThicknessTexture", "iridescenceThickness"},
            {"extensions/KHR_materials_diffuse_transmission/diffuseTransmissionTexture", "diffuseTransmission"},
            {"extensions/KHR_materials_diffuse_transmission/diffuseTransmissionColorTexture", "diffuseTransmissionColor"}};
        for (const auto& [path, prefix] : kTextures) {
            const std::string transform = std::string(path) + "/extensions/KHR_texture_transform/";
            if (rest.rfind(transform, 0) != 0) continue;
            const std::string field = rest.substr(transform.size());
            if (field == "offset") ch.pointer.property = std::string(prefix) + "UvTransform", ch.pointer.component = 0, ch.width = 2;
            else if (field == "scale") ch.pointer.property = std::string(prefix) + "UvTransform", ch.pointer.component = 2, ch.width = 2;
            else if (field == "rotation") ch.pointer.property = std::string(prefix) + "UvRotation", ch.width = 1;
            else return "animates a texture transform's '" + field + "' (offset, scale and rotation can be animated)";
            return "";
        }
        return "animates a material property the engine does not animate (factors of the core material, emissive strength, clear coat and texture transforms can be)";
    }
    if (t.size() >= 5 && t[0] == "extensions" && t[1] == "KHR_lights_punctual" && t[2] == "lights") {
        const auto l = indexToken(t[3]);
        if (!l || static_cast<std::size_t>(*l) >= count(child(child(child(root, "extensions"), "KHR_lights_punctual"), "lights")))
            return "names a light the file does not have";
        ch.pointer = {K::Light, *l, "", 0};
        const std::string rest = joined(4);
        if (rest == "color") ch.pointer.property = "color", ch.width = 3;
        else if (rest == "intensity") ch.pointer.property = "intensity", ch.width = 1;
        else if (rest == "range") ch.pointer.property = "range", ch.width = 1;
        else if (rest == "spot/innerConeAngle") ch.pointer.property = "innerCone", ch.width = 1;
        else if (rest == "spot/outerConeAngle") ch.pointer.property = "outerCone", ch.width = 1;
        else return "animates a light property other than color, intensity, range and the spot cone angles";
        return "";
    }
    if (t.size() >= 4 && t[0] == "cameras") {
        const auto c = indexToken(t[1]);
        if (!c || static_cast<std::size_t>(*c) >= count(child(root, "cameras"))) return "names a camera the file does not have";
        ch.pointer = {K::Camera, *c, "", 0};
        ch.width = 1;
        const std::string rest = joined(2);
        if (rest == "perspective/yfov") ch.pointer.property = "yfov";
        else if (rest == "perspective/znear" || rest == "orthographic/znear") ch.pointer.property = "znear";
        else if (rest == "perspective/zfar" || rest == "orthographic/zfar") ch.pointer.property = "zfar";
        else if (rest == "orthographic/xmag") ch.pointer.property = "xmag";
        else if (rest == "orthographic/ymag") ch.pointer.property = "ymag";
        else return "animates a camera property other than yfov, znear, zfar, xmag and ymag";
        return "";
    }
    return "points at something the engine does not animate (nodes, materials, KHR_lights_punctual lights and cameras can be)";
}

}  // namespace

void readGltfAnimations(const std::string& path, const GltfJson& doc, const std::vector<int>& gltfNode, const GltfBuffers& buffers, ModelData& model,
                        Diagnostics& out) {
    const Json& root = doc.root;
    // glTF node -> model node.
    std::vector<int> toModel(child(root, "nodes").is_array() ? child(root, "nodes").size() : 0, -1);
    for (std::size_t n = 0; n < gltfNode.size(); ++n)
        if (gltfNode[n] >= 0 && static_cast<std::size_t>(gltfNode[n]) < toModel.size()) toModel[static_cast<std::size_t>(gltfNode[n])] = static_cast<int>(n);
    // Morph weights at rest: the node's, else its mesh's.
    for (std::size_t g = 0; g < toModel.size(); ++g) {
        if (toModel[g] < 0) continue;
        const Json& node = root["nodes"][g];
        const std::int64_t meshIndex = integer(node, "mesh", -1);
        const Json& meshes = child(root, "meshes");
        const Json* weights = &child(node, "weights");
        if (!weights->is_array() && meshes.is_array() && meshIndex >= 0 && static_cast<std::size_t>(meshIndex) < meshes.size())
            weights = &child(meshes[static_cast<std::size_t>(meshIndex)], "weights");
        if (!weights->is_array()) continue;
        std::vector<float>& into = model.nodes[static_cast<std::size_t>(toModel[g])].weights;
        into.clear();
        for (const Json& w : *weights) into.push_back(w.is_number() && std::isfinite(w.get<double>()) ? static_cast<float>(w.get<double>()) : 0.0f);
    }
    const Json& animations = child(root, "animations");
    for (std::size_t a = 0; animations.is_array() && a < animations.size(); ++a) {
        const Json& animation = animations[a];
        ModelAnimation made;
        made.name = child(animation, "name").is_string() && !child(animation, "name").get<std::string>().empty() ? child(animation, "name").get<std::string>()
                                                                                                                : "animation " + std::to_string(a);
        const Json& samplers = child(animation, "samplers");
        const Json& channels = child(animation, "channels");
        const SourcePos pos = gltfPosition(path, doc, "\"animations\"");
        for (std::size_t c = 0; channels.is_array() && c < channels.size(); ++c) {
            const Json& channel = channels[c];
            const Json& target = child(channel, "target");
            const std::string where = "animation '" + made.name + "' channel " + std::to_string(c);
            const std::string property = child(target, "path").is_string() ? child(target, "path").get<std::string>() : "";
            using P = AnimationChannel::Property;
            AnimationChannel ch;
            if (property == "pointer") {
                const Json& p = child(child(child(target, "extensions"), "KHR_animation_pointer"), "pointer");
                const std::string pointer = p.is_string() ? p.get<std::string>() : "";
                if (const std::string why = readPointer(pointer, root, toModel, ch); !why.empty()) {
                    out.warning(pos, where + ": KHR_animation_pointer '" + pointer + "' " + why + "; the channel is left out");
                    continue;
                }
            } else {
                if (property == "translation") ch.property = P::Translation, ch.width = 3;
                else if (property == "rotation") ch.property = P::Rotation, ch.width = 4;
                else if (property == "scale") ch.property = P::Scale, ch.width = 3;
                else if (property == "weights") ch.property = P::Weights, ch.width = 0;
                else {
                    out.warning(pos, where + " animates '" + property + "', which is not a node's translation, rotation, scale or weights, nor a KHR_animation_pointer 'pointer'; it is left out");
                    continue;
                }
                const std::int64_t node = integer(target, "node", -1);
                if (node < 0 || static_cast<std::size_t>(node) >= toModel.size() || toModel[static_cast<std::size_t>(node)] < 0) continue;  // not in the scene
                ch.node = toModel[static_cast<std::size_t>(node)];
            }
            const std::int64_t s = integer(channel, "sampler", -1);
            if (!samplers.is_array() || s < 0 || static_cast<std::size_t>(s) >= samplers.size()) continue;  // the preflight said so
            const Json& sampler = samplers[static_cast<std::size_t>(s)];
            const std::string interpolation = child(sampler, "interpolation").is_string() ? child(sampler, "interpolation").get<std::string>() : "LINEAR";
            using I = AnimationChannel::Interpolation;
            if (interpolation == "STEP") ch.interpolation = I::Step;
            else if (interpolation == "CUBICSPLINE") ch.interpolation = I::CubicSpline;
            else if (interpolation == "LINEAR") ch.interpolation = I::Linear;
            else {
                out.error(pos, "model " + where + ": sampler " + std::to_string(s) + " has interpolation '" + interpolation + "' (expected LINEAR, STEP or CUBICSPLINE)");
                return;
            }
            std::string why;
            auto times = accessorFloats(doc, integer(sampler, "input", -1), 1, buffers, why);
            if (!times) {
                out.error(pos, "model " + where + ": its input " + why);
                return;
            }
            const std::size_t keys = times->size();
            const std::size_t perKey = ch.interpolation == I::CubicSpline ? 3 : 1;
            // Weights: as many per key as the node's mesh has morph targets.
            std::optional<std::vector<float>> values;
            if (ch.property == P::Weights) {
                values = accessorFloats(doc, integer(sampler, "output", -1), 1, buffers, why);
                if (values && keys > 0) ch.width = static_cast<int>(values->size() / (keys * perKey));
            } else {
                values = accessorFloats(doc, integer(sampler, "output", -1), ch.width, buffers, why);
            }
            if (!values) {
                out.error(pos, "model " + where + ": its output " + why);
                return;
            }
            if (keys == 0 || ch.width <= 0) continue;
            const std::size_t group = perKey * static_cast<std::size_t>(ch.width);
            if (values->size() != keys * group) {
                out.error(pos, "model " + where + ": its sampler has " + std::to_string(keys) + " key times but " +
                                   std::to_string(values->size() / static_cast<std::size_t>(ch.width)) + " output values (" + interpolation +
                                   " needs " + std::to_string(keys * perKey) + ")");
                return;
            }
            static constexpr const char* kNames[] = {"translation", "rotation", "scale", "weights", "pointer", "visible"};
            // Key times are finite and increasing: checkAccessorValues refused the file before Assimp read it otherwise.
            for (std::size_t k = 0; k < keys; ++k) {
                const std::string owner = ch.node >= 0 ? "of node '" + model.nodes[static_cast<std::size_t>(ch.node)].name + "'" : "channel " + std::to_string(c);
                const std::string key = "model animation '" + made.name + "' " + owner + ": " +
                                        kNames[static_cast<int>(ch.property)] + " key " + std::to_string(k);
                // Tangents of a CUBICSPLINE key are checked as values are: finite.
                for (std::size_t g = 0; g < perKey; ++g) {
                    const float* v = values->data() + k * group + g * static_cast<std::size_t>(ch.width);
                    const bool isValue = perKey == 1 || g == 1;
                    const std::string why = isValue ? badKeyValue(ch.property, v, ch.width)
                                                    : (std::all_of(v, v + ch.width, [](float x) { return std::isfinite(x); }) ? "" : "has a tangent that is not finite (NaN or infinity)");
                    if (!why.empty()) {
                        out.error(pos, key + " " + why);
                        return;
                    }
                }
            }
            ch.times = std::move(*times);
            ch.values = std::move(*values);
            made.duration = std::max(made.duration, ch.times.back());
            ch.prepare();
            made.channels.push_back(std::move(ch));
        }
        if (!made.channels.empty()) model.animations.push_back(std::move(made));
    }
}

}  // namespace tessera::asset::detail
