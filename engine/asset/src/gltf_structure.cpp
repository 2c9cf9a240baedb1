// glTF preflight, part two: everything that refers to accessors and nodes (see gltf_checker.hpp).
#include <algorithm>
#include <cstdio>
#include <optional>
#include <vector>
#include <string>

#include "gltf_checker.hpp"

namespace tessera::asset::detail::gltf {

namespace {

// `quantized`: the file uses KHR_mesh_quantization, which allows integer positions, normals, tangents and texture
// coordinates (gltf_normalize.hpp turns them into floats before anything reads them).
bool attributeTypeOk(const std::string& semantic, const AccessorInfo& info, bool quantized, std::string& expected) {
    const auto startsWith = [&](const char* prefix) { return semantic.rfind(prefix, 0) == 0; };
    const std::uint64_t t = info.componentType;
    const bool anyInteger = t >= 5120 && t <= 5123, signedInteger = t == 5120 || t == 5122;
    if (semantic == "POSITION") {
        expected = quantized ? "VEC3 of FLOAT, BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT (KHR_mesh_quantization)" : "VEC3 of FLOAT";
        return info.type == "VEC3" && (t == 5126 || (quantized && anyInteger));
    }
    if (semantic == "NORMAL") {
        expected = quantized ? "VEC3 of FLOAT, normalized BYTE or normalized SHORT (KHR_mesh_quantization)" : "VEC3 of FLOAT";
        return info.type == "VEC3" && (t == 5126 || (quantized && signedInteger));
    }
    if (semantic == "TANGENT") {
        expected = quantized ? "VEC4 of FLOAT, normalized BYTE or normalized SHORT (KHR_mesh_quantization)" : "VEC4 of FLOAT";
        return info.type == "VEC4" && (t == 5126 || (quantized && signedInteger));
    }
    if (startsWith("TEXCOORD_")) {
        expected = quantized ? "VEC2 of FLOAT, BYTE, UNSIGNED_BYTE, SHORT or UNSIGNED_SHORT (KHR_mesh_quantization)" : "VEC2 of FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT";
        return info.type == "VEC2" && (t == 5126 || t == 5121 || t == 5123 || (quantized && anyInteger));
    }
    if (startsWith("COLOR_")) {
        expected = "VEC3 or VEC4 of FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT";
        return (info.type == "VEC3" || info.type == "VEC4") && (t == 5126 || t == 5121 || t == 5123);
    }
    if (startsWith("JOINTS_")) {
        expected = "VEC4 of UNSIGNED_BYTE or UNSIGNED_SHORT";
        return info.type == "VEC4" && (t == 5121 || t == 5123);
    }
    if (startsWith("WEIGHTS_")) {
        expected = "VEC4 of FLOAT, UNSIGNED_BYTE or UNSIGNED_SHORT";
        return info.type == "VEC4" && (t == 5126 || t == 5121 || t == 5123);
    }
    return true;  // application-specific attributes ("_FOO") are ignored by Assimp
}

bool usesQuantization(const Json& root) {
    if (!root.contains("extensionsUsed") || !root["extensionsUsed"].is_array()) return false;
    for (const Json& name : root["extensionsUsed"])
        if (name == "KHR_mesh_quantization") return true;
    return false;
}

void checkAttributes(Checker& check, Document& doc, const Json& attributes, const std::string& what, bool target) {
    if (!attributes.is_object()) {
        check.error(what + " has 'attributes' that is not an object");
        return;
    }
    std::optional<std::uint64_t> count;
    for (const auto& [semantic, value] : attributes.items()) {
        const std::string attributeWhat = what + " attribute " + semantic;
        if (!value.is_number_unsigned() || value.get<std::uint64_t>() >= doc.accessors.size()) {
            check.error(attributeWhat + " does not name one of the file's " + std::to_string(doc.accessors.size()) + " accessors");
            continue;
        }
        const std::uint64_t index = value.get<std::uint64_t>();
        const AccessorInfo& info = doc.accessors[index];
        std::string expected;
        // Morph targets store VEC3 deltas for tangents too (KHR_mesh_quantization: signed integers for all three).
        const bool quantized = usesQuantization(doc.root);
        const bool ok = target && semantic == "TANGENT"
                            ? info.type == "VEC3" && (info.componentType == 5126 || (quantized && (info.componentType == 5120 || info.componentType == 5122)))
                            : attributeTypeOk(semantic, info, quantized, expected);
        if (!ok)
            check.error(attributeWhat + " uses accessor " + std::to_string(index) + " of type " + info.type +
                        " with componentType " + std::to_string(info.componentType) + " (expected " +
                        (expected.empty() ? std::string("VEC3 of FLOAT") : expected) + ")");
        if (count && *count != info.count)
            check.error(attributeWhat + " has " + std::to_string(info.count) + " elements, but the other attributes have " +
                        std::to_string(*count));
        count = info.count;
    }
    if (!target && !attributes.contains("POSITION")) check.error(what + " has no POSITION attribute");
    // Assimp 5.2 reads every JOINTS_n (WEIGHTS_n) set as the first set's component type and fails on a file that mixes
    // them ("elemSize 8 > targetElemSize 4"): said here, with what to change.
    for (const char* prefix : {"JOINTS_", "WEIGHTS_"}) {
        const std::string first = std::string(prefix) + "0";
        if (!attributes.contains(first) || !attributes[first].is_number_unsigned() || attributes[first].get<std::uint64_t>() >= doc.accessors.size()) continue;
        const std::uint64_t type = doc.accessors[attributes[first].get<std::uint64_t>()].componentType;
        for (int set = 1; set < 8; ++set) {
            const std::string name = std::string(prefix) + std::to_string(set);
            if (!attributes.contains(name) || !attributes[name].is_number_unsigned() || attributes[name].get<std::uint64_t>() >= doc.accessors.size()) continue;
            const std::uint64_t other = doc.accessors[attributes[name].get<std::uint64_t>()].componentType;
            if (other != type)
                check.error(what + " attribute " + name + " has componentType " + std::to_string(other) + " and " + first + " has " + std::to_string(type) +
                            " (the importer needs every set of one attribute in one component type)");
        }
    }
}


}  // namespace

void checkMeshes(Checker& check, Document& doc) {
    const std::size_t materials = doc.root.contains("materials") && doc.root["materials"].is_array() ? doc.root["materials"].size() : 0;
    const auto meshes = check.objects(doc.root, "meshes", "");
    for (std::size_t m = 0; m < meshes.size(); ++m) {
        const std::string meshWhat = "glTF mesh " + std::to_string(m);
        const auto primitives = check.objects(*meshes[m], "primitives", meshWhat + " ");
        if (primitives.empty()) check.error(meshWhat + " has no primitives");
        for (std::size_t p = 0; p < primitives.size(); ++p) {
            const Json& primitive = *primitives[p];
            const std::string what = meshWhat + " primitive " + std::to_string(p);
            if (!primitive.contains("attributes")) check.error(what + " has no 'attributes'");
            else checkAttributes(check, doc, primitive["attributes"], what, false);
            if (const auto indices = check.reference(primitive, "indices", doc.accessors.size(), what, "accessor")) {
                const AccessorInfo& info = doc.accessors[*indices];
                if (info.type != "SCALAR" || (info.componentType != 5121 && info.componentType != 5123 && info.componentType != 5125))
                    check.error(what + " has indices in accessor " + std::to_string(*indices) + " of type " + info.type +
                                " with componentType " + std::to_string(info.componentType) +
                                " (expected SCALAR of an unsigned integer type)");
            }
            const auto mode = check.unsignedValue(primitive, "mode", what);
            if (mode && *mode > 6) check.error(what + " has unknown mode " + std::to_string(*mode));
            // Too few indices for one triangle of a strip or fan (Assimp allocated for a negative count: bad_alloc), or
            // a triangle list that is not whole triangles (issue #39 case 22).
            const std::uint64_t drawMode = mode.value_or(4);
            if (const auto indices = check.reference(primitive, "indices", doc.accessors.size(), what, "accessor"); indices && drawMode >= 4 && drawMode <= 6) {
                const std::uint64_t count = doc.accessors[*indices].count;
                if ((drawMode == 4 && count % 3 != 0) || count < 3)
                    check.error(what + " has " + std::to_string(count) + " indices for " +
                                (drawMode == 4 ? "a triangle list (expected a multiple of 3)" : drawMode == 5 ? "a triangle strip (expected at least 3)" : "a triangle fan (expected at least 3)"));
            }
            (void)check.reference(primitive, "material", materials, what, "material");
            const auto targets = check.objects(primitive, "targets", what + " ");
            for (std::size_t t = 0; t < targets.size(); ++t)
                checkAttributes(check, doc, *targets[t], what + " morph target " + std::to_string(t), true);
        }
    }
}

// Why a node's matrix is not a composition of translation, rotation and scale (glTF requires it: animation,
// skinning and the importer's decomposition assume it), or null: its bottom row must be 0 0 0 1 and the columns
// of its upper 3x3 mutually orthogonal (any lengths, zero included). The tolerance (cosine 1e-3) admits matrices
// written as floats.
const char* nonTrsMatrix(const Json& node) {
    if (!node.contains("matrix")) return nullptr;
    const Json& m = node["matrix"];
    if (!m.is_array() || m.size() != 16) return nullptr;  // finiteNumbers reports the shape
    double v[16];
    for (std::size_t i = 0; i < 16; ++i) {
        if (!m[i].is_number()) return nullptr;
        v[i] = m[i].get<double>();
    }
    if (!std::isfinite(v[0])) return nullptr;
    const double scale = std::max({std::abs(v[0]), std::abs(v[5]), std::abs(v[10]), std::abs(v[12]), std::abs(v[13]), std::abs(v[14]), 1.0});
    if (std::abs(v[3]) > 1e-6 * scale || std::abs(v[7]) > 1e-6 * scale || std::abs(v[11]) > 1e-6 * scale || std::abs(v[15] - 1.0) > 1e-6)
        return "is projective (its bottom row is not 0 0 0 1)";
    for (int a = 0; a < 3; ++a)
        for (int b = a + 1; b < 3; ++b) {
            const double* ca = v + 4 * a;
            const double* cb = v + 4 * b;
            const double dot = ca[0] * cb[0] + ca[1] * cb[1] + ca[2] * cb[2];
            const double lengths = std::sqrt((ca[0] * ca[0] + ca[1] * ca[1] + ca[2] * ca[2]) * (cb[0] * cb[0] + cb[1] * cb[1] + cb[2] * cb[2]));
            if (std::abs(dot) > 1e-3 * lengths) return "shears (its columns are not at right angles)";
        }
    return nullptr;
}

void checkNodes(Checker& check, Document& doc) {
    const auto count = [&](const char* key) {
        return doc.root.contains(key) && doc.root[key].is_array() ? doc.root[key].size() : std::size_t{0};
    };
    const auto nodes = check.objects(doc.root, "nodes", "");
    std::vector<std::optional<std::size_t>> parent(nodes.size());
    for (std::size_t n = 0; n < nodes.size(); ++n) {
        const Json& node = *nodes[n];
        const std::string what = "glTF node " + std::to_string(n);
        (void)check.reference(node, "mesh", count("meshes"), what, "mesh");
        (void)check.reference(node, "skin", count("skins"), what, "skin");
        (void)check.reference(node, "camera", count("cameras"), what, "camera");
        check.finiteNumbers(node, "matrix", 16, what);
        if (const char* why = nonTrsMatrix(node))
            check.error(what + " has a 'matrix' that " + why + "; glTF requires a matrix to be a translation, rotation and scale (write those instead)");
        check.finiteNumbers(node, "translation", 3, what);
        check.finiteNumbers(node, "rotation", 4, what);
        if (node.contains("rotation") && node["rotation"].is_array() && node["rotation"].size() == 4) {
            double length = 0.0;
            for (const Json& v : node["rotation"]) length += v.is_number() ? v.get<double>() * v.get<double>() : 1.0;
            if (length < 1e-12) check.error(what + " has a 'rotation' of zero length (a unit quaternion is required; [0, 0, 0, 1] is none)");
        }
        check.finiteNumbers(node, "scale", 3, what);
        if (!node.contains("children")) continue;
        if (!node["children"].is_array()) {
            check.error(what + " has 'children' that is not an array");
            continue;
        }
        for (const Json& child : node["children"]) {
            if (!child.is_number_unsigned() || child.get<std::uint64_t>() >= nodes.size()) {
                check.error(what + " has a child that is not one of the file's " + std::to_string(nodes.size()) + " nodes");
                continue;
            }
            const auto c = static_cast<std::size_t>(child.get<std::uint64_t>());
            if (parent[c]) check.error("glTF node " + std::to_string(c) + " has two parents (the node graph must be a forest)");
            else parent[c] = n;
        }
    }
    // With single parents, each node's depth once (memoised, so a chain of any length costs its nodes, not nodes x
    // depth): a node met again on its own walk up is a cycle; a tree deeper than kMaxNodeDepth is refused (Assimp reads
    // node trees recursively: 20 000 levels exhausted its stack).
    constexpr std::size_t kUnknown = ~std::size_t{0}, kWalking = kUnknown - 1;
    std::vector<std::size_t> depth(nodes.size(), kUnknown);
    std::vector<std::size_t> walk;
    for (std::size_t n = 0; n < nodes.size() && !check.failed(); ++n) {
        walk.clear();
        bool cycle = false;
        for (std::size_t at = n;;) {  // up to a root, a node of known depth, or one already on this walk
            if (depth[at] == kWalking) {
                cycle = true;
                break;
            }
            if (depth[at] != kUnknown) break;
            depth[at] = kWalking;
            walk.push_back(at);
            if (!parent[at]) break;
            at = *parent[at];
        }
        if (cycle) {
            check.error("glTF node " + std::to_string(n) + " is its own ancestor (the node graph has a cycle)");
            break;
        }
        // Down the walk: each node one below its parent (whose depth is known by then), a root at 0.
        for (auto it = walk.rbegin(); it != walk.rend(); ++it) depth[*it] = parent[*it] ? depth[*parent[*it]] + 1 : 0;
        if (depth[n] > kMaxNodeDepth) {
            check.error("glTF node " + std::to_string(n) + " is " + std::to_string(depth[n]) + " levels below its root (the engine reads node trees up to " +
                        std::to_string(kMaxNodeDepth) + " levels deep)");
            break;
        }
    }
    const auto scenes = check.objects(doc.root, "scenes", "");
    for (std::size_t s = 0; s < scenes.size(); ++s) {
        if (!scenes[s]->contains("nodes")) continue;
        const Json& roots = (*scenes[s])["nodes"];
        if (!roots.is_array()) check.error("glTF scene " + std::to_string(s) + " has 'nodes' that is not an array");
        else
            for (const Json& root : roots)
                if (!root.is_number_unsigned() || root.get<std::uint64_t>() >= nodes.size())
                    check.error("glTF scene " + std::to_string(s) + " names a node that does not exist");
    }
    (void)check.reference(doc.root, "scene", scenes.size(), "glTF document", "scene");
}

// Every KHR_texture_transform in a material (any texture, core or extension): Assimp's JSON reader asserts on an
// offset or scale that is not two numbers, or a rotation that is not a number.
void checkTextureTransforms(Checker& check, const Json& value, const std::string& what) {
    if (value.is_array()) {
        for (const Json& v : value) checkTextureTransforms(check, v, what);
        return;
    }
    if (!value.is_object()) return;
    for (const auto& [key, v] : value.items()) {
        if (key == "KHR_texture_transform") {
            if (!v.is_object()) {
                check.error(what + " has a KHR_texture_transform that is not an object");
                continue;
            }
            for (const char* pair : {"offset", "scale"})
                if (v.contains(pair) && !(v[pair].is_array() && v[pair].size() == 2 && v[pair][0].is_number() && v[pair][1].is_number()))
                    check.error(what + " has a KHR_texture_transform '" + pair + "' that is not two numbers (" + v[pair].dump().substr(0, 40) + ")");
            if (v.contains("rotation") && !v["rotation"].is_number())
                check.error(what + " has a KHR_texture_transform 'rotation' that is not a number");
            if (v.contains("texCoord") && !v["texCoord"].is_number_unsigned())
                check.error(what + " has a KHR_texture_transform 'texCoord' that is not a non-negative integer");
            continue;
        }
        checkTextureTransforms(check, v, what);
    }
}

void checkCameras(Checker& check, Document& doc) {
    const auto materials = check.objects(doc.root, "materials", "");
    for (std::size_t m = 0; m < materials.size(); ++m) checkTextureTransforms(check, *materials[m], "glTF material " + std::to_string(m));
    const auto cameras = check.objects(doc.root, "cameras", "");
    for (std::size_t c = 0; c < cameras.size(); ++c) {
        const Json& camera = *cameras[c];
        for (const char* kind : {"perspective", "orthographic"}) {
            if (!camera.contains(kind) || !camera[kind].is_object()) continue;
            const Json& p = camera[kind];
            if (!p.contains("zfar") || !p["zfar"].is_number() || !p.contains("znear") || !p["znear"].is_number()) continue;
            const double znear = p["znear"].get<double>(), zfar = p["zfar"].get<double>();
            if (!(zfar > znear)) {
                char values[96];
                std::snprintf(values, sizeof values, "zfar %g is not greater than znear %g", zfar, znear);
                check.error("glTF camera " + std::to_string(c) + " (" + kind + "): " + values + " (glTF requires zfar > znear)");
            }
        }
    }
    // A spot light's inner cone wider than its outer one (Assimp refuses that too).
    if (!doc.root.contains("extensions") || !doc.root["extensions"].is_object()) return;
    const Json& ext = doc.root["extensions"];
    if (!ext.contains("KHR_lights_punctual") || !ext["KHR_lights_punctual"].is_object()) return;
    const auto lights = check.objects(ext["KHR_lights_punctual"], "lights", "KHR_lights_punctual ");
    for (std::size_t l = 0; l < lights.size(); ++l) {
        const Json& light = *lights[l];
        if (!light.contains("spot") || !light["spot"].is_object()) continue;
        const Json& spot = light["spot"];
        const double inner = spot.contains("innerConeAngle") && spot["innerConeAngle"].is_number() ? spot["innerConeAngle"].get<double>() : 0.0;
        const double outer = spot.contains("outerConeAngle") && spot["outerConeAngle"].is_number() ? spot["outerConeAngle"].get<double>() : 0.7853981633974483;
        if (inner > outer) {
            char values[96];
            std::snprintf(values, sizeof values, "innerConeAngle %g is larger than outerConeAngle %g", inner, outer);
            check.error("glTF KHR_lights_punctual light " + std::to_string(l) + ": " + values + " (glTF requires inner < outer)");
        }
    }
}

void checkSkinsAndAnimations(Checker& check, Document& doc) {
    const std::size_t nodeCount = doc.root.contains("nodes") && doc.root["nodes"].is_array() ? doc.root["nodes"].size() : 0;
    const auto skins = check.objects(doc.root, "skins", "");
    for (std::size_t s = 0; s < skins.size(); ++s) {
        const std::string what = "glTF skin " + std::to_string(s);
        if (const auto matrices = check.reference(*skins[s], "inverseBindMatrices", doc.accessors.size(), what, "accessor")) {
            if (doc.accessors[*matrices].type != "MAT4" || doc.accessors[*matrices].componentType != 5126)
                check.error(what + " has inverseBindMatrices that are not MAT4 of FLOAT");
            else if (skins[s]->contains("joints") && (*skins[s])["joints"].is_array() && doc.accessors[*matrices].count < (*skins[s])["joints"].size())
                // Assimp reads one per joint: past the accessor otherwise (issue #39 case 19).
                check.error(what + " has " + std::to_string(doc.accessors[*matrices].count) + " inverse bind matrices for " +
                            std::to_string((*skins[s])["joints"].size()) + " joints (glTF needs one per joint)");
        }
        (void)check.reference(*skins[s], "skeleton", nodeCount, what, "node");
        if (skins[s]->contains("joints") && (*skins[s])["joints"].is_array() && (*skins[s])["joints"].size() > kMaxSkinJoints) {
            check.error(what + " has " + std::to_string((*skins[s])["joints"].size()) + " joints (the engine skins with up to " + std::to_string(kMaxSkinJoints) +
                        " joints a skin)");
            continue;
        }
        if (skins[s]->contains("joints") && (*skins[s])["joints"].is_array())
            for (const Json& joint : (*skins[s])["joints"])
                if (!joint.is_number_unsigned() || joint.get<std::uint64_t>() >= nodeCount)
                    check.error(what + " names a joint node that does not exist");
    }
    const auto animations = check.objects(doc.root, "animations", "");
    std::uint64_t keys = 0;  // output values, each a key's (or a CUBICSPLINE key's three)
    for (std::size_t a = 0; a < animations.size(); ++a) {
        const std::string what = "glTF animation " + std::to_string(a);
        const auto samplers = check.objects(*animations[a], "samplers", what + " ");
        std::vector<std::optional<std::uint64_t>> inputs, outputs;
        for (const Json* sampler : samplers) {
            inputs.push_back(check.reference(*sampler, "input", doc.accessors.size(), what + " sampler", "accessor"));
            outputs.push_back(check.reference(*sampler, "output", doc.accessors.size(), what + " sampler", "accessor"));
            if (outputs.back()) keys += doc.accessors[*outputs.back()].count;
            if (keys > kMaxAnimationValues) {
                check.error(what + " brings the file's animation values past " + std::to_string(kMaxAnimationValues) +
                            " (the engine reads up to that many per file: an hour of 60 Hz keys for 77 channels)");
                return;
            }
            if (inputs.back() && (doc.accessors[*inputs.back()].type != "SCALAR" || doc.accessors[*inputs.back()].componentType != 5126))
                check.error(what + " sampler " + std::to_string(inputs.size() - 1) + " has an input that is not SCALAR of FLOAT (key times)");
        }
        const auto channels = check.objects(*animations[a], "channels", what + " ");
        for (std::size_t c = 0; c < channels.size(); ++c) {
            const Json* channel = channels[c];
            const auto s = check.reference(*channel, "sampler", samplers.size(), what + " channel", "sampler");
            if (!channel->contains("target") || !(*channel)["target"].is_object()) continue;
            const Json& target = (*channel)["target"];
            (void)check.reference(target, "node", nodeCount, what + " channel target", "node");
            // Key counts as the path needs them (Assimp reads as many values as it expects: past the array otherwise).
            if (!s || !inputs[*s] || !outputs[*s] || !target.contains("path") || !target["path"].is_string()) continue;
            const std::string path = target["path"];
            const Json& sampler = *samplers[*s];
            const bool cubic = sampler.contains("interpolation") && sampler["interpolation"] == "CUBICSPLINE";
            const AccessorInfo& in = doc.accessors[*inputs[*s]];
            const AccessorInfo& out = doc.accessors[*outputs[*s]];
            const std::uint64_t perKey = cubic ? 3 : 1;
            const std::string channelWhat = what + " channel " + std::to_string(c) + " (" + path + ")";
            if (path == "translation" || path == "rotation" || path == "scale") {
                const char* type = path == "rotation" ? "VEC4" : "VEC3";
                if (out.type != type)
                    check.error(channelWhat + " has output values of type " + out.type + " (expected " + type + ")");
                else if (out.count != in.count * perKey)
                    check.error(channelWhat + " has " + std::to_string(in.count) + " key times and " + std::to_string(out.count) + " output values (" +
                                (cubic ? "CUBICSPLINE needs 3 per key: in-tangent, value, out-tangent" : "one per key") + ")");
            } else if (path == "weights") {
                if (out.type != "SCALAR")
                    check.error(channelWhat + " has output values of type " + out.type + " (expected SCALAR, one per morph target per key)");
                else if (in.count == 0 || out.count % (in.count * perKey) != 0)
                    check.error(channelWhat + " has " + std::to_string(out.count) + " output values for " + std::to_string(in.count) +
                                " key times (a multiple of " + std::to_string(perKey) + " x the key count is needed)");
            }
        }
    }
    const auto images = check.objects(doc.root, "images", "");
    for (std::size_t i = 0; i < images.size(); ++i)
        (void)check.reference(*images[i], "bufferView", doc.viewBytes.size(), "glTF image " + std::to_string(i), "bufferView");
    const std::size_t samplers = doc.root.contains("samplers") && doc.root["samplers"].is_array() ? doc.root["samplers"].size() : 0;
    const auto textures = check.objects(doc.root, "textures", "");
    for (std::size_t t = 0; t < textures.size(); ++t) {
        (void)check.reference(*textures[t], "source", images.size(), "glTF texture " + std::to_string(t), "image");
        (void)check.reference(*textures[t], "sampler", samplers, "glTF texture " + std::to_string(t), "sampler");
    }
    const auto materials = check.objects(doc.root, "materials", "");
    for (std::size_t m = 0; m < materials.size(); ++m) {
        const std::string what = "glTF material " + std::to_string(m);
        const Json& material = *materials[m];
        const auto textureInfo = [&](const Json& owner, const char* key) {
            if (owner.contains(key) && owner[key].is_object())
                (void)check.reference(owner[key], "index", textures.size(), what + " " + key, "texture");
        };
        textureInfo(material, "normalTexture");
        textureInfo(material, "occlusionTexture");
        textureInfo(material, "emissiveTexture");
        if (material.contains("pbrMetallicRoughness") && material["pbrMetallicRoughness"].is_object()) {
            textureInfo(material["pbrMetallicRoughness"], "baseColorTexture");
            textureInfo(material["pbrMetallicRoughness"], "metallicRoughnessTexture");
        }
    }
}

}  // namespace tessera::asset::detail::gltf
