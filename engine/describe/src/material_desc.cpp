#include "tessera/describe/material_desc.hpp"

#include "tessera/core/text.hpp"
#include "tessera/describe/effect_parser.hpp"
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
    if (!effect && !m.abstract) d.error(root.pos(), "material is missing the required key 'effect'");
    else if (auto path = readString(*effect, d)) {
        m.effect = *path;
        m.effectPos = effect->pos();
    }
    if (d.hasErrors()) return d;
    return m;
}

namespace {
// `axes: {QUALITY: high, SMOOTH: true}`: one value of each named axis of the effect.
void readAxisChoices(const Node& node, const EffectDesc& effect, MaterialDesc& m, Diagnostics& d) {
    if (!node.isMap()) {
        d.error(node.pos(), "axes must be a mapping of axis name to value");
        return;
    }
    std::vector<std::string> names;
    for (const AxisDesc& a : effect.axes) names.push_back(a.name);
    for (std::size_t i = 0; i < node.size(); ++i) {
        const Node& key = node.keys()[i];
        const Node& value = node.items()[i];
        const AxisDesc* axis = effect.axis(key.text());
        if (!axis) {
            std::string message = "effect '" + m.effect + "' has no axis '" + key.text() + "'";
            if (auto s = nearest(key.text(), names)) message += " (did you mean '" + *s + "'?)";
            d.add({Severity::Error, key.pos(), message, {effect.pos}, {}});
            continue;
        }
        std::string wanted = value.text();
        if (axis->type == AxisType::Bool) {
            const auto b = readBool(value, d);
            if (!b) continue;
            wanted = *b ? "true" : "false";
        }
        std::optional<std::size_t> index;
        for (std::size_t v = 0; v < axis->values.size() && value.isScalar(); ++v)
            if (axis->values[v] == wanted) index = v;
        if (!index) {
            d.add({Severity::Error, value.pos(), "axis '" + axis->name + "' has no value '" + value.text() + "' (expected: " + joinList(axis->values) + ")",
                   {axis->pos}, {}});
            continue;
        }
        m.switches.push_back({axis->name, axis->defineValue(*index), value.pos()});
    }
}
}  // namespace

Result<MaterialDesc> parseMaterial(const Node& root, const EffectDesc& effect) {
    auto header = parseMaterialHeader(root);
    if (!header) return header;
    Diagnostics d;
    MaterialDesc m = header.take();
    MapReader reader(root, d, "material", {"schema", "extends", "abstract", "effect", "description", "parameters", "axes"});
    (void)reader.optional("description");
    (void)reader.optional("abstract");
    (void)reader.optional("extends");
    if (const Node* axes = reader.optional("axes")) readAxisChoices(*axes, effect, m, d);
    std::vector<std::string> names;
    for (const ParameterDesc& p : effect.parameters) names.push_back(p.name);
    if (const Node* params = reader.optional("parameters")) {
        if (!params->isMap()) d.error(params->pos(), "parameters must be a mapping of name to value");
        for (std::size_t i = 0; params->isMap() && i < params->size(); ++i) {
            const Node& key = params->keys()[i];
            const Node& value = params->items()[i];
            const ParameterDesc* p = effect.parameter(key.text());
            if (!p) {
                std::string message = "effect '" + m.effect + "' has no parameter '" + key.text() + "'";
                if (auto s = nearest(key.text(), names)) message += " (did you mean '" + *s + "'?)";
                d.add({Severity::Error, key.pos(), message, {p ? p->pos : effect.pos}, {}});
                continue;
            }
            MaterialValue v{p->name, key.pos(), {}, {}};
            // A value overriding a base material's says which base it overrides.
            SourcePos valuePos = value.pos();
            if (valuePos.inheritedFrom.empty()) valuePos.inheritedFrom = key.pos().inheritedFrom;
            if (isTexture(p->type)) {
                if (auto t = readString(value, d)) v.texture = *t;
            } else if (auto values = readParameterValue(value, p->type, d, p->arraySize)) {
                v.values = *values;
                if (p->hasRange)
                    for (float f : v.values)
                        if (f < p->rangeMin || f > p->rangeMax) {
                            d.add({Severity::Error, valuePos,
                                   "value " + std::to_string(f) + " of '" + p->name + "' is outside its range [" + std::to_string(p->rangeMin) +
                                       ", " + std::to_string(p->rangeMax) + "]",
                                   {p->pos},
                                   {}});
                            break;
                        }
            }
            m.values.push_back(std::move(v));
        }
    }
    reader.finish();
    if (d.hasErrors()) return d;
    return m;
}

}  // namespace tessera::describe
