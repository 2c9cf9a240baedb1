// #include resolution, cycles and missing files, and compiler logs mapped back through the line table.
#include <optional>
#include <regex>

#include <gtest/gtest.h>

#include "descriptor_test_support.hpp"
#include "tessera/core/text.hpp"
#include "tessera/effect/glsl_preprocessor.hpp"

namespace tessera::effect {

using namespace describe;
namespace {

using test::failureOf;
using test::firstError;
using test::writeFile;

class Preprocessor : public ::testing::Test {
protected:
    void SetUp() override {
        mFolder = test::freshTempFolder("tessera_effect_tests");
        writeFile(mFolder / "shaders/include/common.glsl", "uniform float uGain;\nfloat common1() { return uGain; }\n");
        // lib.glsl line 3 holds the error of the log tests.
        writeFile(mFolder / "shaders/x/lib.glsl", "#include \"common.glsl\"\nfloat lib() {\n  return oops;\n}\n");
        writeFile(mFolder / "shaders/x/main.frag", "#version 450\n#include \"lib.glsl\"\n#include \"common.glsl\"\nvoid main() {}\n");
    }
    [[nodiscard]] asset::AssetRoots roots() const { return asset::AssetRoots(mFolder.string()); }
    Result<ShaderSource> run(const std::string& path, PreprocessOptions options = {}) {
        return preprocessShader(StageRef{path, {"e.effect.yaml", 3, 13}}, Stage::Fragment, options, roots());
    }
    // The driver's (1-based) number of the first output line that is `text`.
    static int outputLineOf(const ShaderSource& source, const std::string& text) {
        const auto lines = splitLines(source.text);
        for (std::size_t i = 0; i < lines.size(); ++i)
            if (lines[i] == text) return static_cast<int>(i) + 1;
        ADD_FAILURE() << "no line '" << text << "' in:\n" << source.text;
        return 0;
    }
    std::filesystem::path mFolder;
};

TEST_F(Preprocessor, PreludeThenFilesOnceEach) {
    auto source = run("shaders/x/main.frag", {{{"QUALITY", "2", {}}}, {"GL_ARB_shader_viewport_layer_array"}});
    ASSERT_TRUE(source) << source.diagnostics().str();
    EXPECT_EQ(source->files,
              (std::vector<std::string>{"<engine prelude>", "shaders/x/main.frag", "shaders/x/lib.glsl", "shaders/include/common.glsl"}));
    const std::string& text = source->text;
    EXPECT_EQ(text.rfind("#version 450 core\n#extension GL_ARB_shader_viewport_layer_array : require\n"
                         "#define TESSERA_STAGE_FRAGMENT 1\n#define QUALITY 2\n",
                         0),
              0u)
        << text;
    EXPECT_EQ(text.find("#version 450\n"), std::string::npos);  // the file's own #version is dropped
    // common.glsl is included twice but emitted once.
    const auto first = text.find("float common1()");
    ASSERT_NE(first, std::string::npos);
    EXPECT_EQ(text.find("float common1()", first + 1), std::string::npos);
    EXPECT_EQ(source->dependencies.size(), 3u);
    EXPECT_EQ(source->lineOrigin.size(), static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n')));
}

// An include name longer than a file name may be (the GLSL fuzzer's find: std::filesystem::exists threw
// ENAMETOOLONG out of the preprocessor): a positioned "cannot find include", nothing thrown.
TEST_F(Preprocessor, AnIncludeNameTooLongForTheFileSystemIsNotFound) {
    const std::string name = "tessera/" + std::string(5000, 'a') + ".glsl";
    writeFile(mFolder / "shaders/x/long.frag", "#version 450\n#include \"" + name + "\"\nvoid main() {}\n");
    std::optional<Result<ShaderSource>> source;
    ASSERT_NO_THROW(source.emplace(run("shaders/x/long.frag")));
    ASSERT_FALSE(source->ok());
    EXPECT_NE(firstError(source->diagnostics()).find("shaders/x/long.frag:2:"), std::string::npos) << source->diagnostics().str();
    EXPECT_NE(firstError(source->diagnostics()).find("cannot find include"), std::string::npos) << source->diagnostics().str();
}

TEST_F(Preprocessor, EveryOutputLineMapsToItsFileAndLine) {
    auto source = run("shaders/x/main.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    EXPECT_EQ(source->text.find("#line"), std::string::npos) << "no directive renumbers what the driver reports";
    EXPECT_EQ(source->originOfLine(outputLineOf(*source, "float lib() {")).str(), "shaders/x/lib.glsl:2");
    EXPECT_EQ(source->originOfLine(outputLineOf(*source, "uniform float uGain;")).str(), "shaders/include/common.glsl:1");
    EXPECT_EQ(source->originOfLine(outputLineOf(*source, "void main() {}")).str(), "shaders/x/main.frag:4");
    EXPECT_EQ(source->originOfLine(1).str(), "<engine prelude>:1");
    EXPECT_FALSE(source->originOfLine(0).known());
    EXPECT_FALSE(source->originOfLine(static_cast<long>(source->lineOrigin.size()) + 1).known());
}

TEST_F(Preprocessor, MesaErrorInAnIncludedFileMapsToThatFileAndLine) {
    auto source = run("shaders/x/main.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    const std::string log = "0:" + std::to_string(outputLineOf(*source, "  return oops;")) + "(10): error: `oops' undeclared\n";
    const Diagnostics d = mapCompilerLog(log, *source, roots(), {"e.effect.yaml", 3, 13});
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].severity, Severity::Error);
    EXPECT_EQ(firstError(d), "shaders/x/lib.glsl:3:10: error: `oops' undeclared\n      return oops;");
}

TEST_F(Preprocessor, NvidiaLogsAndWarningsInTheMainFile) {
    auto source = run("shaders/x/main.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    const int mainLine = outputLineOf(*source, "void main() {}");
    const int libLine = outputLineOf(*source, "  return oops;");
    const std::string log = "0(" + std::to_string(mainLine) + ") : warning C7050: \"x\" might be used before being initialized\n" +
                            "0(" + std::to_string(libLine) + ") : error C1008: undefined variable \"oops\"\n";
    const Diagnostics d = mapCompilerLog(log, *source, roots(), {});
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d.items()[0].str(),
              "shaders/x/main.frag:4: warning: \"x\" might be used before being initialized\n    void main() {}");
    EXPECT_EQ(d.items()[1].str(), "shaders/x/lib.glsl:3: error: undefined variable \"oops\"\n      return oops;");
}

// Issue #20: the old `file * 100000 + line` encoding named another file past line 99 999.
TEST_F(Preprocessor, ErrorsPastLine100000AndBeyondManyFilesNameTheRightFile) {
    std::string longText;
    for (int i = 0; i < 150000; ++i) longText += "//\n";
    writeFile(mFolder / "shaders/x/long.glsl", longText + "float late = missing;\n");
    writeFile(mFolder / "shaders/x/long.frag", "#include \"lib.glsl\"\n#include \"long.glsl\"\nvoid main() {}\n#line 5\n");
    auto source = run("shaders/x/long.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    const Diagnostics d = mapCompilerLog("0:" + std::to_string(outputLineOf(*source, "float late = missing;")) + "(14): error: `missing' undeclared\n",
                                         *source, roots(), {});
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(d.items()[0].pos.str(), "shaders/x/long.glsl:150001:14");
    // A #line of the file's own would renumber the driver's report: dropped, with a warning at it.
    EXPECT_TRUE(source.diagnostics().contains("shaders/x/long.frag:4:1: warning: #line is ignored")) << source.diagnostics().str();
    EXPECT_EQ(source->text.find("\n#line"), std::string::npos);
    // A log number too long for an int neither throws nor maps.
    const Diagnostics huge = mapCompilerLog("0:99999999999999999999999(3): error: x\n", *source, roots(), {"e.effect.yaml", 3, 13});
    ASSERT_EQ(huge.size(), 1u);
    EXPECT_EQ(huge.items()[0].pos.file, "e.effect.yaml");
}

TEST_F(Preprocessor, PreludeAndUnknownLogLinesFallBack) {
    auto source = run("shaders/x/main.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    const SourcePos fallback{"e.effect.yaml", 3, 13};
    const Diagnostics d = mapCompilerLog("0:2(9): error: macro redefined\nerror: linking failed\n\n", *source, roots(), fallback);
    ASSERT_EQ(d.size(), 2u);
    EXPECT_EQ(d.items()[0].str(), "<engine prelude>:2:9: error: macro redefined");
    EXPECT_EQ(d.items()[1].str(), "e.effect.yaml:3:13: error: error: linking failed");
}

TEST_F(Preprocessor, UniformDeclarationInAnIncludedFile) {
    auto source = run("shaders/x/main.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    EXPECT_EQ(source->findUniformDeclaration("uGain").str(), "shaders/include/common.glsl:1:15");
    EXPECT_FALSE(source->findUniformDeclaration("uMissing").known());
}

TEST_F(Preprocessor, MissingIncludeNamesTheIncludingLine) {
    writeFile(mFolder / "shaders/x/bad.frag", "void a() {}\n  #include \"nope.glsl\"\n");
    const auto d = failureOf(run("shaders/x/bad.frag"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d),
              "shaders/x/bad.frag:2:3: error: cannot find include 'nope.glsl' (looked next to 'shaders/x/bad.frag' and in "
              "shaders/include/)");
}

TEST_F(Preprocessor, AllMissingIncludesAreReported) {
    writeFile(mFolder / "shaders/x/bad.frag", "#include \"a.glsl\"\n#include <b.glsl>\n#include \"lib.glsl\"\n#include \"c.glsl\"\n");
    const auto d = failureOf(run("shaders/x/bad.frag"));
    ASSERT_EQ(d.size(), 3u) << d.str();
    EXPECT_EQ(d.items()[0].pos.str(), "shaders/x/bad.frag:1:1");
    EXPECT_EQ(d.items()[1].str(), "shaders/x/bad.frag:2:1: error: expected #include \"file\"");
    EXPECT_EQ(d.items()[2].pos.str(), "shaders/x/bad.frag:4:1");
}

TEST_F(Preprocessor, IncludeCycleIsAnError) {
    writeFile(mFolder / "shaders/c/a.glsl", "float a();\n#include \"b.glsl\"\n");
    writeFile(mFolder / "shaders/c/b.glsl", "#include \"a.glsl\"\nfloat b();\n");
    writeFile(mFolder / "shaders/c/main.frag", "#include \"a.glsl\"\n");
    const auto d = failureOf(run("shaders/c/main.frag"));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(d.items()[0].pos.str(), "shaders/c/b.glsl:1:1");
    EXPECT_EQ(d.items()[0].message.rfind("#include cycle: 'shaders/c/a.glsl' includes itself (through ", 0), 0u)
        << d.items()[0].message;
}

TEST_F(Preprocessor, SelfIncludeIsACycle) {
    writeFile(mFolder / "shaders/c/self.frag", "void main() {}\n#include \"self.frag\"\n");
    const auto d = failureOf(run("shaders/c/self.frag"));
    ASSERT_EQ(d.size(), 1u) << d.str();
    EXPECT_EQ(d.items()[0].pos.str(), "shaders/c/self.frag:2:1");
    EXPECT_NE(d.items()[0].message.find("'shaders/c/self.frag' includes itself"), std::string::npos) << d.items()[0].message;
}

TEST_F(Preprocessor, SiblingWinsOverTheSharedIncludeFolder) {
    writeFile(mFolder / "shaders/y/common.glsl", "float local();\n");
    writeFile(mFolder / "shaders/y/main.frag", "#include \"common.glsl\"\n");
    auto source = run("shaders/y/main.frag");
    ASSERT_TRUE(source) << source.diagnostics().str();
    EXPECT_EQ(source->files.back(), "shaders/y/common.glsl");
    EXPECT_NE(source->text.find("float local();"), std::string::npos);
    EXPECT_EQ(source->text.find("uGain"), std::string::npos);
}

TEST_F(Preprocessor, MissingStageFileIsReportedAtTheDescriptor) {
    const auto d = failureOf(run("shaders/none.frag"));
    ASSERT_EQ(d.size(), 1u);
    EXPECT_EQ(firstError(d), "e.effect.yaml:3:13: error: cannot read shader file 'shaders/none.frag': it does not exist");
}

// Hostile shaders (issue #20).
TEST_F(Preprocessor, ADeepIncludeChainStopsAtTheDepthLimit) {
    // 30000 files would overflow the stack in a recursive reader; the chain is refused at 64.
    for (int i = 0; i < 100; ++i)
        writeFile(mFolder / ("shaders/deep/d" + std::to_string(i) + ".glsl"), "#include \"d" + std::to_string(i + 1) + ".glsl\"\n");
    writeFile(mFolder / "shaders/deep/d100.glsl", "float bottom();\n");
    writeFile(mFolder / "shaders/deep/main.frag", "#include \"d0.glsl\"\n");
    const auto d = failureOf(run("shaders/deep/main.frag"));
    EXPECT_EQ(firstError(d), "shaders/deep/d62.glsl:1:1: error: #include nests deeper than 64 files ('shaders/deep/d63.glsl' would be the next)");
}

TEST_F(Preprocessor, SpecialFilesAndDirectoriesAreNotIncluded) {
    std::filesystem::create_directories(mFolder / "shaders/s/folder.glsl");
    writeFile(mFolder / "shaders/s/main.frag", "#include \"folder.glsl\"\n");
    EXPECT_EQ(firstError(failureOf(run("shaders/s/main.frag"))),
              "shaders/s/main.frag:1:1: error: cannot read shader file 'shaders/s/folder.glsl': it is a directory, not a file");
}

TEST_F(Preprocessor, IncludesCannotLeaveTheProject) {
    writeFile(mFolder / "shaders/o/abs.frag", "#include \"/etc/passwd\"\n");
    EXPECT_NE(firstError(failureOf(run("shaders/o/abs.frag"))).find("shaders/o/abs.frag:1:1: error: #include \"/etc/passwd\" leaves the project"),
              std::string::npos);
    writeFile(mFolder / "shaders/o/up.frag", "#include \"../../../../etc/passwd\"\n");
    EXPECT_NE(firstError(failureOf(run("shaders/o/up.frag"))).find("leaves the project"), std::string::npos);
}

}  // namespace
}  // namespace tessera::effect
