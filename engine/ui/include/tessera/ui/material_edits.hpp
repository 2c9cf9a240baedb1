#pragma once
// What the artist changed in the inspectors and has not saved. Kept by material key and parameter name, so
// the edits survive rebuilds that re-read materials from their files (a whole-scene reload) and can be
// written back on an explicit save: only the value text of the edited keys changes in the file, comments
// and every other line stay as they were.
#include <map>
#include <string>
#include <vector>

#include "tessera/effect/library.hpp"

namespace tessera::ui {

class MaterialEdits {
public:
    // Remembers the current values of `names` on the material the library holds under `materialKey` (call
    // after the inspector changed them). The key, not Material::path(): a model's material shares its path.
    void record(const std::string& materialKey, const effect::Material& material, const std::vector<std::string>& names);
    // Sets every remembered value again, on whatever materials the library holds under those keys now.
    // Values that no longer fit (the parameter was removed or changed type) are dropped.
    void reapply(effect::Library& library);
    [[nodiscard]] std::size_t count(const std::string& materialKey) const;
    [[nodiscard]] bool empty() const { return mEdits.empty(); }
    // Keys of the materials with unsaved edits.
    [[nodiscard]] std::vector<std::string> materials() const {
        std::vector<std::string> keys;
        for (const auto& [key, values] : mEdits) keys.push_back(key);
        return keys;
    }
    void forget(const std::string& materialKey) { mEdits.erase(materialKey); }
    // Only materials loaded from a material file can be saved (pipeline passes and model-derived ones have none).
    [[nodiscard]] static bool saveable(const std::string& materialKey);
    // Writes the edits into the material's file (atomically) and forgets them. Nothing is written unless the
    // patched text parses and reads back exactly the edited values.
    [[nodiscard]] Diagnostics save(const std::string& materialKey, effect::Library& library);

private:
    std::map<std::string, std::map<std::string, std::vector<float>>> mEdits;
};

}  // namespace tessera::ui
