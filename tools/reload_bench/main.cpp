// reload_bench: how long from saving a shader to the first frame drawn with it, headless.
//   reload_bench [--scene S] [--shader FILE] [--edits N] [--size WxH] [--backend auto|osmesa|egl] [--root DIR]
//                [--program-cache DIR|default]
// Copies data/ and shaders/ into a temporary root (the project's files are never written), then saves the
// shader N times the way an editor does (temporary + rename), each time with a different constant, and times
// the stages of the loop the game runs: watcher (write -> settled batch), rebuild (preprocess, compile, link
// every variant, rebuild the dependent materials), first frame (draw + the driver's first-use JIT) against a
// steady frame. Prints each stage's p50 / p95 and which one dominates.
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "headless.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/asset/file_watcher.hpp"
#include "tessera/core/text.hpp"
#include "tessera/effect/program_cache.hpp"
#include "tessera/render/hot_reload.hpp"

using namespace tessera;
namespace fs = std::filesystem;

namespace {

int usage() {
    std::fprintf(stderr,
                 "usage: reload_bench [--scene S] [--shader FILE] [--edits N] [--size WxH] [--backend auto|osmesa|egl] [--root DIR]\n"
                 "                    [--program-cache DIR|default] [--no-reuse]\n"
                 "  --no-reuse: every variant of the edited effect compiles again (the unchanged ones are reused by default)\n");
    return 2;
}

double ms(Clock::time_point a, Clock::time_point b) { return millisecondsBetween(a, b); }

double percentile(std::vector<double> v, double p) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    const std::size_t rank = static_cast<std::size_t>(std::max(0.0, std::ceil(p * static_cast<double>(v.size())) - 1.0));
    return v[std::min(rank, v.size() - 1)];
}

struct Sample {
    double watcher = 0, rebuild = 0, compile = 0, firstFrame = 0, total = 0, overhead = 0;
};

// A temporary copy of the asset root's data/ and shaders/ (the bench edits files; never the project's own).
fs::path copyRoot(const std::string& from) {
    const fs::path to = fs::temp_directory_path() / ("tessera_reload_bench_" + std::to_string(::getpid()));
    fs::remove_all(to);
    fs::create_directories(to);
    for (const char* folder : {"data", "shaders"}) fs::copy(fs::path(from) / folder, to / folder, fs::copy_options::recursive);
    return to;
}

double renderFrame(render::Renderer& renderer, const render::FrameSettings& frame) {
    const auto start = Clock::now();
    renderer.render(frame);
    gl::finish();
    return ms(start, Clock::now());
}

// Sum of the compile times the effects using `shader` logged for their newest programs.
double compileMs(effect::Library& library, const std::string& shaderPath, std::size_t& programs) {
    double total = 0.0;
    programs = 0;
    for (const auto& [key, fx] : library.effects()) {
        bool uses = false;
        for (const std::string& d : fx->dependencies()) uses = uses || render::canonicalPath(d) == shaderPath;
        if (!uses) continue;
        for (const effect::VariantRecord& r : fx->variantLog()) total += r.milliseconds;
        programs += fx->variantLog().size();
    }
    return total;
}

struct BenchOptions {
    std::string scene = "data/scenes/temple.scene.yaml";
    std::string shader = "shaders/surface/lit.frag";
    std::string root;
    std::string backend = "auto";
    std::string programCache;  // a folder, or "default"; empty: every program compiles from source
    int edits = 20;
    bool reuse = true;
    int width = 640;
    int height = 360;
};

bool parseArguments(int argc, char** argv, BenchOptions& o) {
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        if (a == "--scene") o.scene = next();
        else if (a == "--shader") o.shader = next();
        else if (a == "--edits") o.edits = std::max(1, std::atoi(next().c_str()));
        else if (a == "--size") {
            if (!tools::parseSize(next(), o.width, o.height)) return false;
        } else if (a == "--backend") o.backend = next();
        else if (a == "--root") o.root = next();
        else if (a == "--program-cache") o.programCache = next();
        else if (a == "--no-reuse") o.reuse = false;
        else return false;
    }
    return true;
}

// Saves the shader `edits` times and times each stage; empty when an edit did not reload.
std::vector<Sample> measureEdits(const BenchOptions& o, render::HotReloader& reloader, asset::FileWatcher& watcher,
                                 const std::string& shaderFile, const std::string& original, double steady) {
    const render::FrameSettings frame{o.width, o.height};
    std::vector<Sample> samples;
    for (int e = 0; e < o.edits; ++e) {
        // New text for the compiler (and for any program cache) each time, and new across runs: Mesa keeps
        // compiled shaders in its disk cache, and a text seen by an earlier run would skip the JIT measured here.
        // The image stays the same.
        static const std::string run = std::to_string(std::chrono::system_clock::now().time_since_epoch().count());
        const std::string text = "#define TESSERA_RELOAD_BENCH_EDIT_" + run + " " + std::to_string(e + 1) + "\n" + original;
        Sample s;
        const auto written = Clock::now();
        if (!writeFileAtomically(shaderFile, text)) return {};
        asset::FileChanges changes;
        // The game polls once per frame; a tight poll measures the watcher itself.
        while ((changes = watcher.poll()).empty()) std::this_thread::sleep_for(std::chrono::microseconds(500));
        const auto detected = Clock::now();
        if (!reloader.apply(changes) || !reloader.problems().empty()) {
            std::fprintf(stderr, "reload_bench: edit %d did not reload\n", e + 1);
            return {};
        }
        const auto rebuilt = Clock::now();
        s.firstFrame = renderFrame(*reloader.renderer(), frame);
        s.watcher = ms(written, detected);
        s.rebuild = ms(detected, rebuilt);
        std::size_t programs = 0;
        s.compile = compileMs(*reloader.library(), shaderFile, programs);
        s.total = ms(written, Clock::now());
        s.overhead = s.total - steady;
        samples.push_back(s);
        if (e == 0) std::printf("each edit rebuilds %zu program(s), %zu of them reused unchanged\n", programs, reloader.reusedPrograms());
    }
    return samples;
}

void printReport(const BenchOptions& o, const gl::DeviceInfo& device, const std::vector<Sample>& samples, double steady) {
    auto column = [&](double Sample::*field) {
        std::vector<double> v;
        for (const Sample& s : samples) v.push_back(s.*field);
        return std::make_pair(percentile(v, 0.5), percentile(v, 0.95));
    };
    std::printf("renderer: %s | %s\n", device.renderer.c_str(), device.version.c_str());
    std::printf("%s edited %d times in %s at %dx%d (steady frame %.1f ms)\n", o.shader.c_str(), o.edits, o.scene.c_str(), o.width,
                o.height, steady);
    std::printf("%-38s %7s %9s\n", "stage", "p50 ms", "p95 ms");
    const std::pair<const char*, double Sample::*> rows[] = {{"watcher (write -> settled batch)", &Sample::watcher},
                                                             {"rebuild (parse+compile+link+checks)", &Sample::rebuild},
                                                             {"  of which compile+link (variant log)", &Sample::compile},
                                                             {"first frame (draw + first-use JIT)", &Sample::firstFrame},
                                                             {"total: write -> frame finished", &Sample::total},
                                                             {"total minus a steady frame", &Sample::overhead}};
    for (const auto& [name, field] : rows) {
        const auto [p50, p95] = column(field);
        std::printf("%-38s %7.1f %9.1f\n", name, p50, p95);
    }
    const double jit = column(&Sample::firstFrame).first - steady;
    const double watch = column(&Sample::watcher).first, build = column(&Sample::rebuild).first;
    const char* dominant = build >= watch && build >= jit ? "rebuild" : jit >= watch ? "first-frame JIT" : "watcher";
    std::printf("dominant: %s (first frame minus a steady frame: %.1f ms)\n", dominant, jit);
}

}  // namespace

int main(int argc, char** argv) {
    BenchOptions o;
    if (!parseArguments(argc, argv, o)) return usage();
    const auto backend = platform::parseBackend(o.backend);
    const auto roots = tools::findRoots(o.root);
    if (!backend || !roots) return usage();
    Logger logger([](LogLevel level, std::string_view m) {
        if (level >= LogLevel::Warning) std::fprintf(stderr, "%.*s\n", static_cast<int>(m.size()), m.data());
    });
    auto headless = tools::startHeadless(*backend, *roots, logger);
    if (!headless) return std::fprintf(stderr, "%s", headless.diagnostics().str().c_str()), 1;

    const fs::path copy = copyRoot(roots->root());
    const std::string shaderFile = render::canonicalPath((copy / o.shader).string());
    const auto original = readTextFile(shaderFile);
    if (!original) return std::fprintf(stderr, "reload_bench: cannot read %s\n", shaderFile.c_str()), 1;
    // With a program cache, variants whose preprocessed text did not change (the shadow passes of a fragment
    // edit) load as binaries instead of compiling again.
    std::optional<effect::ProgramCache> cache;
    if (!o.programCache.empty())
        cache.emplace(effect::ProgramCache::forCurrentContext(o.programCache == "default" ? effect::ProgramCache::defaultDirectory() : o.programCache));
    if (cache) std::printf("program cache: %s\n", cache->status().c_str());
    render::HotReloadOptions options{asset::AssetRoots(copy.string()), effect::capabilitiesOf(headless->device), o.scene, cache ? &*cache : nullptr};
    options.reusePrograms = o.reuse;
    std::printf("unchanged programs: %s\n", o.reuse ? "reused" : "compiled again (--no-reuse)");
    render::HotReloader reloader(std::move(options), logger);
    if (!reloader.load()) return 1;
    auto watcher = asset::FileWatcher::create(reloader.watchFolders());
    if (!watcher) return std::fprintf(stderr, "%s", watcher.diagnostics().str().c_str()), 1;
    const render::FrameSettings frame{o.width, o.height};
    for (int i = 0; i < 3; ++i) (void)renderFrame(*reloader.renderer(), frame);  // first-use JIT of everything
    double steady = 0.0;
    for (int i = 0; i < 5; ++i) steady += renderFrame(*reloader.renderer(), frame) / 5.0;
    const std::vector<Sample> samples = measureEdits(o, reloader, **watcher, shaderFile, *original, steady);
    fs::remove_all(copy);
    if (samples.empty()) return 1;
    printReport(o, headless->device, samples, steady);
    return 0;
}
