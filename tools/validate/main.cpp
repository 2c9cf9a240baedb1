// tessera_validate: checks every descriptor under data/ (effects, materials, pipelines, scenes) against its
// published JSON Schema (schemas/), loads it through the engine, compiles every pass variant headless and
// prints all problems; exit 1 when any is an error.
//   tessera_validate [FILE|FOLDER...] [--json] [--werror] [--variants] [--program-cache DIR|default]
//                    [--backend auto|osmesa|egl] [--root DIR] [--allow-root DIR]...
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "headless.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/core/text.hpp"
#include "tessera/effect/program_cache.hpp"
#include "tessera/describe/pipeline_desc.hpp"
#include "tessera/render/renderer.hpp"
#include "validation.hpp"

using namespace tessera;
using tools::FileKind;
namespace fs = std::filesystem;

namespace {

struct Options {
    std::vector<std::string> files, allowed;
    std::string root, backend = "auto", programCache;
    bool json = false, werror = false, variants = false;
};

std::optional<Options> parseArguments(int argc, char** argv) {
    Options o;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--json") o.json = true;
        else if (a == "--werror") o.werror = true;
        else if (a == "--variants") o.variants = true;
        else if (a == "--program-cache") o.programCache = next();
        else if (a == "--backend") o.backend = next();
        else if (a == "--root") o.root = next();
        else if (a == "--allow-root") o.allowed.push_back(next());
        else if (!a.empty() && a[0] == '-') return std::nullopt;
        else o.files.push_back(a);
    }
    return o;
}

// The build: what the engine makes of the file on this context (it runs the description chain first).
Diagnostics build(const std::string& path, FileKind kind, effect::Library& library, gl::StateTracker& state, const Logger& logger) {
    switch (kind) {
        case FileKind::Effect: return library.effect(path).diagnostics();
        case FileKind::Material: return library.material(path).diagnostics();
        case FileKind::Pipeline: {
            auto pipeline = describe::loadPipeline(path, library.roots());
            Diagnostics d = pipeline.diagnostics();
            if (pipeline)
                for (std::size_t i = 0; i < pipeline->passes.size(); ++i)
                    if (pipeline->passes[i].type == describe::PassType::Post)
                        d.append(library.passMaterial(path + "#" + std::to_string(i), pipeline->passes[i].effect, pipeline->passes[i].parameters, {},
                                                      pipeline->passes[i].axes)
                                     .diagnostics());
            return d;
        }
        case FileKind::Scene:
        case FileKind::Model: return render::Renderer::create(library, state, path, logger).diagnostics();  // a model: as the viewer shows it
        case FileKind::Unknown: break;
    }
    return {};
}

// Schema first (the file as written), then the description chain, then the build unless the chain failed or
// the file is an abstract base (which is only ever a description).
Diagnostics validateFile(const std::string& path, effect::Library& library, gl::StateTracker& state, const Logger& logger) {
    const FileKind kind = tools::kindOf(path);
    const tools::Description described = tools::describeFile(path, library.roots(), library.capabilities());
    if (kind == FileKind::Unknown) return described.diagnostics;
    if (kind == FileKind::Model)  // no schema; the build imports it again (cheap next to the GL work) and adds what the materials say
        return described.diagnostics.hasErrors() ? described.diagnostics : tools::mergeNew(described.diagnostics, build(path, kind, library, state, logger));
    const Diagnostics schema = tools::checkAgainstSchema(path, library.roots());
    if (described.diagnostics.hasErrors() || described.abstract) return tools::combineDiagnostics(schema, described.diagnostics);
    return tools::combineDiagnostics(schema, tools::mergeNew(described.diagnostics, build(path, kind, library, state, logger)));
}

// The descriptors below `folder` (relative to the root when it lies inside it), in build order.
std::vector<std::string> everyDescriptor(const asset::AssetRoots& roots, const fs::path& folder) {
    std::vector<std::string> found, out;
    std::error_code error;
    for (auto it = fs::recursive_directory_iterator(folder, fs::directory_options::skip_permission_denied, error);
         !error && it != fs::recursive_directory_iterator(); it.increment(error)) {
        const fs::directory_entry& entry = *it;
        // Descriptors only: models are checked where a scene places them, or when named (`validate m.gltf`).
        const FileKind kind = tools::kindOf(entry.path().string());
        if (!entry.is_regular_file(error) || kind == FileKind::Unknown || kind == FileKind::Model) continue;
        const fs::path relative = fs::relative(entry.path(), roots.root(), error);
        const bool inside = !error && !relative.empty() && *relative.begin() != "..";
        found.push_back(inside ? relative.string() : entry.path().string());
    }
    std::sort(found.begin(), found.end());
    // Effects first, then materials, pipelines and scenes: each later kind builds on the earlier.
    for (FileKind k : {FileKind::Effect, FileKind::Material, FileKind::Pipeline, FileKind::Scene})
        for (const std::string& f : found)
            if (tools::kindOf(f) == k) out.push_back(f);
    return out;
}

std::string switchesText(const std::vector<describe::Define>& switches) {
    std::string out;
    for (const describe::Define& d : switches) out += (out.empty() ? "" : " ") + d.name + "=" + d.value;
    return out.empty() ? "defaults" : out;
}

nlohmann::json variantLog(const effect::Library& library, bool print) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& [path, fx] : library.effects())
        for (const effect::VariantRecord& v : fx->variantLog()) {
            out.push_back({{"effect", path}, {"pass", describe::passKey(v.pass)}, {"switches", switchesText(v.switches)},
                           {"milliseconds", v.milliseconds}, {"from_cache", v.fromCache}});
            if (print)
                std::printf("variant %-40s %-22s %-30s %8.1f ms%s\n", path.c_str(), describe::passKey(v.pass), switchesText(v.switches).c_str(),
                            v.milliseconds, v.fromCache ? " (cache)" : "");
        }
    return out;
}


void printSummary(const Options& options, const effect::Library& library, const effect::ProgramCache* cache, const nlohmann::json& report,
                  int errors, int warnings, double ms) {
    std::size_t variants = 0, cached = 0;
    double buildMs = 0.0;  // preprocess + compile + link (or load from the cache), the part the cache saves
    for (const auto& [path, fx] : library.effects()) {
        variants += fx->compiledVariantCount();
        for (const effect::VariantRecord& v : fx->variantLog()) {
            cached += v.fromCache;
            buildMs += v.milliseconds;
        }
    }
    const nlohmann::json log = variantLog(library, options.variants && !options.json);
    if (options.json) {
        nlohmann::json summary{{"files", options.files.size()}, {"errors", errors}, {"warnings", warnings}, {"diagnostics", report},
                               {"milliseconds", ms}, {"program_build_milliseconds", buildMs}, {"compiled_variants", variants},
                               {"variants_from_cache", cached}};
        if (options.variants) summary["variants"] = log;
        if (cache) summary["program_cache"] = cache->status();
        // Messages may quote bytes that are not UTF-8 (a key or path from a broken file): replaced, not fatal.
        std::printf("%s\n", summary.dump(2, ' ', false, nlohmann::json::error_handler_t::replace).c_str());
    } else {
        std::printf("%zu files, %zu compiled program variants (%zu from the program cache, %.0f ms building programs), %d errors, "
                    "%d warnings, %.0f ms\n",
                    options.files.size(), variants, cached, buildMs, errors, warnings, ms);
    }
}

}  // namespace

int main(int argc, char** argv) {
    auto options = parseArguments(argc, argv);
    if (!options) {
        std::fprintf(stderr, "usage: tessera_validate [FILE|FOLDER...] [--json] [--werror] [--variants] [--program-cache DIR|default] "
                             "[--backend auto|osmesa|egl] [--root DIR] [--allow-root DIR]...\n");
        return 2;
    }
    const auto roots = tools::findRoots(options->root, options->allowed, options->files);
    if (!roots) {
        std::fprintf(stderr, "tessera_validate: cannot find the project root (a folder with data/ and shaders/); pass --root\n");
        return 2;
    }
    // No files: everything under data/. A folder: the descriptors below it (validate data/materials).
    if (options->files.empty()) options->files = everyDescriptor(*roots, fs::path(roots->root()) / "data");
    std::vector<std::string> files;
    for (const std::string& f : options->files) {
        std::error_code error;
        if (fs::is_directory(roots->resolve(f), error)) {
            const std::vector<std::string> below = everyDescriptor(*roots, roots->resolve(f));
            if (below.empty()) std::fprintf(stderr, "tessera_validate: %s holds no descriptors (*.effect|material|pipeline|scene.yaml or .json)\n", f.c_str());
            files.insert(files.end(), below.begin(), below.end());
        } else {
            files.push_back(f);
        }
    }
    options->files = files;
    Logger logger;
    logger.setMinimum(LogLevel::Warning);
    const auto backend = platform::parseBackend(options->backend);
    if (!backend) return 2;
    const auto start = std::chrono::steady_clock::now();
    auto headless = tools::startHeadless(*backend, *roots, logger);
    if (!headless) {
        std::fprintf(stderr, "%s", headless.diagnostics().str().c_str());
        return 1;
    }
    std::optional<effect::ProgramCache> cache;
    if (!options->programCache.empty()) {
        cache.emplace(effect::ProgramCache::forCurrentContext(options->programCache == "default" ? effect::ProgramCache::defaultDirectory()
                                                                                                 : options->programCache));
        headless->library->setProgramCache(&*cache);
        if (!options->json) std::printf("%s\n", cache->status().c_str());
    }
    int errors = 0, warnings = 0;
    nlohmann::json report = nlohmann::json::array();
    for (const std::string& file : options->files) {
        const Diagnostics d = validateFile(file, *headless->library, *headless->state, logger);
        for (const Diagnostic& diag : d.items()) {
            errors += diag.severity == Severity::Error;
            warnings += diag.severity == Severity::Warning;
            if (options->json) report.push_back(tools::toJson(diag));
            else std::printf("%s\n", diag.str().c_str());
        }
        if (!options->json) std::printf("%-56s %s\n", file.c_str(), d.hasErrors() ? "FAILED" : "ok");
    }
    const double ms = millisecondsSince(start);
    printSummary(*options, *headless->library, cache ? &*cache : nullptr, report, errors, warnings, ms);
    if (headless->debug->errorCount() > 0) ++errors;
    return errors > 0 || (options->werror && warnings > 0) ? 1 : 0;
}
