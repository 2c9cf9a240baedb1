// tessera_bench (build/bin/bench): where a frame's time goes, pass by pass, and method comparisons in one run.
//   bench SCENE [--size WxH] [--warmup N] [--frames M] [--set KEY=VALUE]... [--compare KEY=V1,V2,...]
//         [--json FILE] [--backend auto|osmesa|egl] [--root DIR] [--allow-root DIR]...
//   bench SCENE --check-rebuilds N [--set ...]: N + 1 renderers of the scene one after another in one context, each
//         frame compared with the first renderer's (bit-identical, the same light report, no GL message), exit 2 if not
//   bench MODEL_OR_SCENE --load [--frames M] [--json FILE]: import and load times instead of frames - the model
//         file through asset::importModel alone, then the whole scene load (import, materials, GPU upload;
//         the first load also compiles the programs, later ones find them in the library).
// Keys: cube_method=geometry|instanced|six_pass, shadow_cache=on|off, lights=N (keep the first N),
//       instancing=on|off, culling=on|off (the render world's reference paths), submission=cpu|gpu,
//       pipeline=FILE, post_form=fragment|compute, lighting=clustered|reference, depth_prepass=on|off, shadow_budget=N, lod_pixel_error=PX,
//       clusters=XxYxZ (light cluster grid, e.g. 16x9x24), cluster_capacity=N, switch:NAME=on|off (a pipeline switch: bloom, dof),
//       exact_bounds_budget=N (vertex-influence evaluations a frame spends on exact bounds of skinned and morphed meshes),
//       shadow_size=N (every light), size=WxH, quality=high|low (a pipeline quality preset), MATERIAL_PATH:PARAM=v[,v...] (a material or post parameter),
//       post:PASS_NAME:PARAM=v (a post pass parameter),
//       scene.KEY=VALUE (a generated scene, tools/common/scene_gen.hpp: scene.objects=N, scene.layout=grid|scatter,
//       scene.view=overview|inside, scene.meshes, scene.materials, scene.surface=seed|pbr, scene.lights, scene.shadows, scene.seed; the
//       SCENE argument is then `generated`), e.g. bench generated --compare scene.objects=100,1000,10000.
// Per pass: wall time with glFinish around the pass (valid on every renderer) and GL_TIME_ELAPSED (valid
// on NVIDIA; llvmpipe returns nonsense, so its column is only printed, never used for decisions).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <unistd.h>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "headless.hpp"
#include "image_compare.hpp"
#include "scene_gen.hpp"
#include "tessera/core/clock.hpp"
#include "tessera/gl/loader.hpp"
#include "tessera/core/text.hpp"
#include "tessera/asset/model_import.hpp"
#include "tessera/render/renderer.hpp"

using namespace tessera;

namespace {

struct Options {
    std::string scene;
    int width = 960, height = 540, warmup = 3, frames = 10;
    std::vector<std::pair<std::string, std::string>> sets;
    std::string compareKey;
    std::vector<std::string> compareValues;
    std::string json;
    bool rebuildEnvironment = false;
    bool load = false;
    int rebuilds = 0;  // --check-rebuilds N
};

struct Stats {
    double median = 0, min = 0, max = 0;
};

Stats stats(std::vector<double> v) {
    if (v.empty()) return {};
    std::sort(v.begin(), v.end());
    return {v[v.size() / 2], v.front(), v.back()};
}

std::vector<float> numbers(const std::string& text) {
    std::vector<float> out;
    std::size_t start = 0;
    while (start <= text.size()) {
        const std::size_t comma = text.find(',', start);
        out.push_back(std::strtof(text.substr(start, comma - start).c_str(), nullptr));
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

// Applies one KEY=VALUE to a loaded renderer; false (with a message) when the key is not understood.
bool apply(render::Renderer& r, effect::Library& library, Options& o, const std::string& key, const std::string& value) {
    if (startsWith(key, "scene.")) return true;  // used when the scene was generated
    if (key == "environment_size") {
        const int n = std::atoi(value.c_str());
        if (n < 16 || n > 1024 || (n & (n - 1)) != 0 || !r.scene().desc().environment.present) return false;
        describe::Environment environment = r.scene().desc().environment;
        environment.size = n;
        r.scene().setEnvironment(environment, r.scene().desc().ambient);
        return true;
    }
    if (key == "environment_rebuild") {
        // Every frame builds the environment again (its cost shows as the "environment build" timing).
        o.rebuildEnvironment = value == "on";
        return value == "on" || value == "off";
    }
    if (key == "material") {
        // Every object drawn with another material (per-pixel cost of one material against another).
        auto material = library.material(value);
        if (!material) return false;
        bool any = false;
        for (std::size_t i = 0; i < r.scene().desc().objects.size(); ++i) {
            // Objects whose tessellation the material does not fit keep theirs (said once each).
            const Diagnostics d = r.scene().setMaterial(i, *material);
            if (!d.empty()) std::fprintf(stderr, "%s", d.str().c_str());
            any = any || !d.hasErrors();
        }
        return any;
    }
    if (key == "cube_method") {
        const auto method = enumFromName<render::CubeMethod>(value);
        if (!method) return false;
        r.scene().setCubeMethod(*method);
        for (std::size_t i = 0; i < r.scene().desc().lights.size(); ++i) {
            describe::Light l = r.scene().desc().lights[i];
            l.shadow.method = describe::CubeShadowMethod::Auto;
            r.scene().setLight(i, l);
        }
        return true;
    }
    if (key == "instancing" || key == "culling") {
        // The render world's reference paths: one draw per object, or nothing culled.
        if (key == "instancing") r.scene().setInstancing(value == "on");
        else r.scene().setCulling(value == "on");
        return value == "on" || value == "off";
    }
    if (key == "submission") {
        // Where the frustum test runs: cpu (draw lists culled before they are written) or gpu (a compute
        // pass writes each batch's indirect draw).
        if (!r.scene().setGpuCulling(value == "gpu")) {
            std::fprintf(stderr, "%s", r.scene().gpuCullingProblems().str().c_str());
            return false;
        }
        return value == "gpu" || value == "cpu";
    }
    if (key == "lighting") {
        // How lit pixels find their lights: clustered, or the seed's loop over every light (the reference).
        if (value == "clustered" && !r.frame().lightClusters().ready()) return false;
        r.frame().setClusteredLighting(value == "clustered");
        return value == "clustered" || value == "reference";
    }
    if (key == "clusters" || key == "cluster_capacity") {
        // clusters=XxYxZ (tiles across, down, depth slices); cluster_capacity=N.
        glm::ivec3 grid = r.frame().lightClusters().grid();
        int capacity = r.frame().lightClusters().capacity();
        std::string list = value;
        std::replace(list.begin(), list.end(), 'x', ',');
        const std::vector<float> v = numbers(list);
        if (key == "clusters") {
            if (v.size() != 3) return false;
            grid = glm::ivec3(static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]));
            if (glm::any(glm::lessThan(grid, glm::ivec3(1))) || glm::any(glm::greaterThan(grid, glm::ivec3(64)))) return false;
        } else {
            if (v.size() != 1 || v[0] < 1.0f || v[0] > static_cast<float>(describe::kMaxClusterCapacity)) return false;
            capacity = static_cast<int>(v[0]);
        }
        return r.frame().setClusterGrid(grid, capacity);
    }
    if (key == "depth_prepass") {
        r.frame().setDepthPrepass(value == "on");
        return value == "on" || value == "off";
    }
    if (key == "shadow_budget") {
        const int n = std::atoi(value.c_str());
        if (n < 0 || n > describe::kMaxShadowBudget) return false;
        r.scene().setShadowBudget(n);
        return true;
    }
    if (key == "exact_bounds_budget") {
        const long n = std::atol(value.c_str());
        if (n < 0) return false;
        r.scene().setExactBoundsBudget(static_cast<std::size_t>(n));
        return true;
    }
    if (key == "shadow_cache") {
        r.scene().setShadowCaching(value == "on");
        return value == "on" || value == "off";
    }
    if (key == "lights") {
        const auto n = static_cast<std::size_t>(std::atoi(value.c_str()));
        if (n > r.scene().desc().lights.size()) return false;
        while (r.scene().desc().lights.size() > n) r.scene().removeLight(r.scene().desc().lights.size() - 1);
        return true;
    }
    if (key == "shadow_cascades" || key == "shadow_pcf") {
        // Every shadowed directional light gets this many cascades / every shadowed light this PCF radius.
        const int n = std::atoi(value.c_str());
        if (key == "shadow_cascades" && (n < 1 || n > describe::kMaxCascades)) return false;
        if (key == "shadow_pcf" && (n < 0 || n > 4)) return false;
        for (std::size_t i = 0; i < r.scene().desc().lights.size(); ++i) {
            describe::Light l = r.scene().desc().lights[i];
            if (key == "shadow_pcf") l.shadow.pcfRadius = n;
            else if (l.type == describe::LightType::Directional) l.shadow.cascades = n;
            r.scene().setLight(i, l);  // lays the maps out again for a new cascade count
        }
        return true;
    }
    if (key == "lod_pixel_error") {
        char* end = nullptr;
        const float v = std::strtof(value.c_str(), &end);
        if (value.empty() || *end != '\0' || !(v >= 0.0f && v <= 64.0f)) return false;
        r.frame().setLodPixelError(v);
        return true;
    }
    if (key == "size") return tools::parseSize(value, o.width, o.height);
    if (key == "pipeline") return true;  // applied when the renderer is created
    if (key == "quality") {
        const Diagnostics d = r.setQuality(value);
        if (!d.empty()) std::fprintf(stderr, "%s", d.str().c_str());
        return !d.hasErrors();
    }
    if (key == "post_form") {
        r.frame().setComputePost(value == "compute");
        return value == "compute" || value == "fragment";
    }
    if (startsWith(key, "switch:")) {
        r.frame().setSwitch(key.substr(7), value == "on" || value == "1" || value == "true");
        return true;
    }
    const auto colon = key.find(':');
    if (colon == std::string::npos) return false;
    if (startsWith(key, "post:")) {
        const auto second = key.find(':', 5);
        const std::string pass = key.substr(5, second - 5), param = key.substr(second + 1);
        return r.frame().setPostValue(pass, param, numbers(value));
    }
    const std::string material = key.substr(0, colon), param = key.substr(colon + 1);
    bool any = false;
    for (const render::RenderObject& object : r.scene().objects())
        if (object.material->path() == material) any = object.material->set(param, numbers(value)) || any;
    return any;
}

constexpr int kFreeRunningBatches = 3;  // free-running batches of --frames frames each (their median is reported)

struct RunResult {
    std::string label;
    std::vector<std::string> passes;
    std::vector<Stats> wall, gpu;
    Stats frame;
    Stats submit;                               // CPU time inside Renderer::render (no glFinish in it)
    Stats freeFrame;                            // free-running: frames submitted back to back, one glFinish, divided by their count
    Stats freeCpu;                              // the CPU's time per frame in those runs (inside Renderer::render; the driver may wait in it)
    Stats world;                                // of it, in the render world's per-object work (RenderWorld::cpuMs)
    Stats pose;                                 // of it, posing models (RenderScene::poseMs: animation, joints, morphs)
    Stats animate, joints, bounds;              // posing's steps (RenderScene::poseTimes)
    std::vector<render::PassCounters> counters;  // of the last frame
    std::size_t objects = 0;
    render::LightReport lights;                 // of the last frame
};

// The scene (generated from scene.KEY sets when asked) loaded into a new renderer with every set applied;
// `options` takes the generated scene's path and the sets' frame size.
std::unique_ptr<render::Renderer> makeRenderer(effect::Library& library, gl::StateTracker& state, Options& options,
                                               const std::vector<std::pair<std::string, std::string>>& sets, const Logger& logger) {
    std::string pipeline;
    tools::SceneGenOptions generated;
    bool generate = options.scene == "generated";
    for (const auto& [k, v] : sets) {
        if (k == "pipeline") pipeline = v;
        if (!startsWith(k, "scene.")) continue;
        if (!tools::setSceneGenOption(generated, k.substr(6), v)) {
            std::fprintf(stderr, "bench: cannot apply --set %s=%s\n", k.c_str(), v.c_str());
            return nullptr;
        }
        generate = true;
    }
    if (generate) {
        // Paths in it are relative to the project root, so it may live anywhere.
        options.scene = (std::filesystem::temp_directory_path() / ("tessera_bench_" + std::to_string(::getpid()) + ".scene.yaml")).string();
        if (!writeFileAtomically(options.scene, tools::generateScene(generated))) {
            std::fprintf(stderr, "bench: cannot write %s\n", options.scene.c_str());
            return nullptr;
        }
    }
    auto renderer = render::Renderer::create(library, state, options.scene, logger, pipeline);
    if (!renderer) {
        std::fprintf(stderr, "%s", renderer.diagnostics().str().c_str());
        return nullptr;
    }
    for (const auto& [k, v] : sets)
        if (!apply(**renderer, library, options, k, v)) {
            std::fprintf(stderr, "bench: cannot apply --set %s=%s\n", k.c_str(), v.c_str());
            return nullptr;
        }
    return std::move(*renderer);
}

std::optional<RunResult> run(effect::Library& library, gl::StateTracker& state, Options options, const std::vector<std::pair<std::string, std::string>>& sets,
                             const std::string& label, const Logger& logger) {
    auto renderer = makeRenderer(library, state, options, sets, logger);
    if (!renderer) return std::nullopt;
    render::FrameSettings frame{options.width, options.height};
    std::map<std::string, std::vector<double>> wall, gpu;
    std::vector<double> frames, submits, worlds, poses, animates, jointSteps, boundSteps;
    std::vector<std::string> order;
    const int total = options.warmup + 2 * options.frames + 1;  // + 1: the last frame's query results arrive then
    for (int i = 0; i < total; ++i) {
        std::fprintf(stderr, "\r[%s] frame %d/%d", label.c_str(), i + 1, total);
        const bool measuring = i >= options.warmup;
        const bool queries = i >= options.warmup + options.frames;
        frame.time = static_cast<float>(i) / 60.0f;
        frame.timing = !measuring ? render::TimingMode::Off : queries ? render::TimingMode::Queries : render::TimingMode::Finish;
        if (options.rebuildEnvironment) renderer->scene().invalidateEnvironment();
        const auto start = std::chrono::steady_clock::now();
        renderer->render(frame);
        const double submitMs = millisecondsSince(start);
        gl::finish();
        const double ms = millisecondsSince(start);
        if (!measuring) continue;
        if (queries) submits.push_back(submitMs);
        if (queries) worlds.push_back(renderer->scene().world().cpuMs());
        if (queries) poses.push_back(renderer->scene().poseMs());
        if (queries) animates.push_back(renderer->scene().poseTimes().animateMs);
        if (queries) jointSteps.push_back(renderer->scene().poseTimes().jointsMs);
        if (queries) boundSteps.push_back(renderer->scene().poseTimes().boundsMs);
        for (const auto& t : renderer->frame().timings()) {
            if (std::find(order.begin(), order.end(), t.name) == order.end()) order.push_back(t.name);
            if (queries && t.gpuMs >= 0.0) gpu[t.name].push_back(t.gpuMs);  // results arrive a frame or more later
            else wall[t.name].push_back(t.cpuMs);
        }
        if (!queries) frames.push_back(ms);
    }
    // The player's frame: batches of `frames` frames back to back without timing (CPU and GPU overlap as in the game's
    // loop), one glFinish after each batch; the batch's wall time over its frames, and the CPU's share of it.
    std::vector<double> freeFrames, freeCpu;
    for (int batch = 0; batch < kFreeRunningBatches; ++batch) {
        std::fprintf(stderr, "\r[%s] free-running %d/%d   ", label.c_str(), batch + 1, kFreeRunningBatches);
        frame.timing = render::TimingMode::Off;
        gl::finish();
        double cpu = 0.0;
        const auto start = std::chrono::steady_clock::now();
        for (int i = 0; i < options.frames; ++i) {
            frame.time = static_cast<float>(total + batch * options.frames + i) / 60.0f;
            if (options.rebuildEnvironment) renderer->scene().invalidateEnvironment();
            const auto submitted = std::chrono::steady_clock::now();
            renderer->render(frame);
            cpu += millisecondsSince(submitted);
        }
        gl::finish();
        freeFrames.push_back(millisecondsSince(start) / options.frames);
        freeCpu.push_back(cpu / options.frames);
    }
    std::fprintf(stderr, "\r%*s\r", 60, "");
    RunResult result{label, order, {}, {}, stats(frames), stats(submits), stats(freeFrames), stats(freeCpu), stats(worlds), stats(poses), stats(animates), stats(jointSteps),
                     stats(boundSteps), renderer->frame().counters(), renderer->scene().objects().size(), renderer->lightReport(true)};
    for (const auto& name : order) {
        result.wall.push_back(stats(wall[name]));
        result.gpu.push_back(stats(gpu[name]));
    }
    return result;
}

// --load: import and scene load times.
int measureLoad(tools::Headless& headless, const Options& o, const Logger& logger) {
    const std::string path = headless.library->roots().resolve(o.scene);
    std::vector<double> imports, loads;
    std::size_t triangles = 0, meshes = 0, materials = 0, nodes = 0;
    if (describe::isModelPath(path)) {
        for (int i = 0; i < o.frames; ++i) {
            std::fprintf(stderr, "\r[import] %d/%d", i + 1, o.frames);
            const auto start = std::chrono::steady_clock::now();
            auto model = asset::importModel(path, {.roots = &headless.library->roots()});
            imports.push_back(millisecondsSince(start));
            if (!model) return std::fprintf(stderr, "%s", model.diagnostics().str().c_str()), 1;
            triangles = meshes = 0;
            for (const asset::ModelNode& n : model->nodes)
                for (int m : n.meshes) triangles += model->meshes[static_cast<std::size_t>(m)].indices.size() / 3, ++meshes;
            materials = model->pbrMaterials.size();
            nodes = model->nodes.size();
        }
    }
    double first = 0.0;
    for (int i = 0; i <= o.frames; ++i) {
        std::fprintf(stderr, "\r[load] %d/%d   ", i + 1, o.frames + 1);
        const auto start = std::chrono::steady_clock::now();
        auto renderer = render::Renderer::create(*headless.library, *headless.state, o.scene, logger);
        gl::finish();
        const double ms = millisecondsSince(start);
        if (!renderer) return std::fprintf(stderr, "%s", renderer.diagnostics().str().c_str()), 1;
        if (i == 0) first = ms;
        else loads.push_back(ms);
    }
    std::fprintf(stderr, "\r%*s\r", 40, "");
    const Stats imported = stats(imports), loaded = stats(loads);
    std::printf("device: %s | %s\nmodel: %s: %zu triangles in %zu mesh instances, %zu nodes, %zu materials\n", headless.device.renderer.c_str(),
                headless.device.version.c_str(), o.scene.c_str(), triangles, meshes, nodes, materials);
    if (!imports.empty()) std::printf("  import (asset::importModel)        %9.1f ms   (%.1f..%.1f)\n", imported.median, imported.min, imported.max);
    std::printf("  first load (+ program compiles)    %9.1f ms\n", first);
    std::printf("  load (import, materials, upload)   %9.1f ms   (%.1f..%.1f)\n", loaded.median, loaded.min, loaded.max);
    if (!o.json.empty()) {
        const nlohmann::json out = {{"device", headless.device.renderer}, {"vendor", headless.device.vendor}, {"version", headless.device.version},
                                    {"scene", o.scene}, {"load", {{"triangles", triangles}, {"mesh_instances", meshes}, {"nodes", nodes},
                                                                  {"materials", materials}, {"import_ms", imported.median},
                                                                  {"first_load_ms", first}, {"load_ms", loaded.median}, {"repeats", o.frames}}}};
        if (!writeFileAtomically(o.json, out.dump(2))) std::fprintf(stderr, "bench: cannot write %s\n", o.json.c_str());
    }
    return headless.debug->errorCount() > 0 ? 1 : 0;
}

// True (after printing them) when GL error or undefined-behaviour messages were logged since the last call.
bool glMessagesFailed(tools::Headless& headless, const std::string& label) {
    if (headless.debug->errorCount() == 0) return false;
    std::fprintf(stderr, "bench: %d GL error or undefined-behaviour message(s) during %s; no results reported:\n", headless.debug->errorCount(),
                 label.c_str());
    for (const std::string& e : headless.debug->errors()) std::fprintf(stderr, "  %s\n", e.c_str());
    headless.debug->clearErrors();
    return true;
}

// --check-rebuilds N: the scene's renderer built, drawn (the warm-up frames and one more) and destroyed N + 1
// times in one context; every later renderer's last frame must be bit-identical to the first's, its light report
// the same, and no GL error or undefined behaviour logged. Exit 0 when so, 2 when not. Drivers that give deleted
// GL names to new objects (NVIDIA) are where this can fail (issue #33).
int checkRebuilds(tools::Headless& headless, const Options& o, const Logger& logger) {
    std::printf("device: %s | %s\nscene: %s at %dx%d, %d renderers one after another, %d frames each\n", headless.device.renderer.c_str(),
                headless.device.version.c_str(), o.scene.c_str(), o.width, o.height, o.rebuilds + 1, o.warmup + 1);
    asset::ImageData first;
    std::string firstLights;
    int failures = 0;
    for (int i = 0; i <= o.rebuilds; ++i) {
        Options options = o;
        auto renderer = makeRenderer(*headless.library, *headless.state, options, o.sets, logger);
        if (!renderer) return 1;
        render::FrameSettings frame{options.width, options.height};
        for (int f = 0; f <= options.warmup; ++f) {
            frame.time = static_cast<float>(f) / 60.0f;
            renderer->render(frame);
        }
        const asset::ImageData image = renderer->readOutput();
        const std::string lights = renderer->lightReport(true).str();
        const std::string label = "renderer " + std::to_string(i + 1);
        failures += glMessagesFailed(headless, label) ? 1 : 0;
        if (i == 0) {
            first = image;
            firstLights = lights;
            std::printf("  %s: %s\n", label.c_str(), lights.c_str());
            continue;
        }
        const tools::CompareResult c = tools::compareImages(first, image, 0);  // tolerance 0: bit for bit
        const bool same = c.passes(1.0) && lights == firstLights;
        std::printf("  %s: %s", label.c_str(), same ? "bit-identical to renderer 1" : "DIFFERS from renderer 1");
        if (!c.passes(1.0)) std::printf(" (%s)", c.str().c_str());
        if (lights != firstLights) std::printf("; lights: %s", lights.c_str());
        std::printf("\n");
        failures += same ? 0 : 1;
    }
    std::printf("%s\n", failures == 0 ? "rebuilds: all identical, no GL message" : "rebuilds: FAILED");
    return failures == 0 ? 0 : 2;
}

}  // namespace

int main(int argc, char** argv) {
    Options o;
    std::string root, backendName = "auto";
    std::vector<std::string> allowed;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
        auto keyValue = [](const std::string& s) {
            const auto eq = s.find('=');
            return std::make_pair(s.substr(0, eq), eq == std::string::npos ? std::string() : s.substr(eq + 1));
        };
        if (a == "--size") {
            if (!tools::parseSize(next(), o.width, o.height)) return 2;
        } else if (a == "--warmup") o.warmup = std::atoi(next().c_str());
        else if (a == "--frames") o.frames = std::max(1, std::atoi(next().c_str()));
        else if (a == "--set") o.sets.push_back(keyValue(next()));
        else if (a == "--compare") {
            auto [k, v] = keyValue(next());
            o.compareKey = k;
            std::size_t s = 0;
            while (s <= v.size()) {
                const auto c = v.find(',', s);
                o.compareValues.push_back(v.substr(s, c - s));
                if (c == std::string::npos) break;
                s = c + 1;
            }
        } else if (a == "--json") o.json = next();
        else if (a == "--load") o.load = true;
        else if (a == "--check-rebuilds") o.rebuilds = std::max(1, std::atoi(next().c_str()));
        else if (a == "--backend") backendName = next();
        else if (a == "--root") root = next();
        else if (a == "--allow-root") allowed.push_back(next());
        else if (!a.empty() && a[0] != '-' && o.scene.empty()) o.scene = a;
        else {
            std::fprintf(stderr, "usage: bench SCENE [--size WxH] [--warmup N] [--frames M] [--set K=V]... [--compare K=V1,V2] [--json F] [--check-rebuilds N]\n");
            return 2;
        }
    }
    if (o.scene.empty()) return 2;
    const auto roots = tools::findRoots(root, allowed, {o.scene});
    const auto backend = platform::parseBackend(backendName);
    if (!roots || !backend) return 2;
    Logger logger;
    logger.setMinimum(LogLevel::Warning);
    auto headless = tools::startHeadless(*backend, *roots, logger);
    if (!headless) {
        std::fprintf(stderr, "%s", headless.diagnostics().str().c_str());
        return 1;
    }
    if (o.load) return measureLoad(*headless, o, logger);
    if (o.rebuilds > 0) return checkRebuilds(*headless, o, logger);
    std::vector<RunResult> results;
    if (o.compareValues.empty()) o.compareValues.push_back("");
    // Every configuration in a renderer of its own, each built after the last was destroyed (no priming run:
    // the "slow first run" it was added against was the only run that drew right, issue #33).
    for (const std::string& value : o.compareValues) {
        auto sets = o.sets;
        if (!o.compareKey.empty()) sets.emplace_back(o.compareKey, value);
        const std::string label = o.compareKey.empty() ? "run" : o.compareKey + "=" + value;
        auto r = run(*headless->library, *headless->state, o, sets, label, logger);
        if (!r) return 1;
        // A frame drawn through a GL error or undefined behaviour measures something else: no table at all.
        if (glMessagesFailed(*headless, label)) return 2;
        results.push_back(*r);
    }
    std::printf("device: %s | %s | %s (%s)\nscene: %s at %dx%d, %d warm-up + %d measured frames (wall with glFinish per pass; GPU from GL_TIME_ELAPSED%s)%s\n",
                headless->device.vendor.c_str(), headless->device.renderer.c_str(), headless->device.version.c_str(),
                headless->context->description().c_str(), o.scene.c_str(), o.width, o.height, o.warmup, o.frames,
                headless->device.llvmpipe ? ", meaningless on llvmpipe" : "", "");
    nlohmann::json out = {{"device", headless->device.renderer}, {"vendor", headless->device.vendor}, {"version", headless->device.version},
                          {"scene", o.scene}, {"width", o.width}, {"height", o.height}, {"frames", o.frames}, {"runs", nlohmann::json::array()}};
    for (const RunResult& r : results) {
        std::printf("\n%-28s %12s %18s %12s\n", r.label.c_str(), "wall ms", "(min..max)", "GPU ms");
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   the player's frame: %d frames back to back, one glFinish (median of %d runs)\n", "free-running frame",
                    r.freeFrame.median, r.freeFrame.min, r.freeFrame.max, o.frames, kFreeRunningBatches);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   of it, the CPU inside Renderer::render\n", "  CPU frame", r.freeCpu.median, r.freeCpu.min, r.freeCpu.max);
        nlohmann::json passes = nlohmann::json::array();
        for (std::size_t i = 0; i < r.passes.size(); ++i) {
            std::printf("  %-26s %12.3f   (%6.3f..%7.3f) %12.3f\n", r.passes[i].c_str(), r.wall[i].median, r.wall[i].min, r.wall[i].max, r.gpu[i].median);
            passes.push_back({{"pass", r.passes[i]}, {"wall_ms", r.wall[i].median}, {"wall_min_ms", r.wall[i].min}, {"wall_max_ms", r.wall[i].max},
                              {"gpu_ms", r.gpu[i].median}});
        }
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   glFinish around every pass (the passes' sum and their waits)\n", "frame, timed", r.frame.median, r.frame.min,
                    r.frame.max);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   time inside Renderer::render, no glFinish\n", "CPU submission", r.submit.median, r.submit.min,
                    r.submit.max);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   of it: culling, sorting, batching, object blocks\n", "  render world", r.world.median, r.world.min,
                    r.world.max);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   of it: posing models (animation, joint matrices, morph weights, bounds)\n", "  posing", r.pose.median,
                    r.pose.min, r.pose.max);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   of posing: animation sampling and node transforms\n", "    animation", r.animate.median, r.animate.min, r.animate.max);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   of posing: joint matrices, active morph targets, part transforms\n", "    joints", r.joints.median,
                    r.joints.min, r.joints.max);
        std::printf("  %-26s %12.3f   (%6.3f..%7.3f)   of posing: bounds that follow the pose\n", "    bounds", r.bounds.median, r.bounds.min, r.bounds.max);
        std::printf("  %s\n", r.lights.str().c_str());
        std::printf("  %zu objects:\n", r.objects);
        nlohmann::json counters = nlohmann::json::array();
        for (const auto& c : r.counters) {
            std::printf("    %-24s %7d wanted %7d culled %7d drawn in %6d draws, %lld triangles\n", c.pass.c_str(), c.candidates, c.culled, c.drawn, c.draws,
                        c.triangles);
            counters.push_back({{"pass", c.pass}, {"wanted", c.candidates}, {"culled", c.culled}, {"drawn", c.drawn}, {"draws", c.draws}, {"triangles", c.triangles}});
        }
        const nlohmann::json lights = {{"lights", r.lights.lights}, {"clustered", r.lights.clustered}, {"listed", r.lights.clusters.listed},
                                       {"most_in_cluster", r.lights.clusters.maxInCluster}, {"overflowing", r.lights.clusters.overflowing},
                                       {"shadowed", r.lights.shadowed}, {"over_budget", r.lights.overBudget}};
        out["runs"].push_back({{"label", r.label}, {"free_frame_ms", r.freeFrame.median}, {"free_cpu_ms", r.freeCpu.median}, {"frame_ms", r.frame.median}, {"submit_ms", r.submit.median}, {"world_ms", r.world.median}, {"pose_ms", r.pose.median},
                               {"pose_animation_ms", r.animate.median}, {"pose_joints_ms", r.joints.median}, {"pose_bounds_ms", r.bounds.median}, {"objects", r.objects},
                               {"counters", counters}, {"lighting", lights}, {"passes", passes}});
    }
    if (results.size() > 1) {
        std::printf("\nratios against %s (free-running frame, timed frame, and per pass where both ran it):\n", results.front().label.c_str());
        for (const RunResult& r : results) {
            std::printf("  %-28s free-running %.3fx | frame %.3fx", r.label.c_str(), r.freeFrame.median / std::max(1e-9, results.front().freeFrame.median),
                        r.frame.median / std::max(1e-9, results.front().frame.median));
            for (std::size_t i = 0; i < r.passes.size(); ++i)
                for (std::size_t j = 0; j < results.front().passes.size(); ++j)
                    if (r.passes[i] == results.front().passes[j] && results.front().wall[j].median > 0.05)
                        std::printf(" | %s %.3fx", r.passes[i].c_str(), r.wall[i].median / results.front().wall[j].median);
            std::printf("\n");
        }
    }
    if (!o.json.empty()) {
        if (!writeFileAtomically(o.json, out.dump(2))) std::fprintf(stderr, "bench: cannot write %s\n", o.json.c_str());
    }
    return headless->debug->errorCount() > 0 ? 1 : 0;
}
