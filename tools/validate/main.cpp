// tessera_validate: loads every descriptor under data/ (effects, materials, pipelines, scenes), compiles
// every pass variant headless, prints all problems; exit 1 when any is an error.
//   tessera_validate [FILE...] [--json] [--werror] [--backend auto|osmesa|egl] [--root DIR]
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "headless.hpp"
#include "tessera/core/text.hpp"
#include "tessera/render/pipeline_desc.hpp"
#include "tessera/render/renderer.hpp"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

enum class Kind { Effect, Material, Pipeline, Scene, Unknown };

Kind kindOf(const std::string& path) {
    for (const char* ext : {".yaml", ".yml", ".json"}) {
        if (endsWith(path, std::string(".effect") + ext)) return Kind::Effect;
        if (endsWith(path, std::string(".material") + ext)) return Kind::Material;
        if (endsWith(path, std::string(".pipeline") + ext)) return Kind::Pipeline;
        if (endsWith(path, std::string(".scene") + ext)) return Kind::Scene;
    }
    return Kind::Unknown;
}

Diagnostics validateFile(const std::string& path, Kind kind, effect::Library& library, const Logger& logger) {
    switch (kind) {
        case Kind::Effect: return library.effect(path).diagnostics();
        case Kind::Material: return library.material(path).diagnostics();
        case Kind::Pipeline: {
            auto pipeline = render::loadPipeline(path, library.roots());
            Diagnostics d = pipeline.diagnostics();
            if (pipeline)
                for (std::size_t i = 0; i < pipeline->passes.size(); ++i)
                    if (pipeline->passes[i].type == render::PassType::Post)
                        d.append(library.passMaterial(path + "#" + std::to_string(i), pipeline->passes[i].effect, pipeline->passes[i].parameters)
                                     .diagnostics());
            return d;
        }
        case Kind::Scene: return render::Renderer::create(library, path, logger).diagnostics();
        case Kind::Unknown: break;
    }
    Diagnostics d;
    d.error({path}, "not a descriptor (expected *.effect|material|pipeline|scene.yaml or .json)");
    return d;
}

nlohmann::json toJson(const Diagnostic& d) {
    nlohmann::json related = nlohmann::json::array();
    for (const SourcePos& r : d.related) related.push_back({{"file", r.file}, {"line", r.line}, {"column", r.column}});
    return {{"file", d.pos.file}, {"line", d.pos.line},         {"column", d.pos.column},
            {"severity", severityName(d.severity)}, {"message", d.message}, {"related", related}};
}

}  // namespace

int main(int argc, char** argv) {
    std::vector<std::string> files;
    std::string root, backendName = "auto";
    bool json = false, werror = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--json") json = true;
        else if (a == "--werror") werror = true;
        else if (a == "--backend") backendName = next();
        else if (a == "--root") root = next();
        else if (!a.empty() && a[0] == '-') {
            std::fprintf(stderr, "usage: tessera_validate [FILE...] [--json] [--werror] [--backend auto|osmesa|egl] [--root DIR]\n");
            return 2;
        } else files.push_back(a);
    }
    const auto roots = tools::findRoots(root);
    if (!roots) {
        std::fprintf(stderr, "tessera_validate: cannot find the project root (a folder with data/ and shaders/); pass --root\n");
        return 2;
    }
    if (files.empty()) {
        std::vector<std::string> found;
        for (const auto& entry : fs::recursive_directory_iterator(fs::path(roots->root()) / "data"))
            if (entry.is_regular_file() && kindOf(entry.path().string()) != Kind::Unknown)
                found.push_back(fs::relative(entry.path(), roots->root()).string());
        std::sort(found.begin(), found.end());
        // Effects first, then materials, pipelines and scenes: each later kind builds on the earlier.
        for (Kind k : {Kind::Effect, Kind::Material, Kind::Pipeline, Kind::Scene})
            for (const std::string& f : found)
                if (kindOf(f) == k) files.push_back(f);
    }
    Logger logger;
    logger.setMinimum(LogLevel::Warning);
    const auto backend = platform::parseBackend(backendName);
    if (!backend) return 2;
    auto headless = tools::startHeadless(*backend, *roots, logger);
    if (!headless) {
        std::fprintf(stderr, "%s", headless.diagnostics().str().c_str());
        return 1;
    }
    int errors = 0, warnings = 0;
    nlohmann::json report = nlohmann::json::array();
    for (const std::string& file : files) {
        const Diagnostics d = validateFile(file, kindOf(file), *headless->library, logger);
        for (const Diagnostic& diag : d.items()) {
            errors += diag.severity == Severity::Error;
            warnings += diag.severity == Severity::Warning;
            if (json) report.push_back(toJson(diag));
            else std::printf("%s\n", diag.str().c_str());
        }
        if (!json) std::printf("%-56s %s\n", file.c_str(), d.hasErrors() ? "FAILED" : "ok");
    }
    std::size_t variants = 0;
    for (const auto& [path, fx] : headless->library->effects()) variants += fx->compiledVariantCount();
    if (json) std::printf("%s\n", nlohmann::json{{"files", files.size()}, {"errors", errors}, {"warnings", warnings}, {"diagnostics", report}}.dump(2).c_str());
    else std::printf("%zu files, %zu compiled program variants, %d errors, %d warnings\n", files.size(), variants, errors, warnings);
    if (headless->debug->errorCount() > 0) ++errors;
    return errors > 0 || (werror && warnings > 0) ? 1 : 0;
}
