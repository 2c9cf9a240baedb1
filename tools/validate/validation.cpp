#include "validation.hpp"

#include <filesystem>

#include "tessera/asset/model_import.hpp"
#include "tessera/core/text.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/describe/material_desc.hpp"
#include "tessera/describe/json_schema.hpp"
#include "tessera/describe/schema_reader.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/describe/scene_desc.hpp"

namespace tessera::tools {

namespace fs = std::filesystem;

FileKind kindOf(const std::string& path) {
    for (const char* ext : {".yaml", ".yml", ".json"}) {
        if (endsWith(path, std::string(".effect") + ext)) return FileKind::Effect;
        if (endsWith(path, std::string(".material") + ext)) return FileKind::Material;
        if (endsWith(path, std::string(".pipeline") + ext)) return FileKind::Pipeline;
        if (endsWith(path, std::string(".scene") + ext)) return FileKind::Scene;
    }
    if (describe::isModelPath(path)) return FileKind::Model;
    return FileKind::Unknown;
}

const char* kindName(FileKind kind) {
    switch (kind) {
        case FileKind::Effect: return "effect";
        case FileKind::Material: return "material";
        case FileKind::Pipeline: return "pipeline";
        case FileKind::Scene: return "scene";
        case FileKind::Model: return "model";
        case FileKind::Unknown: return "unknown";
    }
    return "unknown";
}

int currentSchemaVersion(FileKind kind) {
    switch (kind) {
        case FileKind::Effect: return describe::kEffectSchemaVersion;
        case FileKind::Material: return describe::kMaterialSchemaVersion;
        case FileKind::Pipeline: return describe::kPipelineSchemaVersion;
        case FileKind::Scene: return describe::kSceneSchemaVersion;
        case FileKind::Model:
        case FileKind::Unknown: return 0;
    }
    return 0;
}

Diagnostics checkAgainstSchema(const std::string& path, const asset::AssetRoots& roots) {
    Diagnostics d;
    const FileKind kind = kindOf(path);
    if (kind == FileKind::Model || kind == FileKind::Unknown) return d;  // glTF has its own schema, which the importer's preflight checks
    auto document = describe::loadDocument(roots.resolve(path), path);
    if (!document) return document.diagnostics();
    const describe::Node* version = document->isMap() ? document->find("schema") : nullptr;
    // Without a readable version the current schema applies: it reports the missing or wrong `schema:`.
    std::string schemaPath = version && version->isScalar() && startsWith(version->text(), std::string(kindName(kind)) + "/")
                                 ? describe::schemaFileFor(roots.resolve("schemas"), version->text(), currentSchemaVersion(kind))
                                 : std::string();
    if (schemaPath.empty() || !fs::exists(schemaPath))
        schemaPath = roots.resolve(std::string("schemas/") + kindName(kind) + ".schema.json");
    auto schema = describe::JsonSchema::load(schemaPath, roots.display(schemaPath));
    if (!schema) return schema.diagnostics();
    schema->validate(*document, d);
    return d;
}

Description describeFile(const std::string& path, const asset::AssetRoots& roots, const describe::Capabilities& capabilities) {
    switch (kindOf(path)) {
        case FileKind::Effect: {
            auto effect = describe::loadEffect(path, roots, capabilities);
            return {effect.diagnostics(), effect && effect->abstract};
        }
        case FileKind::Material: {
            auto material = describe::loadMaterial(path, roots, capabilities);
            return {material.diagnostics(), material && material->material.abstract};
        }
        case FileKind::Pipeline: return {describe::loadPipeline(path, roots).diagnostics(), false};
        case FileKind::Scene: return {describe::loadScene(path, roots).diagnostics(), false};
        case FileKind::Model: {
            // The importer's checks (the glTF preflight, the accessor values, Assimp, the document's own readers).
            return {asset::importModel(roots.resolve(path), {.roots = &roots}).diagnostics(), false};
        }
        case FileKind::Unknown: break;
    }
    Diagnostics d;
    d.error({path}, "not a descriptor or a model (expected *.effect|material|pipeline|scene.yaml or .json, or .gltf, .glb, .obj, ...)");
    return {d, false};
}

Diagnostics mergeNew(const Diagnostics& first, const Diagnostics& second) {
    Diagnostics out = first;
    for (const Diagnostic& s : second.items()) {
        bool reported = false;
        for (const Diagnostic& f : first.items())
            reported = reported || (f.severity == s.severity && f.message == s.message && f.pos.file == s.pos.file &&
                                    f.pos.line == s.pos.line && f.pos.column == s.pos.column);
        if (!reported) out.add(s);
    }
    return out;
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
