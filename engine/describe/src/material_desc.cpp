#include "tessera/describe/material_desc.hpp"

#include "tessera/core/text.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/document_resolve.hpp"
#include "tessera/describe/schema_reader.hpp"

namespace tessera::describe {

Result<MaterialDesc> parseMaterialHeader(const Node& root) {
    Diagnostics d;
    MaterialDesc m;
    m.path = root.pos().file;
    m.pos = root.pos();
    if (!root.isMap()) {
        d.error(root.pos(), "material must be a mapping of keys to values");
        return d;
    }
    readSchemaVersion(root.find("schema"), root, "material", kMaterialSchemaVersion, d);
    if (const Node* n = root.find("abstract"))
        if (auto b = readBool(*n, d)) m.abstract = *b;
    if (const Node* n = root.find("extends"))
        d.error(n->pos(), "'extends' is resolved when the file is loaded (loadResolvedDocument), not by the material parser");
    const Node* effect = root.find("effect");
    if (!effect) {
        if (!m.abstract) d.error(root.pos(), "material is missing the required key 'effect'");
    } else if (auto path = readString(*effect, d)) {  // an abstract base may leave its effect to the files extending it
        m.effect = *path;
        m.effectPos = effect->pos();
    }
    if (d.hasErrors()) return d;
    return m;
}

std::vector<AxisChoice> readAxisChoices(const Node& node, Diagnostics& d) {
    std::vector<AxisChoice> out;
    if (!node.isMap()) {
        d.error(node.pos(), "axes must be a mapping of axis name to value");
        return out;
    }
    for (std::size_t i = 0; i < node.size(); ++i) {
        const Node& value = node.items()[i];
        if (!value.isScalar()) {
            d.error(value.pos(), "an axis value must be a single word or boolean");
            continue;
        }
        out.push_back({node.keys()[i].text(), node.keys()[i].pos(), value.text(), value.pos()});
    }
    return out;
}

void resolveAxisChoices(const std::vector<AxisChoice>& choices, const EffectDesc& effect, const std::string& effectPath,
                        std::vector<Define>& switches, Diagnostics& d) {
    std::vector<std::string> names;
    for (const AxisDesc& a : effect.axes) names.push_back(a.name);
    for (const AxisChoice& choice : choices) {
        const AxisDesc* axis = effect.axis(choice.name);
        if (!axis) {
            std::string message = "effect '" + effectPath + "' has no axis '" + choice.name + "'";
            if (auto s = nearest(choice.name, names)) message += " (did you mean '" + *s + "'?)";
            d.add({Severity::Error, choice.namePos, message, {effect.pos}, {}});
            continue;
        }
        std::string wanted = choice.value;
        if (axis->type == AxisType::Bool) {
            if (wanted == "yes" || wanted == "on" || wanted == "True" || wanted == "TRUE") wanted = "true";
            if (wanted == "no" || wanted == "off" || wanted == "False" || wanted == "FALSE") wanted = "false";
        }
        std::optional<std::size_t> index;
        for (std::size_t v = 0; v < axis->values.size(); ++v)
            if (axis->values[v] == wanted) index = v;
        if (!index) {
            d.add({Severity::Error, choice.valuePos, "axis '" + axis->name + "' has no value '" + choice.value + "' (expected: " + joinList(axis->values) + ")",
                   {axis->pos}, {}});
            continue;
        }
        switches.push_back({axis->name, axis->defineValue(*index), choice.valuePos});
    }
}


std::vector<MaterialValue> readMaterialValues(const Node& params, const EffectDesc& effect, const std::string& effectPath, Diagnostics& d) {
    std::vector<MaterialValue> out;
    std::vector<std::string> names;
    for (const ParameterDesc& p : effect.parameters) names.push_back(p.name);
    if (!params.isMap()) {
        d.error(params.pos(), "parameters must be a mapping of name to value");
        return out;
    }
    for (std::size_t i = 0; i < params.size(); ++i) {
        const Node& key = params.keys()[i];
        const Node& value = params.items()[i];
        const ParameterDesc* p = effect.parameter(key.text());
        if (!p) {
            std::string message = "effect '" + effectPath + "' has no parameter '" + key.text() + "'";
            if (auto s = nearest(key.text(), names)) message += " (did you mean '" + *s + "'?)";
            d.add({Severity::Error, key.pos(), message, {effect.pos}, {}});
            continue;
        }
        MaterialValue v{p->name, key.pos(), {}, {}};
        // A value overriding a base material's says which base it overrides.
        SourcePos valuePos = value.pos();
        if (valuePos.inheritedFrom.empty()) valuePos.inheritedFrom = key.pos().inheritedFrom;
        if (isTexture(p->type)) {
            auto t = readString(value, d);
            if (!t) continue;  // the error is said; checking its absence would say it twice
            v.texture = *t;
        } else {
            auto values = readParameterValue(value, p->type, d, p->arraySize);
            if (!values) continue;
            v.values = *values;
        }
        v.valuePos = valuePos;
        out.push_back(std::move(v));
    }
    return out;
}

Result<MaterialDesc> parseMaterial(const Node& root, const EffectDesc& effect) {
    auto header = parseMaterialHeader(root);
    if (!header) return header;
    Diagnostics d;
    MaterialDesc m = header.take();
    MapReader reader(root, d, "material", {"schema", "extends", "abstract", "effect", "description", "parameters", "axes", "state"});
    (void)reader.optional("description");
    (void)reader.optional("abstract");
    (void)reader.optional("extends");
    if (const Node* axes = reader.optional("axes")) resolveAxisChoices(readAxisChoices(*axes, d), effect, m.effect, m.switches, d);
    if (const Node* state = reader.optional("state")) m.state = readRenderState(*state, d);
    if (const Node* params = reader.optional("parameters")) m.values = readMaterialValues(*params, effect, m.effect, d);
    reader.finish();
    if (d.hasErrors()) return d;
    return m;
}

std::vector<MaterialValue> materialValues(const MaterialDesc& material, const EffectDesc& effect) {
    std::vector<MaterialValue> out;
    for (const ParameterDesc& p : effect.parameters) {
        MaterialValue v{p.name, p.pos, p.defaultValue, p.texture, p.defaultPos};
        for (const MaterialValue& given : material.values)
            if (given.name == p.name) v = given;  // the last one given wins
        out.push_back(std::move(v));
    }
    return out;
}

void validateMaterialValues(const std::vector<MaterialValue>& values, const EffectDesc& effect, const std::string& effectPath,
                            Diagnostics& d) {
    std::vector<std::string> names;
    for (const ParameterDesc& p : effect.parameters) names.push_back(p.name);
    for (const MaterialValue& v : values) {
        const ParameterDesc* p = effect.parameter(v.name);
        if (!p) {
            std::string message = "effect '" + effectPath + "' has no parameter '" + v.name + "'";
            if (auto s = nearest(v.name, names)) message += " (did you mean '" + *s + "'?)";
            d.add({Severity::Error, v.pos, message, {effect.pos}, {}});
            continue;
        }
        if (isTexture(p->type)) continue;
        const std::size_t expected = paramComponents(p->type) * static_cast<std::size_t>(std::max(1, p->arraySize));
        if (v.values.size() != expected) {
            d.error(v.pos, "parameter '" + v.name + "' takes " + std::to_string(expected) + " number(s)");
            continue;
        }
        const SourcePos at = v.valuePos.known() ? v.valuePos : v.pos;
        if (const auto i = firstOutOfRange(*p, v.values)) {
            const auto [lo, hi] = p->rangeOf(*i);
            d.add({Severity::Error, at,
                   "value " + std::to_string(v.values[*i]) + " of '" + p->name + "'" + rangePlace(*p, *i) + " is outside its range [" + std::to_string(lo) +
                       ", " + std::to_string(hi) + "]",
                   {p->pos},
                   {}});
        }
        // A switch mapped to an axis selects one of the axis's permutations: its value must be one of them.
        if (const AxisDesc* axis = p->define.empty() || v.values.empty() ? nullptr : effect.axis(p->define)) {
            const std::string value = std::to_string(static_cast<int>(v.values[0]));
            bool inDomain = false;
            for (std::size_t i = 0; i < axis->values.size(); ++i) inDomain = inDomain || axis->defineValue(i) == value;
            if (!inDomain)
                d.add({Severity::Error, at, "value " + value + " of '" + p->name + "' is not a value of axis '" + axis->name + "'", {axis->pos}, {}});
        }
    }
}

void validateMaterial(const MaterialDesc& material, const EffectDesc& effect, const Capabilities& capabilities, Diagnostics& d) {
    validateMaterialValues(material.values, effect, material.effect, d);
    // Every variant this material draws with: the effect's passes on this device, resolved without compiling.
    for (PassKind pass : variantsOf(effect)) {
        if (pass == PassKind::ShadowCubeInstanced && !capabilities.viewportLayerArray) continue;
        auto variant = resolveVariant(effect, pass);
        if (!variant) {
            d.append(variant.diagnostics());
            d.add({Severity::Note, material.effectPos, "while checking the passes of material '" + material.path + "'", {}, {}});
        }
    }
}

Result<MaterialDesc> readMaterial(const Node& root, const EffectDesc& effect, const Capabilities& capabilities) {
    auto material = parseMaterial(root, effect);
    if (!material) return material;
    Diagnostics d = material.diagnostics();
    validateMaterial(*material, effect, capabilities, d);
    if (d.hasErrors()) return d;
    return Result<MaterialDesc>(material.take(), std::move(d));
}

Result<MaterialDesc> loadMaterial(const std::string& path, const asset::AssetRoots& roots, const Capabilities& capabilities,
                                  const EffectSource& effectFor) {
    auto document = loadResolvedDocument(roots.resolve(path), path, "material", roots);
    if (!document) return std::move(document.diagnostics());
    Diagnostics d = document.diagnostics();
    auto header = parseMaterialHeader(document->root);
    d.append(header.diagnostics());
    if (!header) return d;
    if (header->effect.empty()) {  // an abstract base leaving the effect to its children
        MaterialDesc base = header.take();
        base.files = document->files;
        return Result<MaterialDesc>(std::move(base), std::move(d));
    }
    auto effect = effectFor(header->effect);
    d.append(effect.diagnostics());
    if (!effect) {
        d.add({Severity::Note, header->effectPos, "while loading the effect of material '" + path + "'", {}, {}});
        return d;
    }
    auto material = readMaterial(document->root, **effect, capabilities);
    d.append(material.diagnostics());
    if (!material) return d;
    material->files = document->files;
    return Result<MaterialDesc>(material.take(), std::move(d));
}

Result<LoadedMaterial> loadMaterial(const std::string& path, const asset::AssetRoots& roots, const Capabilities& capabilities) {
    LoadedMaterial out;
    auto material = loadMaterial(path, roots, capabilities, [&](const std::string& effectPath) -> Result<const EffectDesc*> {
        auto effect = loadEffect(effectPath, roots, capabilities);
        if (!effect) return std::move(effect.diagnostics());
        Diagnostics warnings = effect.diagnostics();
        out.effect = effect.take();
        return Result<const EffectDesc*>(&out.effect, std::move(warnings));
    });
    if (!material) return std::move(material.diagnostics());
    Diagnostics d = material.diagnostics();
    out.material = material.take();
    return Result<LoadedMaterial>(std::move(out), std::move(d));
}

}  // namespace tessera::describe
