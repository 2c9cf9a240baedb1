#include "gl_fixture.hpp"

#include <cstdlib>

#include <unistd.h>

namespace tessera::testing {

namespace fs = std::filesystem;

void GlTest::SetUpTestSuite() {
    if (sHeadless) return;
    // CTest runs each GL test once per backend, possibly at the same time: give every process its own temp
    // folder so tests that write files (hot reload, generated textures, program caches) never share them.
    const fs::path scratch = fs::temp_directory_path() / ("tessera-gl-" + std::to_string(::getpid()));
    fs::create_directories(scratch);
    ::setenv("TMPDIR", scratch.c_str(), 1);
    ::setenv("TEST_TMPDIR", scratch.c_str(), 1);
    static std::string removeAtExit = scratch.string();
    std::atexit([] {
        std::error_code ignored;
        fs::remove_all(removeAtExit, ignored);
    });
    auto roots = asset::AssetRoots::discover(fs::current_path().string());
    ASSERT_TRUE(roots.has_value()) << "run the GL tests from the project root";
    // Allowed on purpose, as a user passes --allow-root: the files the tests write, and Debian's test models.
    roots->allow(scratch.string());
    roots->allow("/usr/share/assimp/models");
    auto backend = platform::Backend::OsMesa;
    if (const char* env = std::getenv("TESSERA_BACKEND"); env && *env) {
        auto parsed = platform::parseBackend(env);
        ASSERT_TRUE(parsed.has_value()) << "unknown TESSERA_BACKEND " << env;
        backend = *parsed;
    }
    auto started = tools::startHeadless(backend, *roots, sLogger);
    ASSERT_TRUE(started.ok()) << started.diagnostics().str();
    sHeadless = new tools::Headless(started.take());
}

void GlTest::TearDownTestSuite() {
    // The context lives for the whole process: creating one per suite costs ~20 ms and LLVM JIT warm-up.
}

void GlTest::SetUp() {
    ASSERT_TRUE(sHeadless) << "no headless context";
    sHeadless->context->makeCurrent();
    sHeadless->debug->clearErrors();
    sHeadless->debug->setExpectingCompileErrors(false);
}

void GlTest::TearDown() {
    if (!sHeadless) return;
    glFinish();
    EXPECT_EQ(sHeadless->debug->errorCount(), 0) << "GL error messages:\n"
                                                 << [&] {
                                                        std::string all;
                                                        for (const auto& e : sHeadless->debug->errors()) all += "  " + e + "\n";
                                                        return all;
                                                    }();
}

std::unique_ptr<effect::Library> GlTest::freshLibrary() {
    return std::make_unique<effect::Library>(sHeadless->library->roots(), effect::capabilitiesOf(sHeadless->device));
}

asset::ImageData GlTest::renderScene(const std::string& scene, int width, int height, float time,
                                     const std::function<void(render::Renderer&)>& tweak, bool reuseLibrary) {
    if (!reuseLibrary || !sLastLibrary) sLastLibrary = freshLibrary();
    effect::Library* lib = sLastLibrary.get();
    auto renderer = render::Renderer::create(*lib, state(), scene, sLogger);
    EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    if (!renderer) return {};
    if (tweak) tweak(**renderer);
    render::FrameSettings frame;
    frame.width = width;
    frame.height = height;
    frame.time = time;
    (*renderer)->render(frame);
    return (*renderer)->readOutput();
}

std::vector<float> GlTest::renderTargetFloat(const std::string& scene, const std::string& target, int width, int height,
                                             const std::function<void(render::Renderer&)>& tweak, float time, bool reuseLibrary) {
    if (!reuseLibrary || !sLastLibrary) sLastLibrary = freshLibrary();
    auto renderer = render::Renderer::create(*sLastLibrary, state(), scene, sLogger);
    EXPECT_TRUE(renderer.ok()) << renderer.diagnostics().str();
    if (!renderer) return {};
    if (tweak) tweak(**renderer);
    render::FrameSettings frame{width, height, time};
    (*renderer)->render(frame);
    int w = 0, h = 0;
    auto pixels = (*renderer)->frame().readTargetFloat(target, w, h);
    EXPECT_EQ(w, width);
    EXPECT_EQ(h, height);
    return pixels;
}

void GlTest::writeHeightmap(const std::string& path, int size, const std::function<double(double, double)>& height) {
    asset::ImageData image = asset::ImageData::allocate(size, size, 1, asset::PixelType::U16);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            image.setSample(x, y, 0, static_cast<float>(height((x + 0.5) / size, 1.0 - (y + 0.5) / size)));
    ASSERT_TRUE(asset::writePng(path, image)) << path;
}

std::string GlTest::writeArtifact(const asset::ImageData& image, const std::string& name) {
    const fs::path dir = fs::current_path() / "build" / "test-output";
    fs::create_directories(dir);
    const fs::path path = dir / (name + ".png");
    fs::create_directories(path.parent_path());  // names may have folders (descriptors/...)
    EXPECT_TRUE(asset::writePng(path.string(), image)) << path;
    return path.string();
}

void GlTest::expectMatchesGolden(const asset::ImageData& image, const std::string& name, int tolerance, double minMatching) {
    const std::string golden = (fs::current_path() / "tests" / "golden" / (name + ".png")).string();
    const char* update = std::getenv("TESSERA_UPDATE_GOLDENS");
    if (update && std::string(update) == "1") {
        ASSERT_TRUE(asset::writePng(golden, image));
        std::fprintf(stderr, "updated golden %s: look at it before committing\n", golden.c_str());
        return;
    }
    auto expected = asset::loadImage(golden, 4);
    ASSERT_TRUE(expected.ok()) << "missing golden " << golden << " (run the update-goldens target, then look at it)\n"
                               << expected.diagnostics().str();
    const tools::CompareResult r = tools::compareImages(*expected, image, tolerance);
    if (!r.passes(minMatching)) {
        writeArtifact(image, name + ".actual");
        if (r.sameSize) writeArtifact(r.diff, name + ".diff");
    }
    EXPECT_TRUE(r.passes(minMatching)) << name << ": " << r.str() << " (need " << minMatching * 100 << "% within " << tolerance << "/255)";
}

void GlTest::expectRejectedByGolden(const asset::ImageData& perturbed, const std::string& name, int tolerance, double minMatching) {
    auto expected = asset::loadImage((fs::current_path() / "tests" / "golden" / (name + ".png")).string(), 4);
    ASSERT_TRUE(expected.ok()) << expected.diagnostics().str();
    const tools::CompareResult r = tools::compareImages(*expected, perturbed, tolerance);
    EXPECT_FALSE(r.passes(minMatching)) << name << ": a perturbed render passed the golden comparison (" << r.str() << ")";
}

}  // namespace tessera::testing
