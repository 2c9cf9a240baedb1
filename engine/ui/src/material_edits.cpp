#include "tessera/ui/material_edits.hpp"

#include "tessera/core/text.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/yaml_patch.hpp"

namespace tessera::ui {

void MaterialEdits::record(const std::string& materialKey, const effect::Material& material, const std::vector<std::string>& names) {
    for (const std::string& name : names) mEdits[materialKey][name] = material.value(name);
}

void MaterialEdits::reapply(effect::Library& library) {
    for (auto it = mEdits.begin(); it != mEdits.end();) {
        const auto found = library.materials().find(it->first);
        if (found == library.materials().end()) {
            ++it;  // not loaded now (a failed rebuild); it may come back
            continue;
        }
        auto& values = it->second;
        for (auto v = values.begin(); v != values.end();)
            v = found->second->set(v->first, v->second) ? std::next(v) : values.erase(v);
        it = values.empty() ? mEdits.erase(it) : std::next(it);
    }
}

std::size_t MaterialEdits::count(const std::string& materialKey) const {
    const auto it = mEdits.find(materialKey);
    return it == mEdits.end() ? 0 : it->second.size();
}

bool MaterialEdits::saveable(const std::string& materialKey) { return materialKey.find('#') == std::string::npos; }

Diagnostics MaterialEdits::save(const std::string& key, effect::Library& library) {
    Diagnostics d;
    const auto edits = mEdits.find(key);
    const auto material = library.materials().find(key);
    if (edits == mEdits.end() || material == library.materials().end()) return d;
    if (!saveable(key)) {
        d.error({key}, "only material files can be saved; this material belongs to a pipeline pass or a model");
        return d;
    }
    const std::string file = library.roots().resolve(key);
    const auto text = readTextFile(file);
    if (!text) {
        d.error({key}, "cannot read the material file to save into it");
        return d;
    }
    const describe::EffectDesc& desc = material->second->effect().desc();
    std::vector<describe::YamlEdit> yamlEdits;
    for (const auto& [name, values] : edits->second)
        if (const describe::ParameterDesc* p = desc.parameter(name)) yamlEdits.push_back({name, describe::formatParameterValue(*p, values)});
    auto patched = describe::patchYamlSection(*text, "parameters", yamlEdits, key);
    if (!patched) return patched.diagnostics();
    // Read back what is about to be written: it must parse and hold exactly the edited values.
    auto document = describe::parseDocument(key, *patched);
    if (!document) return document.diagnostics();
    const describe::Node* parameters = document->find("parameters");
    for (const auto& [name, values] : edits->second) {
        const describe::ParameterDesc* p = desc.parameter(name);
        const describe::Node* node = parameters && p ? parameters->find(name) : nullptr;
        const auto read = node ? describe::readParameterValue(*node, p->type, d, p->arraySize) : std::nullopt;
        if (!read || *read != values) d.error({key}, "the saved text would not read back as the edited value of '" + name + "'; nothing was written");
    }
    if (d.hasErrors()) return d;
    if (!writeFileAtomically(file, *patched)) {
        d.error({key}, "cannot write the material file");
        return d;
    }
    mEdits.erase(edits);
    return d;
}

}  // namespace tessera::ui
