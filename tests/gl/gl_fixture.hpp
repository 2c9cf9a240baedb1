#pragma once
// GL tests: one headless context per test suite (backend from $TESSERA_BACKEND: osmesa in CI, egl for the
// second run), GL entry points through that backend, and a KHR_debug hook that fails the test on any
// error-type message unless the test said it expects shader compile errors.
#include <gtest/gtest.h>

#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "headless.hpp"
#include "image_compare.hpp"
#include "tessera/asset/image_data.hpp"
#include "tessera/render/renderer.hpp"

namespace tessera::testing {

// Edits through the renderer's edit API (the scene description it exposes is read-only): a copy of light `index`,
// the camera or the environment, changed by `edit`, then set.
inline void editLight(render::Renderer& r, std::size_t index, const std::function<void(describe::Light&)>& edit) {
    describe::Light light = r.scene().desc().lights.at(index);
    edit(light);
    r.scene().setLight(index, light);
}
inline void editCamera(render::Renderer& r, const std::function<void(describe::Camera&)>& edit) {
    describe::Camera camera = r.scene().desc().camera;
    edit(camera);
    r.scene().setCamera(camera);
}
inline void editTransform(render::Renderer& r, std::size_t object, const std::function<void(describe::Transform&)>& edit) {
    describe::Transform transform = r.scene().desc().objects.at(object).transform;
    edit(transform);
    r.scene().setTransform(object, transform);
}
inline void editEnvironment(render::Renderer& r, const std::function<void(describe::Environment&)>& edit) {
    describe::Environment environment = r.scene().desc().environment;
    edit(environment);
    r.scene().setEnvironment(environment, r.scene().desc().ambient);
}

class GlTest : public ::testing::Test {
public:
    static void SetUpTestSuite();
    static void TearDownTestSuite();
    // Writes a 16-bit greyscale heightmap PNG; height(u, v) in 0..1 with v = 1 on the image's top row.
    static void writeHeightmap(const std::string& path, int size, const std::function<double(double u, double v)>& height);

protected:
    void SetUp() override;
    void TearDown() override;

    static tools::Headless& headless() { return *sHeadless; }
    static effect::Library& library() { return *sHeadless->library; }
    static gl::StateTracker& state() { return *sHeadless->state; }
    static const asset::AssetRoots& roots() { return sHeadless->library->roots(); }
    static const Logger& logger() { return sLogger; }
    // A fresh library (no cached effects/materials) on the same context.
    static std::unique_ptr<effect::Library> freshLibrary();
    void expectCompileErrors(bool on) { sHeadless->debug->setExpectingCompileErrors(on); }

    // Renders a scene file and returns the output image (fails the test on load errors). Each call makes a fresh
    // library, unless `reuseLibrary`: then the previous call's (programs compiled, worth a minute under ASan),
    // e.g. for the perturbed render of a golden's control.
    asset::ImageData renderScene(const std::string& scene, int width, int height, float time = 0.0f,
                                 const std::function<void(render::Renderer&)>& tweak = {}, bool reuseLibrary = false);
    // Renders one frame and reads a target back as floats (RGBA, top row first); empty on load errors.
    // `reuseLibrary` as for renderScene (the programs of the previous call's library).
    std::vector<float> renderTargetFloat(const std::string& scene, const std::string& target, int width, int height,
                                         const std::function<void(render::Renderer&)>& tweak = {}, float time = 0.0f,
                                         bool reuseLibrary = false);
    // Compares with tests/golden/<name>.png (per channel within `tolerance`, on `minMatching` of the pixels).
    // TESSERA_UPDATE_GOLDENS=1 rewrites the reference instead (and the test reports it).
    void expectMatchesGolden(const asset::ImageData& image, const std::string& name, int tolerance = 3, double minMatching = 0.999);
    // The must-differ control of a golden test: a perturbed render (a light moved, a value changed by a few
    // percent) that the same comparison must reject, so the golden can find a wrong frame at all.
    void expectRejectedByGolden(const asset::ImageData& perturbed, const std::string& name, int tolerance = 3, double minMatching = 0.999);
    // Writes an image under build/test-output/ for people to look at.
    static std::string writeArtifact(const asset::ImageData& image, const std::string& name);

private:
    // Never destroyed: the context lives for the whole process. Tearing it down at exit makes Mesa unload its
    // driver before LeakSanitizer runs, and the driver's own leftovers then show up as unattributable leaks.
    static inline tools::Headless* sHeadless = nullptr;
    static inline std::unique_ptr<effect::Library> sLastLibrary;  // renderScene's, for reuseLibrary
    static inline Logger sLogger{[](LogLevel level, std::string_view m) {
                                     if (level >= LogLevel::Warning) std::fprintf(stderr, "%.*s\n", static_cast<int>(m.size()), m.data());
                                 },
                                 LogLevel::Warning};
};

}  // namespace tessera::testing
