#pragma once
// What the artist changed in the inspectors and has not saved. Kept by material key and parameter name, so
// the edits survive rebuilds that re-read materials from their files (a whole-scene reload) and can be
// written back on an explicit save: only the value text of the edited keys changes in the file, comments
// and every other line stay as they were.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "tessera/asset/model_data.hpp"
#include "tessera/editor/edit_history.hpp"
#include "tessera/editor/scene_save.hpp"
#include "tessera/effect/library.hpp"

namespace tessera::render {
class HotReloader;
}

namespace tessera::ui {

class MaterialEdits {
public:
    // Remembers the current values of `names` on the material the library holds under `materialKey` (call
    // after the inspector changed them). The key, not Material::path(): a model's material shares its path.
    void record(const std::string& materialKey, const effect::Material& material, const std::vector<std::string>& names);
    // A texture parameter set to another file (a path relative to the project root).
    void recordTexture(const std::string& materialKey, const std::string& name, const std::string& path) { mTextures[materialKey][name] = path; }
    // Sets every remembered value again, on whatever materials the library holds under those keys now.
    // Values that no longer fit (the parameter was removed or changed type) are dropped.
    void reapply(effect::Library& library);
    [[nodiscard]] std::size_t count(const std::string& materialKey) const;
    [[nodiscard]] bool empty() const { return mEdits.empty() && mTextures.empty(); }
    // Keys of the materials with unsaved edits.
    [[nodiscard]] std::vector<std::string> materials() const;
    void forget(const std::string& materialKey) {
        mEdits.erase(materialKey);
        mTextures.erase(materialKey);
    }
    // Only materials loaded from a material file can be saved (pipeline passes and model-derived ones have none).
    [[nodiscard]] static bool saveable(const std::string& materialKey);
    // The edits of the materials of `model` placed as scene object `object` (keys render::modelMaterialKey) as
    // a scene's `model: {materials:}` overrides: the file's name for each, or "#INDEX" where it names several alike; each
    // value as the material files write it. `library` holds the materials (for their parameters' types).
    [[nodiscard]] std::vector<editor::ModelOverride> modelOverrides(const asset::ModelData& model, const std::string& object,
                                                                    const effect::Library& library) const;
    // Writes the edits into the material's file (atomically) and forgets them. Nothing is written unless the
    // patched text parses and reads back exactly the edited values.
    [[nodiscard]] Diagnostics save(const std::string& materialKey, effect::Library& library);

private:
    std::map<std::string, std::map<std::string, std::vector<float>>> mEdits;
    std::map<std::string, std::map<std::string, std::string>> mTextures;  // texture parameter -> file
};

// A material file as lists show it where room is short: "pbr/brick" for data/materials/pbr/brick.material.yaml
// (other paths as they are).
[[nodiscard]] std::string shortMaterialName(const std::string& path);
// A model material's name in the material list ("2CylinderEngine.glb : Material_20 [materials 3] - nodes a, b"): the
// file's name for it, its index, and the nodes drawn with it (up to three, then how many more), so materials a file
// names alike can be told apart (issue #38 defect 9). `model` is the imported file, `index` the glTF material.
[[nodiscard]] std::string modelMaterialLabel(const std::string& file, const asset::ModelData* model, int index);

// The name "Save as" starts from for material file `key`: "<name>_variant.material.yaml" beside it, or _variant_2,
// _3, ... where that exists; a key that is itself a variant ("red_plastic_variant") is numbered, not suffixed
// again ("red_plastic_variant_variant" was issue #38 defect 10).
[[nodiscard]] std::string suggestVariantPath(const std::string& key, const std::function<bool(const std::string&)>& exists);

// "Save as": the material the library holds under `materialKey`, as it draws now (unsaved edits included),
// into a new material file `newPath` (relative to the project root, ending in .material.yaml; never over an
// existing file). `extend`: the new file `extends:` the original (a material file) and holds only the values
// that differ from it; otherwise it is a whole copy (the effect, its axes and every value that is not the
// effect's default). The written file is loaded back and compared with the live values before it is kept.
[[nodiscard]] Diagnostics saveMaterialAs(effect::Library& library, const std::string& materialKey, const std::string& newPath, bool extend);

// A texture file for a material's texture slot (a file dropped on it): the file, inside the asset roots, set
// on the material the reloader's library holds under `materialKey`, remembered as an unsaved edit and recorded
// as an undo step of `history` (document: the key; undo finds the material in whatever library the reloader
// has then). A file that does not load changes nothing and says why.
[[nodiscard]] Diagnostics assignTexture(render::HotReloader& reloader, const std::string& materialKey, const std::string& parameter, const std::string& file,
                                        MaterialEdits& edits, editor::EditHistory& history);

}  // namespace tessera::ui
