// What the document says about nodes and primitives beyond Assimp's scene: EXT_mesh_gpu_instancing's instances
// (child nodes) and KHR_materials_variants' mappings (gltf_document.hpp declares both).
#include <algorithm>
#include <cmath>
#include <optional>

#include <glm/gtc/quaternion.hpp>

#include "gltf_animation.hpp"
#include "gltf_document.hpp"
#include "gltf_json.hpp"
#include "json_locate.hpp"

namespace tessera::asset::detail {

using namespace json;  // NOLINT(google-build-using-namespace): the document's value readers

void readGltfInstances(const std::string& path, const GltfJson& doc, const std::vector<int>& gltfNode, const GltfBuffers& buffers, ModelData& model,
                       Diagnostics& out) {
    std::size_t total = 0;
    const std::size_t original = std::min(gltfNode.size(), model.nodes.size());
    for (std::size_t n = 0; n < original; ++n) {
        const Json& node = element(doc.root, "nodes", gltfNode[n]);
        const Json& instancing = child(child(node, "extensions"), "EXT_mesh_gpu_instancing");
        if (!instancing.is_object()) continue;
        const std::string where = "nodes[" + std::to_string(gltfNode[n]) + "] ('" + model.nodes[n].name + "')";
        SourcePos pos{path};
        if (const auto at = jsonOffset(doc.text, {"nodes", std::to_string(gltfNode[n]), "extensions", "EXT_mesh_gpu_instancing"}))
            lineAndColumn(doc.text, *at, pos.line, pos.column);
        const Json& attributes = child(instancing, "attributes");
        // Each attribute's values (translation xyz, rotation xyzw, scale xyz); one count for all.
        std::optional<std::size_t> count;
        std::vector<double> values[3];
        const std::pair<const char*, int> kinds[] = {{"TRANSLATION", 3}, {"ROTATION", 4}, {"SCALE", 3}};
        bool ok = true;
        for (int k = 0; k < 3; ++k) {
            if (!child(attributes, kinds[k].first).is_number_integer()) continue;
            std::string why;
            const auto read = accessorValues(doc, integer(attributes, kinds[k].first, -1), kinds[k].second, buffers, why);
            if (!read) {
                out.error(pos, where + ": EXT_mesh_gpu_instancing " + kinds[k].first + " " + why);
                ok = false;
                continue;
            }
            const std::size_t n = read->size() / static_cast<std::size_t>(kinds[k].second);
            if (count && *count != n) {
                out.error(pos, where + ": EXT_mesh_gpu_instancing " + kinds[k].first + " has " + std::to_string(n) + " instances, the other attributes " +
                                   std::to_string(*count));
                ok = false;
            }
            count = n;
            values[k] = std::move(*read);
        }
        if (!ok || !count || *count == 0) continue;
        total += *count;
        if (total > kMaxInstances) {
            out.error(pos, where + ": EXT_mesh_gpu_instancing makes the model's instances " + std::to_string(total) + ", over the limit of " +
                               std::to_string(kMaxInstances));
            return;
        }
        // Each instance a child node (the instance transform applies in the node's space, under its own), drawing the
        // node's mesh; the node itself draws nothing (the spec: the mesh is drawn once per instance).
        const std::vector<int> meshes = std::move(model.nodes[n].meshes);
        model.nodes[n].meshes.clear();
        for (std::size_t i = 0; i < *count; ++i) {
            ModelNode instance;
            instance.name = model.nodes[n].name + " instance " + std::to_string(i);
            instance.parent = static_cast<int>(n);
            instance.meshes = meshes;
            instance.weights = model.nodes[n].weights;
            if (!values[0].empty()) instance.translation = glm::vec3(values[0][3 * i], values[0][3 * i + 1], values[0][3 * i + 2]);
            if (!values[1].empty()) {
                const glm::quat q(static_cast<float>(values[1][4 * i + 3]), static_cast<float>(values[1][4 * i]), static_cast<float>(values[1][4 * i + 1]),
                                  static_cast<float>(values[1][4 * i + 2]));
                instance.rotation = glm::dot(q, q) > 1e-12f ? glm::normalize(q) : glm::quat(1.0f, 0.0f, 0.0f, 0.0f);
            }
            if (!values[2].empty()) instance.scale = glm::vec3(values[2][3 * i], values[2][3 * i + 1], values[2][3 * i + 2]);
            if (!std::isfinite(glm::dot(instance.translation, instance.translation)) || !std::isfinite(glm::dot(instance.scale, instance.scale))) {
                out.error(pos, where + ": EXT_mesh_gpu_instancing instance " + std::to_string(i) + " has a transform that is not finite");
                return;
            }
            model.nodes.push_back(std::move(instance));
        }
    }
}

void readGltfVariants(const std::string& path, const GltfJson& doc, ModelData& model, Diagnostics& out) {
    const Json& names = child(child(child(doc.root, "extensions"), "KHR_materials_variants"), "variants");
    if (!names.is_array() || names.empty()) return;
    for (std::size_t v = 0; v < names.size(); ++v) {
        std::string name = text(names[v], "name");
        model.variants.push_back(name.empty() ? "variant " + std::to_string(v) : name);
    }
    std::vector<const Json*> primitives;
    for (const Json& mesh : child(doc.root, "meshes"))
        for (const Json& primitive : child(mesh, "primitives")) primitives.push_back(&primitive);
    if (primitives.size() != model.meshes.size()) {
        out.warning(gltfPosition(path, doc, "\"KHR_materials_variants\""),
                    "the importer made " + std::to_string(model.meshes.size()) + " meshes of the file's " + std::to_string(primitives.size()) +
                        " primitives, so KHR_materials_variants' mappings cannot be matched; every variant shows the default materials");
        model.meshVariants.assign(model.meshes.size(), std::vector<int>(model.variants.size(), -1));
        return;
    }
    const int materials = static_cast<int>(model.pbrMaterials.size());
    for (std::size_t k = 0; k < primitives.size(); ++k) {
        std::vector<int> chosen(model.variants.size(), -1);
        for (const Json& mapping : child(child(child(*primitives[k], "extensions"), "KHR_materials_variants"), "mappings")) {
            const int material = integer(mapping, "material", -1);
            if (material < 0 || material >= materials) {
                out.warning(gltfPosition(path, doc, "\"mappings\""), "a KHR_materials_variants mapping names material " + std::to_string(material) +
                                                                         ", which the file does not have; it is left out");
                continue;
            }
            for (const Json& v : child(mapping, "variants"))
                if (v.is_number_integer() && v.get<std::int64_t>() >= 0 && static_cast<std::size_t>(v.get<std::int64_t>()) < chosen.size())
                    chosen[static_cast<std::size_t>(v.get<std::int64_t>())] = material;
        }
        model.meshVariants.push_back(std::move(chosen));
    }
}

}  // namespace tessera::asset::detail
