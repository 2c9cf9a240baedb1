#pragma once
// A material file as data: which effect, parameter values and axis choices. Typed by the effect's description,
// so a material is parsed and validated without compiling anything.
#include <string>
#include <vector>

#include "tessera/describe/document.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::describe {

inline constexpr int kMaterialSchemaVersion = 1;

struct MaterialValue {
    std::string name;
    SourcePos pos;
    std::vector<float> values;  // numbers
    std::string texture;        // textures
};

struct MaterialDesc {
    std::string path;
    SourcePos pos;
    std::string effect;
    SourcePos effectPos;
    std::vector<MaterialValue> values;
    std::vector<Define> switches;  // engine-chosen compile-time switches (e.g. a compute pass's output format)
    bool abstract = false;          // a base for `extends:` only
    std::vector<std::string> files; // the material and its `extends` bases, resolved (set by the library)
};

// `root` is the merged document (loadResolvedDocument): `extends` is resolved before parsing.
[[nodiscard]] Result<MaterialDesc> parseMaterialHeader(const Node& root);
// Values are typed by the effect's declarations; unknown names get the nearest declared one. `axes` picks a
// value of each of the effect's permutation axes (the rest keep their defaults) into `switches`.
[[nodiscard]] Result<MaterialDesc> parseMaterial(const Node& root, const EffectDesc& effect);

}  // namespace tessera::describe
