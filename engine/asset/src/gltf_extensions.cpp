#include "gltf_extensions.hpp"

#include <set>

#include "json_locate.hpp"

namespace tessera::asset::detail {

namespace {

struct Extension {
    std::string_view name;
    const char* without;  // "" where it is implemented
};

// Every Khronos (KHR_) and multi-vendor (EXT_) extension in the registry that affects how a file looks or loads.
constexpr Extension kExtensions[] = {
    {"KHR_materials_emissive_strength", ""},
    {"KHR_materials_unlit", ""},
    {"KHR_materials_clearcoat", ""},
    {"KHR_materials_ior", ""},
    {"KHR_materials_specular", ""},
    {"KHR_texture_transform", ""},
    {"KHR_lights_punctual", ""},
    {"KHR_mesh_quantization", ""},       // dequantized before Assimp reads the file (gltf_normalize.cpp)
    {"KHR_animation_pointer", ""},
    {"KHR_draco_mesh_compression", ""},  // decoded by Assimp (Debian's is built with Draco)
    {"KHR_xmp_json_ld", ""},             // metadata: nothing to draw
    {"KHR_materials_transmission", ""},  // needs a colour copy pass in the pipeline (data/pipelines/forward.pipeline.yaml has one)
    {"KHR_materials_volume", ""},
    {"KHR_materials_sheen", ""},
    {"KHR_materials_iridescence", ""},
    {"KHR_materials_anisotropy", ""},
    {"KHR_materials_dispersion", ""},    // with KHR_materials_transmission and a volume
    {"KHR_materials_diffuse_transmission", ""},
    {"KHR_materials_variants", ""},      // chosen by a scene's `model: {variant: NAME}`
    {"KHR_materials_pbrSpecularGlossiness", ""},  // converted to metal-roughness with KHR_materials_specular (gltf_document.cpp)
    {"KHR_texture_basisu", "KTX2 (Basis Universal) textures cannot be decoded (there is no decoder in Debian): the file's PNG or JPEG fallback is drawn where it has one, else nothing"},
    {"EXT_texture_webp", ""},            // decoded by libwebp (image_data.cpp)
    {"EXT_texture_avif", "AVIF textures cannot be decoded; a texture without another image is left out"},
    {"EXT_meshopt_compression", ""},     // decoded by meshoptimizer (gltf_normalize.cpp)
    {"KHR_meshopt_compression", ""},
    {"EXT_mesh_gpu_instancing", ""},     // instances as child nodes (gltf_document.cpp readGltfInstances)
    {"KHR_node_visibility", ""},
    {"EXT_lights_image_based", "the file's image-based light is not used (the scene's environment lights it)"},
};

}  // namespace

const char* gltfExtensionShortfall(std::string_view name) {
    for (const Extension& e : kExtensions)
        if (e.name == name) return e.without;
    return nullptr;
}

bool checkGltfExtensions(const std::string& path, std::string_view text, const nlohmann::json& root, Diagnostics& out) {
    if (!root.is_object()) return true;
    bool ok = true;
    auto at = [&](const char* list, std::size_t index) {
        SourcePos pos{path};
        if (const auto offset = jsonOffset(text, {list, std::to_string(index)})) lineAndColumn(text, *offset, pos.line, pos.column);
        return pos;
    };
    std::set<std::string> required;
    if (const auto r = root.find("extensionsRequired"); r != root.end() && r->is_array())
        for (std::size_t i = 0; i < r->size(); ++i) {
            if (!(*r)[i].is_string()) continue;
            const std::string name = (*r)[i].get<std::string>();
            required.insert(name);
            const char* without = gltfExtensionShortfall(name);
            if (without && *without == '\0') continue;
            ok = false;
            out.error(at("extensionsRequired", i),
                      "the model requires glTF extension " + name + " (extensionsRequired), which the engine does not implement" +
                          (without ? std::string(": ") + without : std::string(" (an extension it does not know)")) +
                          "; glTF says such a file must not be loaded");
        }
    if (const auto u = root.find("extensionsUsed"); u != root.end() && u->is_array())
        for (std::size_t i = 0; i < u->size(); ++i) {
            if (!(*u)[i].is_string()) continue;
            const std::string name = (*u)[i].get<std::string>();
            if (required.count(name)) continue;
            const char* without = gltfExtensionShortfall(name);
            if (without && *without == '\0') continue;
            out.warning(at("extensionsUsed", i), "the model uses glTF extension " + name + ", which the engine does not implement: " +
                                                     (without ? std::string(without) : std::string("whatever it adds is left out (an extension the engine does not know)")));
        }
    return ok;
}

}  // namespace tessera::asset::detail
