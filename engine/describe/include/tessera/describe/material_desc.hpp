#pragma once
// A material file as data: which effect, parameter values and axis choices. Typed by the effect's description,
// so a material is parsed and validated without compiling anything.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/describe/capabilities.hpp"
#include "tessera/describe/document.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::describe {

inline constexpr int kMaterialSchemaVersion = 1;

struct MaterialValue {
    std::string name;
    SourcePos pos;
    std::vector<float> values;  // numbers
    std::string texture;        // textures
    SourcePos valuePos;         // the value itself (pos is its key); unknown for values the engine made
    std::optional<SamplerDesc> sampler;  // textures: replaces the effect's sampler (a glTF texture's own)
};

// One `axes:` entry as written (a material's, or a pipeline pass's), before it is checked against an effect.
struct AxisChoice {
    std::string name;
    SourcePos namePos;
    std::string value;  // the scalar's text (booleans also as yes/no/on/off)
    SourcePos valuePos;
};

// `axes: {QUALITY: high, SMOOTH: true}` as written; errors for a non-mapping.
[[nodiscard]] std::vector<AxisChoice> readAxisChoices(const Node& node, Diagnostics& d);
// Each choice against the effect's axes, into the defines it selects; unknown axes and values are errors
// (with the nearest name and the expected values). `effectPath` names the effect in messages.
void resolveAxisChoices(const std::vector<AxisChoice>& choices, const EffectDesc& effect, const std::string& effectPath,
                        std::vector<Define>& switches, Diagnostics& d);

struct MaterialDesc {
    std::string path;
    SourcePos pos;
    std::string effect;
    SourcePos effectPos;
    std::vector<MaterialValue> values;
    std::vector<Define> switches;  // the axis values it picks (`axes:`)
    // `state:` written over its effect's in every pass it draws (depth passes take only `cull`): glTF's
    // doubleSided is `cull: none`, alphaMode blend `blend: alpha, depth_write: false`.
    std::optional<RenderStateOverride> state;
    std::string outputImageFormat;  // a pipeline pass's compute form: the GLSL format of its target ("rgba16f")
    bool abstract = false;          // a base for `extends:` only
    std::vector<std::string> files; // the material and its `extends` bases, resolved (set by the library)
};

// `root` is the merged document (loadResolvedDocument): `extends` is resolved before parsing.
[[nodiscard]] Result<MaterialDesc> parseMaterialHeader(const Node& root);
// Values are typed by the effect's declarations; unknown names get the nearest declared one. `axes` picks a
// value of each of the effect's permutation axes (the rest keep their defaults) into `switches`.
[[nodiscard]] Result<MaterialDesc> parseMaterial(const Node& root, const EffectDesc& effect);
// A `parameters:` mapping typed by the effect's declarations (bool, int, float/vecN, arrays, texture paths), as a
// material file's and a scene's model retune (`materials: {Body: {...}}`) are; unknown names get the nearest.
[[nodiscard]] std::vector<MaterialValue> readMaterialValues(const Node& params, const EffectDesc& effect, const std::string& effectPath,
                                                           Diagnostics& d);

// The defaults: one value per parameter of the effect, in its declaration order - the material's where it
// gives one, the effect's default otherwise (pos then points at the declaration).
[[nodiscard]] std::vector<MaterialValue> materialValues(const MaterialDesc& material, const EffectDesc& effect);

// Pure: values against the effect's declarations (names, component counts, ranges, switch values within
// their axis), and every pass variant the material draws with resolved for the device. `owner` names what
// holds the values in messages ("effect 'x'" for a pipeline pass).
void validateMaterialValues(const std::vector<MaterialValue>& values, const EffectDesc& effect, const std::string& effectPath,
                            Diagnostics& d);
void validateMaterial(const MaterialDesc& material, const EffectDesc& effect, const Capabilities& capabilities, Diagnostics& d);
// parseMaterial then validateMaterial, on a document.
[[nodiscard]] Result<MaterialDesc> readMaterial(const Node& root, const EffectDesc& effect, const Capabilities& capabilities = {});

// The chain on a file: the document with `extends` resolved, the header, the effect's description
// (loadEffect), the values typed by it, validation. An abstract base without an effect stops after the
// header. Nothing is compiled.
struct LoadedMaterial {
    MaterialDesc material;
    EffectDesc effect;  // empty path for an abstract base that names none
};
[[nodiscard]] Result<LoadedMaterial> loadMaterial(const std::string& path, const asset::AssetRoots& roots, const Capabilities& capabilities);
// The same chain with the effect's description from the caller: `effectFor(path)` gives the description of the
// effect the material names (an effect library that has parsed and compiled it already), so the effect file is
// parsed once however many materials use it. Diagnostics it returns are the material's.
using EffectSource = std::function<Result<const EffectDesc*>(const std::string& effectPath)>;
[[nodiscard]] Result<MaterialDesc> loadMaterial(const std::string& path, const asset::AssetRoots& roots, const Capabilities& capabilities,
                                                const EffectSource& effectFor);

}  // namespace tessera::describe
