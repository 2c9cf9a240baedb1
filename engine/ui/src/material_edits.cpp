#include "tessera/ui/material_edits.hpp"

#include <algorithm>
#include <filesystem>

#include "tessera/core/text.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/describe/yaml_patch.hpp"
#include "tessera/editor/scene_save.hpp"
#include "tessera/render/hot_reload.hpp"
#include "tessera/render/render_scene.hpp"

namespace tessera::ui {

void MaterialEdits::record(const std::string& materialKey, const effect::Material& material, const std::vector<std::string>& names) {
    for (const std::string& name : names) mEdits[materialKey][name] = material.value(name);
}

std::vector<std::string> MaterialEdits::materials() const {
    std::vector<std::string> keys;
    for (const auto& [key, values] : mEdits) keys.push_back(key);
    for (const auto& [key, textures] : mTextures)
        if (!mEdits.count(key)) keys.push_back(key);
    return keys;
}

void MaterialEdits::reapply(effect::Library& library) {
    for (auto it = mTextures.begin(); it != mTextures.end();) {
        const auto found = library.materials().find(it->first);
        if (found == library.materials().end()) {
            ++it;
            continue;
        }
        for (auto t = it->second.begin(); t != it->second.end();) {
            Diagnostics ignored;
            t = found->second->setTexture(t->first, t->second, ignored) ? std::next(t) : it->second.erase(t);
        }
        it = it->second.empty() ? mTextures.erase(it) : std::next(it);
    }
    for (auto it = mEdits.begin(); it != mEdits.end();) {
        const auto found = library.materials().find(it->first);
        if (found == library.materials().end()) {
            ++it;  // not loaded now (a failed rebuild); it may come back
            continue;
        }
        auto& values = it->second;
        for (auto v = values.begin(); v != values.end();) {
            const bool kept = found->second->set(v->first, v->second);
            if (kept)
                for (effect::Material* copy : library.deformedCopies(it->first)) copy->set(v->first, v->second);  // remade from the file
            v = kept ? std::next(v) : values.erase(v);
        }
        it = values.empty() ? mEdits.erase(it) : std::next(it);
    }
}

std::size_t MaterialEdits::count(const std::string& materialKey) const {
    const auto it = mEdits.find(materialKey);
    const auto t = mTextures.find(materialKey);
    return (it == mEdits.end() ? 0 : it->second.size()) + (t == mTextures.end() ? 0 : t->second.size());
}

bool MaterialEdits::saveable(const std::string& materialKey) { return materialKey.find('#') == std::string::npos; }

std::vector<editor::ModelOverride> MaterialEdits::modelOverrides(const asset::ModelData& model, const std::string& object,
                                                                const effect::Library& library) const {
    std::vector<editor::ModelOverride> out;
    for (std::size_t index = 0; index < model.pbrMaterials.size(); ++index) {
        const std::string key = render::modelMaterialKey(model.path, object, index);
        const auto values = mEdits.find(key);
        const auto textures = mTextures.find(key);
        const auto material = library.materials().find(key);
        if ((values == mEdits.end() && textures == mTextures.end()) || material == library.materials().end()) continue;
        const std::string& name = model.pbrMaterials[index].name;
        const auto alike = std::count_if(model.pbrMaterials.begin(), model.pbrMaterials.end(), [&](const asset::ModelMaterial& m) { return m.name == name; });
        editor::ModelOverride o{alike == 1 ? name : "#" + std::to_string(index), {}};
        const describe::EffectDesc& desc = material->second->effect().desc();
        if (values != mEdits.end())
            for (const auto& [parameter, v] : values->second)
                if (const describe::ParameterDesc* p = desc.parameter(parameter)) o.values.emplace_back(parameter, describe::formatParameterValue(*p, v).text);
        if (textures != mTextures.end())
            for (const auto& [parameter, file] : textures->second) o.values.emplace_back(parameter, editor::yamlString(file));
        if (!o.values.empty()) out.push_back(std::move(o));
    }
    return out;
}

Diagnostics MaterialEdits::save(const std::string& key, effect::Library& library) {
    Diagnostics d;
    const auto found = mEdits.find(key);
    const auto textures = mTextures.find(key);
    const auto material = library.materials().find(key);
    if ((found == mEdits.end() && textures == mTextures.end()) || material == library.materials().end()) return d;
    static const std::map<std::string, std::vector<float>> kNoValues;
    static const std::map<std::string, std::string> kNoTextures;
    const auto& values = found == mEdits.end() ? kNoValues : found->second;
    const auto& files = textures == mTextures.end() ? kNoTextures : textures->second;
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
    for (const auto& [name, v] : values)
        if (const describe::ParameterDesc* p = desc.parameter(name)) yamlEdits.push_back({name, describe::formatParameterValue(*p, v)});
    for (const auto& [name, file] : files) yamlEdits.push_back({name, {editor::yamlString(file), {}}});
    auto patched = describe::patchYamlSection(*text, "parameters", yamlEdits, key);
    if (!patched) return patched.diagnostics();
    // Read back what is about to be written: it must parse and hold exactly the edited values.
    auto document = describe::parseDocument(key, *patched);
    if (!document) return document.diagnostics();
    const describe::Node* parameters = document->find("parameters");
    for (const auto& [name, v] : values) {
        const describe::ParameterDesc* p = desc.parameter(name);
        const describe::Node* node = parameters && p ? parameters->find(name) : nullptr;
        const auto read = node ? describe::readParameterValue(*node, p->type, d, p->arraySize) : std::nullopt;
        if (!read || *read != v) d.error({key}, "the saved text would not read back as the edited value of '" + name + "'; nothing was written");
    }
    for (const auto& [name, file] : files) {
        const describe::Node* node = parameters ? parameters->find(name) : nullptr;
        if (!node || !node->isScalar() || node->text() != file)
            d.error({key}, "the saved text would not read back as the texture of '" + name + "'; nothing was written");
    }
    if (d.hasErrors()) return d;
    if (!writeFileAtomically(file, *patched)) {
        d.error({key}, "cannot write the material file");
        return d;
    }
    forget(key);
    return d;
}

std::string shortMaterialName(const std::string& path) {
    std::string s = path;
    if (s.starts_with("data/materials/")) s = s.substr(15);
    if (s.ends_with(".material.yaml")) s.resize(s.size() - 14);
    return s;
}

std::string modelMaterialLabel(const std::string& file, const asset::ModelData* model, int index) {
    const std::string shown = std::filesystem::path(file).filename().string();
    if (index < 0) return shown + " : default material";
    const bool known = model && static_cast<std::size_t>(index) < model->materials.size();
    std::string label = shown + " : " + (known && !model->materials[static_cast<std::size_t>(index)].name.empty()
                                             ? model->materials[static_cast<std::size_t>(index)].name
                                             : "material " + std::to_string(index));
    label += " [materials " + std::to_string(index) + "]";
    if (!known) return label;
    std::vector<std::string> nodes;
    for (const asset::ModelNode& node : model->nodes)
        for (const int mesh : node.meshes)
            if (mesh >= 0 && static_cast<std::size_t>(mesh) < model->meshMaterial.size() && model->meshMaterial[static_cast<std::size_t>(mesh)] == index) {
                nodes.push_back(node.name.empty() ? "(unnamed node)" : node.name);
                break;
            }
    if (nodes.empty()) return label + " - no node";
    label += " - node" + std::string(nodes.size() > 1 ? "s " : " ");
    for (std::size_t i = 0; i < nodes.size() && i < 3; ++i) label += (i ? ", " : "") + nodes[i];
    if (nodes.size() > 3) label += " and " + std::to_string(nodes.size() - 3) + " more";
    return label;
}

std::string suggestVariantPath(const std::string& key, const std::function<bool(const std::string&)>& exists) {
    const std::string suffix = ".material.yaml";
    std::string stem = key.size() > suffix.size() && key.ends_with(suffix) ? key.substr(0, key.size() - suffix.size()) : key;
    // "_variant" or "_variant_N" already there: the same family, numbered on.
    if (const std::size_t at = stem.rfind("_variant"); at != std::string::npos) {
        const std::string tail = stem.substr(at + 8);
        const bool numbered = tail.size() > 1 && tail[0] == '_' && std::all_of(tail.begin() + 1, tail.end(), [](char c) { return c >= '0' && c <= '9'; });
        if (tail.empty() || numbered) stem.resize(at);
    }
    std::string path = stem + "_variant" + suffix;
    for (int n = 2; exists(path) && n < 10000; ++n) path = stem + "_variant_" + std::to_string(n) + suffix;
    return path;
}

Diagnostics saveMaterialAs(effect::Library& library, const std::string& key, const std::string& newPath, bool extend) {
    namespace fs = std::filesystem;
    Diagnostics d;
    const auto found = library.materials().find(key);
    if (found == library.materials().end()) {
        d.error({newPath}, "no material " + key);
        return d;
    }
    const effect::Material& m = *found->second;
    const std::string file = library.roots().resolve(newPath);
    if (!newPath.ends_with(".material.yaml")) d.error({newPath}, "a material file's name ends in .material.yaml");
    else if (!library.roots().contains(file)) d.error({newPath}, library.roots().outside(file));
    else if (pathExists(file)) d.error({newPath}, "the file exists already: choose another name (save as never writes over a file)");
    if (extend && !MaterialEdits::saveable(key)) d.error({newPath}, key + " is not a material file, so nothing can extend it: save a copy");
    if (d.hasErrors()) return d;
    const describe::EffectDesc& effect = m.effect().desc();
    // What the new file must give: against the original's values when it extends it, the effect's defaults otherwise.
    std::map<std::string, const describe::MaterialValue*> base;
    std::vector<describe::MaterialValue> defaults;
    // Every value the base resolves to (its own and the effect's defaults it leaves): issue #38 defect 4, a variant
    // of a file giving 2 values wrote all 14, so it stopped following later edits of its base.
    describe::MaterialDesc none;
    none.effect = m.desc().effect;
    defaults = describe::materialValues(extend ? m.desc() : none, effect);
    for (const describe::MaterialValue& v : defaults) base[v.name] = &v;
    std::string text = "schema: material/1\n";
    if (extend) text += "extends: " + editor::yamlString(fs::relative(library.roots().resolve(key), fs::path(file).parent_path()).generic_string()) + "\n";
    else text += "effect: " + editor::yamlString(m.desc().effect) + "\n";
    text += "description: " + editor::yamlString((extend ? "A variant of " : "A copy of ") + key + ", saved from the editor.") + "\n";
    if (!extend && !m.switches().empty()) {
        std::string axes;
        for (const describe::Define& sw : m.switches())
            for (const describe::AxisDesc& a : effect.axes)
                if (a.name == sw.name)
                    for (std::size_t i = 0; i < a.values.size(); ++i)
                        if (a.defineValue(i) == sw.value) axes += (axes.empty() ? "" : ", ") + a.name + ": " + a.values[i];
        if (!axes.empty()) text += "axes: {" + axes + "}\n";
    }
    std::string parameters;
    for (const describe::ParameterDesc& p : effect.parameters) {
        const auto b = base.find(p.name);
        if (describe::isTexture(p.type)) {
            const std::string& path = m.texturePath(p.name);
            if (b == base.end() || b->second->texture != path) parameters += "  " + p.name + ": " + editor::yamlString(path) + "\n";
        } else if (p.bind == describe::EngineBinding::None) {
            const std::vector<float>& now = m.value(p.name);
            if (b == base.end() || b->second->values != now) parameters += "  " + p.name + ": " + describe::formatParameterValue(p, now).text + "\n";
        }
    }
    text += parameters.empty() ? "parameters: {}\n" : "parameters:\n" + parameters;
    if (!writeFileAtomically(file, text)) {
        d.error({newPath}, "cannot write the material file");
        return d;
    }
    // Loaded back as the engine will load it: every value as the material draws now, or the file goes again.
    auto loaded = describe::loadMaterial(newPath, library.roots(), library.capabilities());
    if (!loaded) d.append(loaded.diagnostics());
    else
        for (const describe::MaterialValue& v : describe::materialValues(loaded->material, loaded->effect)) {
            const describe::ParameterDesc* p = effect.parameter(v.name);
            if (!p || p->bind != describe::EngineBinding::None) continue;
            const bool same = describe::isTexture(p->type) ? v.texture == m.texturePath(v.name) : v.values == m.value(v.name);
            if (!same) d.error({newPath}, "the saved file would not load as the material draws ('" + v.name + "'); nothing was kept");
        }
    if (d.hasErrors()) {
        std::error_code ec;
        fs::remove(file, ec);
    }
    return d;
}

Diagnostics assignTexture(render::HotReloader& reloader, const std::string& key, const std::string& parameter, const std::string& file,
                          MaterialEdits& edits, editor::EditHistory& history) {
    Diagnostics d;
    if (!reloader.library()) {
        d.error({file}, "no scene is loaded");
        return d;
    }
    effect::Library& library = *reloader.library();
    const auto it = library.materials().find(key);
    if (it == library.materials().end()) {
        d.error({file}, "no material " + key);
        return d;
    }
    if (!library.roots().contains(file)) {
        d.error({file}, library.roots().outside(file));
        return d;
    }
    const std::string named = library.roots().display(library.roots().resolve(file));  // as the material file will name it
    const std::string before = it->second->texturePath(parameter);
    if (!it->second->setTexture(parameter, named, d)) return d;
    edits.recordTexture(key, parameter, named);
    // A reload may have made a new library since: look the material up in the one there is when it runs.
    auto set = [r = &reloader, &edits, key, parameter](const std::string& path) {
        effect::Library* now = r->library();
        if (!now) return;
        const auto m = now->materials().find(key);
        Diagnostics ignored;
        if (m != now->materials().end() && m->second->setTexture(parameter, path, ignored)) edits.recordTexture(key, parameter, path);
    };
    history.change<std::string>(parameter + " of " + key + " = " + named, {}, before, named, set, key);
    return d;
}

}  // namespace tessera::ui
