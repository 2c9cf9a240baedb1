#include <fstream>
// Tests declared in effect descriptors (`tests:`), discovered from data/effects and tests/data/effects and
// rendered headless for every permutation of the effect's axes within its variant budget, against
// tests/golden/descriptors/ (TESSERA_UPDATE_GOLDENS=1 rewrites them: look at every image). Also the parts of
// issue #9 that need GL: the program-binary cache, the variant budget and log, abstract effects, and the
// --json output of tools/validate.
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "gl_fixture.hpp"
#include "tessera/core/text.hpp"
#include "tessera/describe/effect_parser.hpp"
#include "tessera/effect/program_cache.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

struct DescriptorCase {
    std::string effect;  // project-relative path
    describe::EffectDesc desc;
    describe::DescriptorTest test;
    std::vector<describe::Define> permutation;
    std::string golden;  // name under tests/golden/, without .png
    std::string label;   // gtest-safe
};

// What gtest prints for a case (instead of its bytes).
void PrintTo(const DescriptorCase& c, std::ostream* out) { *out << c.effect << " test '" << c.test.name << "' -> " << c.golden; }

// "false"/"true", an enum's value name, or an int axis's number: how a material file names the value.
std::string valueName(const describe::AxisDesc& axis, const std::string& defineValue) {
    for (std::size_t i = 0; i < axis.values.size(); ++i)
        if (axis.defineValue(i) == defineValue) return axis.values[i];
    return defineValue;
}

std::string permutationSuffix(const describe::EffectDesc& desc, const std::vector<describe::Define>& permutation) {
    std::string out;
    for (const describe::Define& d : permutation)
        if (const describe::AxisDesc* axis = desc.axis(d.name)) out += "." + d.name + "-" + valueName(*axis, d.value);
    return out;
}

std::string goldenName(const std::string& effectPath, const describe::DescriptorTest& t, const std::string& suffix) {
    if (!t.expected.empty()) {
        std::string name = t.expected;
        if (startsWith(name, "tests/golden/")) name = name.substr(13);
        if (endsWith(name, ".png")) name.resize(name.size() - 4);
        return name + suffix;
    }
    std::string stem = fs::path(effectPath).filename().string();
    stem = stem.substr(0, stem.find('.'));
    // An effect in a subfolder (data/effects/debug/wireframe) is named with it: debug_wireframe.
    if (const std::string parent = fs::path(effectPath).parent_path().filename().string(); parent != "effects") stem = parent + "_" + stem;
    return "descriptors/" + stem + "." + t.name + suffix;
}

std::vector<DescriptorCase> discoverCases() {
    std::vector<DescriptorCase> out;
    auto roots = asset::AssetRoots::discover(fs::current_path().string());
    if (!roots) return out;
    for (const char* folder : {"data/effects", "tests/data/effects"}) {
        std::vector<std::string> files;
        const fs::path root = roots->resolve(folder);
        for (const auto& entry : fs::recursive_directory_iterator(root))
            if (endsWith(entry.path().string(), ".effect.yaml") || endsWith(entry.path().string(), ".effect.json"))
                files.push_back(std::string(folder) + "/" + fs::relative(entry.path(), root).generic_string());
        std::sort(files.begin(), files.end());
        for (const std::string& file : files) {
            auto desc = describe::loadEffect(file, *roots);
            if (!desc || desc->abstract || desc->tests.empty()) continue;  // broken files fail in their own tests
            const std::size_t budget = desc->variantBudget > 0 ? static_cast<std::size_t>(desc->variantBudget) : SIZE_MAX;
            for (const describe::DescriptorTest& t : desc->tests)
                for (const auto& permutation : describe::axisPermutations(*desc, budget)) {
                    DescriptorCase c{file, *desc, t, permutation, goldenName(file, t, permutationSuffix(*desc, permutation)), {}};
                    for (char ch : c.golden.substr(c.golden.find('/') + 1)) c.label += std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                    out.push_back(std::move(c));
                }
        }
    }
    return out;
}

// The case as files a scene loads: a material with the test's values and the permutation's axis values,
// a plain pipeline (shadows, opaque queue into an 8-bit target) and a scene with one object and one sun.
std::string writeCaseScene(const DescriptorCase& c, const fs::path& folder, const std::string& parameterOverride = {}) {
    fs::create_directories(folder);
    nlohmann::json axes = nlohmann::json::object();
    for (const describe::Define& d : c.permutation)
        if (const describe::AxisDesc* axis = c.desc.axis(d.name)) {
            const std::string name = valueName(*axis, d.value);
            axes[d.name] = axis->type == describe::AxisType::Bool ? nlohmann::json(name == "true") : nlohmann::json(name);
        }
    const std::string parameters = parameterOverride.empty() ? (c.test.parameters.empty() ? "{}" : c.test.parameters) : parameterOverride;
    const std::string material = R"({"schema": "material/1", "effect": ")" + c.effect + R"(", "parameters": )" + parameters +
                                 R"(, "axes": )" + axes.dump() + "}";
    const std::string pipeline = R"({"schema": "pipeline/1", "targets": {"color": {"format": "rgba8", "depth": true}},
        "passes": [{"type": "shadows"}, {"type": "scene", "queue": "opaque", "target": "color", "clear": [0.1, 0.1, 0.12, 1]}],
        "output": "color"})";
    const std::string camera = c.test.camera.empty() ? R"({"position": [0, 0.5, 3], "target": [0, 0, 0], "fov": 45})" : c.test.camera;
    const std::string scene = R"({"schema": "scene/1", "pipeline": ")" + (folder / "test.pipeline.json").string() + R"(", "camera": )" + camera +
                              R"(, "ambient": [0.08, 0.08, 0.1], "lights": [{"name": "sun", "type": "directional", "direction": [-0.5, -0.8, -0.6],
        "color": [1, 0.96, 0.9], "power": 2.5, "shadow": {"size": 256, "depth_bias": 0.01}}],
        "objects": [{"name": "subject", "mesh": )" + c.test.mesh + R"(, "material": ")" + (folder / "test.material.json").string() + R"("}]})";
    EXPECT_TRUE(writeFileAtomically((folder / "test.material.json").string(), material));
    EXPECT_TRUE(writeFileAtomically((folder / "test.pipeline.json").string(), pipeline));
    EXPECT_TRUE(writeFileAtomically((folder / "test.scene.json").string(), scene));
    return (folder / "test.scene.json").string();
}

fs::path scratch(const std::string& name) { return fs::path(::testing::TempDir()) / "tessera_descriptor_tests" / name; }

class DescriptorGolden : public GlTest, public ::testing::WithParamInterface<DescriptorCase> {};

TEST_P(DescriptorGolden, MatchesGolden) {
    const DescriptorCase& c = GetParam();
    SCOPED_TRACE(c.effect + " test '" + c.test.name + "' (declared at " + c.test.pos.str() + ")");
    const std::string scene = writeCaseScene(c, scratch(c.label));
    const asset::ImageData image = renderScene(scene, c.test.width, c.test.height);
    ASSERT_EQ(image.width, c.test.width);
    expectMatchesGolden(image, c.golden, c.test.tolerance, c.test.minMatching);
    // Control: the same case seen from a camera moved 2 cm must not pass.
    const asset::ImageData moved =
        renderScene(scene, c.test.width, c.test.height, 0.0f, [](render::Renderer& r) { editCamera(r, [&](describe::Camera& c) { c.position += glm::vec3(0.02f, 0.02f, 0.0f); }); },
                    true);
    expectRejectedByGolden(moved, c.golden, c.test.tolerance, c.test.minMatching);
}

INSTANTIATE_TEST_SUITE_P(Descriptors, DescriptorGolden, ::testing::ValuesIn(discoverCases()),
                         [](const ::testing::TestParamInfo<DescriptorCase>& info) { return info.param.label; });

class DescriptorTestSuite : public GlTest {};

TEST_F(DescriptorTestSuite, LitDeclaresTestsForEveryPermutationWithinBudget) {
    const auto cases = discoverCases();
    std::set<std::string> goldens;
    for (const DescriptorCase& c : cases)
        if (c.effect == "data/effects/lit.effect.yaml") goldens.insert(c.golden);
    // Two tests times the three DEBUG_VIEW permutations (budget 4).
    EXPECT_EQ(goldens, (std::set<std::string>{"descriptors/lit.sphere.DEBUG_VIEW-shaded", "descriptors/lit.sphere.DEBUG_VIEW-normal",
                                              "descriptors/lit.sphere.DEBUG_VIEW-uv", "descriptors/lit.brick_box.DEBUG_VIEW-shaded",
                                              "descriptors/lit.brick_box.DEBUG_VIEW-normal", "descriptors/lit.brick_box.DEBUG_VIEW-uv"}));
}

// The comparison a declared test makes must be able to fail: a visibly different material does not pass
// against the golden of the original, while a re-render of the original does.
TEST_F(DescriptorTestSuite, PerturbedRenderFailsItsGolden) {
    const auto cases = discoverCases();
    const auto it = std::find_if(cases.begin(), cases.end(), [](const DescriptorCase& c) { return c.golden == "descriptors/lit.sphere.DEBUG_VIEW-shaded"; });
    ASSERT_NE(it, cases.end());
    auto golden = asset::loadImage((fs::current_path() / "tests" / "golden" / (it->golden + ".png")).string(), 4);
    ASSERT_TRUE(golden) << golden.diagnostics().str();
    const auto same = renderScene(writeCaseScene(*it, scratch("same")), it->test.width, it->test.height);
    EXPECT_TRUE(tools::compareImages(*golden, same, it->test.tolerance).passes(it->test.minMatching));
    const std::string perturbed = R"({"diffuseColor": [0.83, 0.35, 0.2], "specularPower": 48.0, "smoothness": 0.6})";  // 2% less red
    const auto other = renderScene(writeCaseScene(*it, scratch("perturbed"), perturbed), it->test.width, it->test.height);
    const tools::CompareResult r = tools::compareImages(*golden, other, it->test.tolerance);
    EXPECT_FALSE(r.passes(it->test.minMatching)) << r.str();
}

std::unique_ptr<effect::Library> libraryWithCache(effect::ProgramCache* cache, const asset::AssetRoots& roots, const describe::Capabilities& capabilities) {
    auto lib = std::make_unique<effect::Library>(roots, capabilities);
    lib->setProgramCache(cache);
    return lib;
}

class ProgramCacheGl : public GlTest {};

TEST_F(ProgramCacheGl, SecondLoadLinksFromBinariesAndRendersTheSame) {
    const fs::path dir = scratch("program_cache_same");
    fs::remove_all(dir);
    auto first = effect::ProgramCache::forCurrentContext(dir.string());
    if (!first.enabled()) {
        // llvmpipe without Mesa's disk cache reports no binary formats: the cache must stay out of the way.
        EXPECT_NE(first.status().find("GL_NUM_PROGRAM_BINARY_FORMATS = 0"), std::string::npos) << first.status();
        auto lib = libraryWithCache(&first, roots(), effect::capabilitiesOf(headless().device));
        ASSERT_TRUE(lib->effect("data/effects/lit.effect.yaml").ok());
        EXPECT_FALSE(fs::exists(dir));
        return;  // the degraded path above is what this renderer can check
    }
    auto cold = libraryWithCache(&first, roots(), effect::capabilitiesOf(headless().device));
    auto coldRenderer = render::Renderer::create(*cold, state(), "data/scenes/first.scene.yaml", logger());
    ASSERT_TRUE(coldRenderer) << coldRenderer.diagnostics().str();
    std::size_t programs = 0;
    for (const auto& [path, fx] : cold->effects())
        for (const effect::VariantRecord& v : fx->variantLog()) {
            EXPECT_FALSE(v.fromCache) << path;
            ++programs;
        }
    EXPECT_GT(programs, 5u);
    EXPECT_EQ(first.stats().stores, static_cast<int>(programs));
    EXPECT_EQ(first.stats().hits, 0);

    auto second = effect::ProgramCache::forCurrentContext(dir.string());
    auto warm = libraryWithCache(&second, roots(), effect::capabilitiesOf(headless().device));
    auto warmRenderer = render::Renderer::create(*warm, state(), "data/scenes/first.scene.yaml", logger());
    ASSERT_TRUE(warmRenderer) << warmRenderer.diagnostics().str();
    for (const auto& [path, fx] : warm->effects())
        for (const effect::VariantRecord& v : fx->variantLog()) EXPECT_TRUE(v.fromCache) << path << " " << describe::passKey(v.pass);
    EXPECT_EQ(second.stats().hits, static_cast<int>(programs));
    EXPECT_EQ(second.stats().stores, 0);

    render::FrameSettings frame{96, 64};
    (*coldRenderer)->render(frame);
    const auto a = (*coldRenderer)->readOutput();
    (*warmRenderer)->render(frame);
    const auto b = (*warmRenderer)->readOutput();
    const tools::CompareResult r = tools::compareImages(a, b, 0);
    EXPECT_TRUE(r.passes(1.0)) << r.str();
}

// An effect outside the project (absolute paths), so the test can edit its shader like a hot reload does.
struct TempEffect {
    fs::path dir;
    std::string effect, fragment;
    void writeFragment(const std::string& body) const { EXPECT_TRUE(writeFileAtomically(fragment, "out vec4 fragColor;\nvoid main() { " + body + " }\n")); }
};

TempEffect makeTempEffect(const std::string& name, const std::string& extra) {
    TempEffect t{scratch(name), {}, {}};
    fs::remove_all(t.dir);
    fs::create_directories(t.dir);
    t.effect = (t.dir / "temp.effect.yaml").string();
    t.fragment = (t.dir / "temp.frag").string();
    t.writeFragment("fragColor = vec4(1.0);");
    EXPECT_TRUE(writeFileAtomically(t.effect, "schema: effect/1\nstages: {vertex: shaders/surface/lit.vert, fragment: " + t.fragment + "}\n" +
                                                  "passes: {shadow: false}\n" + extra));
    return t;
}

TEST_F(ProgramCacheGl, EditedSourceMissesTheCacheAndCorruptFilesAreRebuilt) {
    fs::remove_all(scratch("program_cache_edit"));
    auto cache = effect::ProgramCache::forCurrentContext(scratch("program_cache_edit").string());
    if (!cache.enabled()) {
        // A renderer without binary formats: the cache must say why and stay out of the way (checked above too).
        EXPECT_NE(cache.status().find("GL_NUM_PROGRAM_BINARY_FORMATS = 0"), std::string::npos) << cache.status();
        return;
    }
    const TempEffect t = makeTempEffect("program_cache_edit_fx", "");
    auto lib = libraryWithCache(&cache, roots(), describe::Capabilities{});
    auto fx = lib->effect(t.effect);
    ASSERT_TRUE(fx) << fx.diagnostics().str();
    Diagnostics ignored;
    const std::string key = (*fx)->program(describe::PassKind::Forward, {}, ignored)->cacheKey;
    EXPECT_TRUE(fs::exists(cache.pathFor(key)));
    // A hot reload of the unchanged file hits; an edited fragment stage gets a new key and compiles.
    EXPECT_FALSE(lib->reloadEffect(t.effect).hasErrors());
    EXPECT_TRUE((*fx)->variantLog().back().fromCache);
    t.writeFragment("fragColor = vec4(0.5);");
    EXPECT_FALSE(lib->reloadEffect(t.effect).hasErrors());
    EXPECT_FALSE((*fx)->variantLog().back().fromCache);
    Diagnostics d;
    const std::string editedKey = (*fx)->program(describe::PassKind::Forward, {}, d)->cacheKey;
    EXPECT_NE(editedKey, key);
    // A damaged file is refused (by the checksum or by the driver), removed, and the program compiled again.
    ASSERT_TRUE(writeFileAtomically(cache.pathFor(editedKey), std::string(64, 'x')));
    const int rejectedBefore = cache.stats().rejected;
    EXPECT_FALSE(lib->reloadEffect(t.effect).hasErrors());
    EXPECT_FALSE((*fx)->variantLog().back().fromCache);
    EXPECT_EQ(cache.stats().rejected, rejectedBefore + 1);
    EXPECT_TRUE(fs::exists(cache.pathFor(editedKey)));  // rewritten by the rebuild
}

TEST_F(DescriptorTestSuite, VariantBudgetIsEnforcedAndTheLogListsWhatWasCompiled) {
    const TempEffect t = makeTempEffect("budget", "axes: {A: {type: bool}, B: {type: bool}}\nvariant_budget: 2\n");
    t.writeFragment("fragColor = vec4(float(A), float(B), 0.0, 1.0);");
    auto lib = freshLibrary();
    auto fx = lib->effect(t.effect);
    ASSERT_TRUE(fx) << fx.diagnostics().str();
    EXPECT_TRUE(fx.diagnostics().contains("warning: the axes make 4 permutations but variant_budget is 2")) << fx.diagnostics().str();
    Diagnostics d;
    EXPECT_NE((*fx)->program(describe::PassKind::Forward, {{"A", "1", {}}}, d), nullptr) << d.str();
    EXPECT_NE((*fx)->program(describe::PassKind::Forward, {{"B", "0", {}}, {"A", "1", {}}}, d), nullptr);  // the same permutation
    EXPECT_FALSE(d.hasErrors()) << d.str();
    EXPECT_EQ((*fx)->permutationCount(), 2u);
    EXPECT_EQ((*fx)->program(describe::PassKind::Forward, {{"B", "1", {}}}, d), nullptr);
    ASSERT_TRUE(d.hasErrors());
    EXPECT_TRUE(d.contains(":5:17: error: '" + t.effect + "' would compile permutation 'A=0|B=1', one more than its variant_budget of 2 "
                           "(already compiled: A=0|B=0; A=1|B=0)"))
        << d.str();
    const auto& log = (*fx)->variantLog();
    ASSERT_EQ(log.size(), 2u);
    EXPECT_EQ(log[0].switches.size(), 2u);
    EXPECT_EQ(log[1].switches[0].name + "=" + log[1].switches[0].value, "A=1");
    EXPECT_GE(log[1].milliseconds, 0.0);
}

TEST_F(DescriptorTestSuite, AbstractEffectIsNeverCompiled) {
    auto lib = freshLibrary();
    auto fx = lib->effect("tests/data/schema/good/abstract.effect.yaml");
    ASSERT_FALSE(fx);
    EXPECT_EQ(fx.diagnostics().items().front().str(),
              "tests/data/schema/good/abstract.effect.yaml:1:1: error: 'tests/data/schema/good/abstract.effect.yaml' is abstract (a base for "
              "'extends:'): it is never compiled on its own");
    EXPECT_EQ(lib->effects().size(), 0u);
}

// Runs a shell command; its exit status and everything it printed on stdout.
std::pair<int, std::string> runCommand(const std::string& command) {
    FILE* pipe = popen(command.c_str(), "r");
    if (!pipe) return {-1, ""};
    std::string out;
    char buffer[4096];
    while (const std::size_t n = std::fread(buffer, 1, sizeof buffer, pipe)) out.append(buffer, n);
    return {pclose(pipe) >> 8, out};
}

// tools/validate --json carries the inherited-from positions of a diagnostic (issue #9, item 5).
TEST_F(DescriptorTestSuite, ValidateJsonReportsProvenance) {
    const std::string command = std::string(TESSERA_VALIDATE_BINARY) + " --json --backend " + (std::getenv("TESSERA_BACKEND") ? std::getenv("TESSERA_BACKEND") : "osmesa") +
                                " tests/data/schema/inherit/child.material.yaml 2>/dev/null";
    const auto [rc, out] = runCommand(command);
    EXPECT_EQ(rc, 1) << out;  // the file has an error
    const auto report = nlohmann::json::parse(out, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << out;
    ASSERT_GE(report["diagnostics"].size(), 1u) << out;
    const auto& first = report["diagnostics"][0];
    EXPECT_EQ(first["file"], "tests/data/schema/inherit/child.material.yaml");
    EXPECT_EQ(first["line"], 4);
    ASSERT_EQ(first["inherited_from"].size(), 1u) << out;
    EXPECT_EQ(first["inherited_from"][0]["file"], "tests/data/schema/inherit/base.material.yaml");
    EXPECT_EQ(first["inherited_from"][0]["line"], 5);
    EXPECT_EQ(first["inherited_from"][0]["column"], 3);
}

// A message quoting bytes that are not UTF-8 (issue #20): --json replaces them instead of aborting.
TEST_F(DescriptorTestSuite, ValidateJsonSurvivesKeysThatAreNotUtf8) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_validate_utf8";
    std::filesystem::create_directories(folder);
    const std::string file = (folder / "latin1.material.yaml").string();
    std::ofstream(file) << "schema: material/1\neffect: data/effects/lit.effect.yaml\nparameters:\n  sm\xf6othness: 0.5\n";
    const std::string command = std::string(TESSERA_VALIDATE_BINARY) + " --json --backend " +
                                (std::getenv("TESSERA_BACKEND") ? std::getenv("TESSERA_BACKEND") : "osmesa") + " '" + file + "' 2>/dev/null";
    const auto [rc, out] = runCommand(command);
    EXPECT_EQ(rc, 1) << out;  // an error (the unknown parameter), not an abort (134)
    const auto report = nlohmann::json::parse(out, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << out;
    ASSERT_GE(report["diagnostics"].size(), 1u) << out;
    EXPECT_EQ(report["diagnostics"][0]["line"], 4) << out;
}

// render --werror (issue #20): a scene that loads with a warning renders without it, and fails with it, writing nothing.
TEST_F(DescriptorTestSuite, RenderWerrorFailsOnAWarningAndWritesNothing) {
    const std::filesystem::path folder = std::filesystem::path(::testing::TempDir()) / "tessera_render_werror";
    std::filesystem::create_directories(folder);
    const std::string scene = (folder / "legacy_bias.scene.yaml").string();
    std::ofstream(scene) << "schema: scene/1\npipeline: tests/data/pipelines/hdr.pipeline.yaml\n"
                            "lights:\n  - {type: point, position: [0, 2, 0], range: 6, shadow: {bias: 0.002}}\n"
                            "objects:\n  - {name: floor, mesh: {type: box, size: [4, 0.2, 4]}, material: tests/data/materials/matte.material.yaml}\n";
    const std::string backend = std::getenv("TESSERA_BACKEND") ? std::getenv("TESSERA_BACKEND") : "osmesa";
    auto run = [&](const std::string& png, const std::string& extra) {
        std::filesystem::remove(png);
        // detect_leaks=0: the two unattributable 56-byte blocks of Mesa's EGL state (see ValidateWalksAFolder).
        const std::string command = "ASAN_OPTIONS=detect_leaks=0 " + std::string(TESSERA_RENDER_BINARY) + " '" + scene + "' --out '" + png + "' --size 32x18 --backend " + backend + extra + " 2>&1";
        return runCommand(command);
    };
    const std::string plain = (folder / "plain.png").string(), strict = (folder / "strict.png").string();
    const auto [rcPlain, outPlain] = run(plain, "");
    EXPECT_EQ(rcPlain, 0) << outPlain;
    EXPECT_NE(outPlain.find("warning"), std::string::npos) << outPlain;
    EXPECT_TRUE(std::filesystem::exists(plain));
    const auto [rcStrict, outStrict] = run(strict, " --werror");
    EXPECT_EQ(rcStrict, 1) << outStrict;
    EXPECT_NE(outStrict.find("--werror"), std::string::npos) << outStrict;
    EXPECT_FALSE(std::filesystem::exists(strict));
}

// validate FOLDER walks it (issue #20: it used to refuse a folder as "not a descriptor").
TEST_F(DescriptorTestSuite, ValidateWalksAFolder) {
    std::size_t materials = 0;
    for (const auto& e : std::filesystem::recursive_directory_iterator("data/materials"))
        materials += e.path().string().ends_with(".material.yaml");
    // Under ASan on EGL, compiling every material leaves two 56-byte blocks that LeakSanitizer cannot attribute
    // (a two-frame stack ending in JIT-like code, reachable only from the suppressed Mesa EGL state): leak
    // checking of this child is off so its exit code says what the walk found. The test process keeps it.
    const std::string command = "ASAN_OPTIONS=detect_leaks=0 " + std::string(TESSERA_VALIDATE_BINARY) + " --json --backend " +
                                (std::getenv("TESSERA_BACKEND") ? std::getenv("TESSERA_BACKEND") : "osmesa") + " data/materials 2>/dev/null";
    const auto [rc, out] = runCommand(command);
    EXPECT_EQ(rc, 0) << out;
    const auto report = nlohmann::json::parse(out, nullptr, false);
    ASSERT_FALSE(report.is_discarded()) << out;
    EXPECT_EQ(report["files"], materials) << "every material below the folder";
    EXPECT_EQ(report["errors"], 0);
}

}  // namespace
}  // namespace tessera::testing
