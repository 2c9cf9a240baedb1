// Hostile input that reaches the GPU side (issue #20): textures beyond the device's limit, missing textures
// reported where the material names them, and shader loops with no bound.
#include <filesystem>
#include <fstream>

#include "gl_fixture.hpp"

namespace tessera::testing {
namespace {

namespace fs = std::filesystem;

class HostileInput : public GlTest {
protected:
    static fs::path folder() {
        const fs::path f = fs::path(::testing::TempDir()) / "tessera_hostile_gl";
        fs::create_directories(f);
        return f;
    }
    static std::string write(const std::string& name, const std::string& text) {
        std::ofstream(folder() / name) << text;
        return (folder() / name).string();
    }
    // The diagnostics of a lit material whose colour map is `colorMap` (the load must fail), written as `name`.
    static std::string failedColorMap(const std::string& name, const std::string& colorMap) {
        const std::string material = write(name, "schema: material/1\neffect: data/effects/lit.effect.yaml\nparameters:\n  useColorMap: true\n"
                                                 "  colorMap: " + colorMap + "\n");
        auto lib = freshLibrary();
        auto m = lib->material(material);
        EXPECT_FALSE(m) << "the material must not load";
        return m.diagnostics().str();
    }
};

TEST_F(HostileInput, ATextureWiderThanTheDeviceAllowsIsAnErrorWithItsSize) {
    asset::ImageData wide = asset::ImageData::allocate(64, 2, 3, asset::PixelType::U8);
    ASSERT_TRUE(asset::writePng((folder() / "wide.png").string(), wide));
    const std::string material = write("wide.material.yaml", "schema: material/1\neffect: data/effects/lit.effect.yaml\nparameters:\n  useColorMap: true\n"
                                                             "  colorMap: '" + (folder() / "wide.png").string() + "'\n");
    // A device that takes at most 32 texels a side (GL_MAX_TEXTURE_SIZE), as a value: the check runs before any upload.
    describe::Capabilities caps = library().capabilities();
    caps.maxTextureSize = 32;
    effect::Library small(roots(), caps);
    auto m = small.material(material);
    ASSERT_FALSE(m);
    EXPECT_NE(m.diagnostics().str().find("it is 64x2, over this device's limit of 32 texels a side (GL_MAX_TEXTURE_SIZE)"), std::string::npos)
        << m.diagnostics().str();
    EXPECT_NE(m.diagnostics().str().find("wide.png"), std::string::npos) << "names the file";
}

TEST_F(HostileInput, AMissingTextureIsReportedAtTheMaterialsLine) {
    const std::string text = failedColorMap("missing.material.yaml", "textures/not_there.png");
    EXPECT_NE(text.find("missing.material.yaml:5:13: error: cannot load texture 'textures/not_there.png'"), std::string::npos) << text;
    EXPECT_EQ(text.find("fallback"), std::string::npos) << "the load fails; no fallback is drawn: " << text;
}

TEST_F(HostileInput, ATextureOutsideTheAssetRootsIsRefusedAtTheMaterialsLine) {
    // /etc/hostname is a regular file anyone can read; the material may still not make the engine open it.
    const std::string text = failedColorMap("outside.material.yaml", "/etc/hostname");
    EXPECT_NE(text.find("outside.material.yaml:5:13: error: texture '/etc/hostname' is outside the asset roots (searched the project root " +
                        roots().root()),
              std::string::npos)
        << text;
}

TEST_F(HostileInput, ALoopWithNoBoundIsAWarningAtItsLine) {
    const fs::path shaders = folder() / "loop";
    fs::create_directories(shaders);
    std::ofstream(shaders / "loop.frag") << "// while (true) in a comment is not a loop\nout vec4 colour;\nvoid main() {\n    float x = 0.0;\n"
                                            "    while (true) { x += 1.0; if (x > 3.0) break; }\n    for (;;) { break; }\n"
                                            "    for (int i = 0; i < 4; ++i) x += 1.0;\n    colour = vec4(x);\n}\n";
    std::ofstream(shaders / "loop.vert") << "void main() { gl_Position = vec4(0.0, 0.0, 0.0, 1.0); }\n";
    const std::string effect = write("loop.effect.yaml", "schema: effect/1\nkind: post\nstages:\n  vertex: '" + (shaders / "loop.vert").string() +
                                                         "'\n  fragment: '" + (shaders / "loop.frag").string() + "'\n");
    auto lib = freshLibrary();
    auto pass = lib->passMaterial("loop test", effect, {});  // compiles the effect's variant
    ASSERT_TRUE(pass) << pass.diagnostics().str();
    const std::string text = pass.diagnostics().str();
    EXPECT_NE(text.find("loop.frag:5: warning: a loop with no bound the validator can see"), std::string::npos) << "[" << text << "]";
    EXPECT_NE(text.find("loop.frag:6: warning: a loop with no bound"), std::string::npos) << text;
    EXPECT_EQ(text.find("loop.frag:1:"), std::string::npos) << "comments are not loops: " << text;
    EXPECT_EQ(text.find("loop.frag:7:"), std::string::npos) << "a counted loop is fine: " << text;
}

}  // namespace
}  // namespace tessera::testing
