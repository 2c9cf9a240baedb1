#include "validation.hpp"

#include <filesystem>

#include "tessera/core/text.hpp"
#include "tessera/effect/document_resolve.hpp"
#include "tessera/effect/effect_parser.hpp"
#include "tessera/effect/json_schema.hpp"
#include "tessera/effect/material.hpp"
#include "tessera/effect/schema_reader.hpp"
#include "tessera/render/pipeline_desc.hpp"
#include "tessera/scene/scene_desc.hpp"

namespace tessera::tools {

namespace fs = std::filesystem;

FileKind kindOf(const std::string& path) {
    for (const char* ext : {".yaml", ".yml", ".json"}) {
        if (endsWith(path, std::string(".effect") + ext)) return FileKind::Effect;
        if (endsWith(path, std::string(".material") + ext)) return FileKind::Material;
        if (endsWith(path, std::string(".pipeline") + ext)) return FileKind::Pipeline;
        if (endsWith(path, std::string(".scene") + ext)) return FileKind::Scene;
    }
    return FileKind::Unknown;
}

const char* kindName(FileKind kind) {
    switch (kind) {
        case FileKind::Effect: return "effect";
        case FileKind::Material: return "material";
        case FileKind::Pipeline: return "pipeline";
        case FileKind::Scene: return "scene";
        case FileKind::Unknown: return "unknown";
    }
    return "unknown";
}

int currentSchemaVersion(FileKind kind) {
    switch (kind) {
        case FileKind::Effect: return effect::kEffectSchemaVersion;
        case FileKind::Material: return effect::kMaterialSchemaVersion;
        case FileKind::Pipeline: return render::kPipelineSchemaVersion;
        case FileKind::Scene: return scene::kSceneSchemaVersion;
        case FileKind::Unknown: return 0;
    }
    return 0;
}

Diagnostics checkAgainstSchema(const std::string& path, const asset::AssetRoots& roots) {
    Diagnostics d;
    const FileKind kind = kindOf(path);
    auto document = effect::loadDocument(roots.resolve(path), path);
    if (!document) return document.diagnostics();
    const effect::Node* version = document->isMap() ? document->find("schema") : nullptr;
    // Without a readable version the current schema applies: it reports the missing or wrong `schema:`.
    std::string schemaPath = version && version->isScalar() && startsWith(version->text(), std::string(kindName(kind)) + "/")
                                 ? effect::schemaFileFor(roots.resolve("schemas"), version->text(), currentSchemaVersion(kind))
                                 : std::string();
    if (schemaPath.empty() || !fs::exists(schemaPath))
        schemaPath = roots.resolve(std::string("schemas/") + kindName(kind) + ".schema.json");
    auto schema = effect::JsonSchema::load(schemaPath, roots.display(schemaPath));
    if (!schema) return schema.diagnostics();
    schema->validate(*document, d);
    return d;
}

namespace {
Diagnostics materialWithLoader(const std::string& path, const asset::AssetRoots& roots) {
    auto document = effect::loadResolvedDocument(roots.resolve(path), path, "material", roots);
    if (!document) return document.diagnostics();
    Diagnostics d = document.diagnostics();
    auto header = effect::parseMaterialHeader(document->root);
    d.append(header.diagnostics());
    if (!header || header->effect.empty()) return d;
    auto fx = effect::loadEffect(header->effect, roots);
    if (!fx) {
        d.append(fx.diagnostics());
        return d;
    }
    d.append(effect::parseMaterial(document->root, *fx).diagnostics());
    return d;
}
}  // namespace

Diagnostics checkWithLoader(const std::string& path, const asset::AssetRoots& roots) {
    switch (kindOf(path)) {
        case FileKind::Effect: return effect::loadEffect(path, roots).diagnostics();
        case FileKind::Material: return materialWithLoader(path, roots);
        case FileKind::Pipeline: return render::loadPipeline(path, roots).diagnostics();
        case FileKind::Scene: return scene::loadScene(path, roots).diagnostics();
        case FileKind::Unknown: break;
    }
    Diagnostics d;
    d.error({path}, "not a descriptor (expected *.effect|material|pipeline|scene.yaml or .json)");
    return d;
}

bool isAbstract(const std::string& path, const asset::AssetRoots& roots) {
    const FileKind kind = kindOf(path);
    if (kind != FileKind::Effect && kind != FileKind::Material) return false;
    auto document = effect::loadResolvedDocument(roots.resolve(path), path, kindName(kind), roots);
    if (!document || !document->root.isMap()) return false;
    const effect::Node* flag = document->root.find("abstract");
    Diagnostics ignored;
    return flag && effect::readBool(*flag, ignored).value_or(false);
}

Diagnostics combineDiagnostics(const Diagnostics& schema, const Diagnostics& loader) {
    Diagnostics out = loader;
    for (const Diagnostic& s : schema.items()) {
        bool reported = false;
        for (const Diagnostic& l : loader.items())
            reported = reported || (l.pos.file == s.pos.file && l.pos.line == s.pos.line && l.pos.column == s.pos.column);
        if (reported) continue;
        Diagnostic copy = s;
        copy.message = "schema: " + copy.message;
        out.add(copy);
    }
    return out;
}

nlohmann::json toJson(const Diagnostic& d) {
    auto position = [](const SourcePos& p) { return nlohmann::json{{"file", p.file}, {"line", p.line}, {"column", p.column}}; };
    nlohmann::json related = nlohmann::json::array(), inherited = nlohmann::json::array();
    for (const SourcePos& r : d.related) related.push_back(position(r));
    for (const SourcePos& r : d.pos.inheritedFrom) inherited.push_back(position(r));
    return {{"file", d.pos.file},
            {"line", d.pos.line},
            {"column", d.pos.column},
            {"severity", severityName(d.severity)},
            {"message", d.message},
            {"related", related},
            {"inherited_from", inherited}};
}

}  // namespace tessera::tools
