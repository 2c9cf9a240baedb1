#include "tessera/effect/glsl_preprocessor.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <regex>

#include "tessera/core/text.hpp"

namespace tessera::effect {

using namespace describe;  // the descriptions this module builds from

namespace fs = std::filesystem;

namespace {

const char* stageDefine(Stage stage) {
    switch (stage) {
        case Stage::Vertex: return "TESSERA_STAGE_VERTEX";
        case Stage::TessControl: return "TESSERA_STAGE_TESS_CONTROL";
        case Stage::TessEvaluation: return "TESSERA_STAGE_TESS_EVALUATION";
        case Stage::Geometry: return "TESSERA_STAGE_GEOMETRY";
        case Stage::Fragment: return "TESSERA_STAGE_FRAGMENT";
        case Stage::Compute: return "TESSERA_STAGE_COMPUTE";
    }
    return "TESSERA_STAGE_VERTEX";
}

// No `#line` directives: the stage goes to the driver as one source string whose line k came from
// ShaderSource::lineOrigin[k - 1], so a compiler message maps back through that table, never through numbers
// that could overflow or collide (the old `file * 100000 + line` encoding named the wrong file past line 99 999
// or file 21 474).
constexpr std::size_t kMaxIncludeDepth = 64;             // files open at once (a stage and its nested includes)
constexpr std::size_t kMaxIncludedBytes = 16u << 20;     // all the source one stage pulls in

class Preprocessor {
public:
    Preprocessor(const asset::AssetRoots& roots, ShaderSource& out, Diagnostics& d) : mRoots(roots), mOut(out), mDiagnostics(d) {}

    // The prelude (file 0) is numbered by its own lines, so a message about it says which.
    void emit(std::string_view line, int file, int lineNumber) {
        mOut.text.append(line);
        mOut.text.push_back('\n');
        mOut.lineOrigin.emplace_back(file, file == 0 ? static_cast<int>(mOut.lineOrigin.size()) + 1 : lineNumber);
    }

    bool include(const std::string& displayPath, const std::string& resolved, const SourcePos& from) {
        const std::string canonical = fs::weakly_canonical(resolved).string();
        for (const std::string& active : mStack)
            if (active == canonical) {
                mDiagnostics.error(from, "#include cycle: '" + displayPath + "' includes itself (through " + joinList(mStack, " -> ") + ")");
                return false;
            }
        if (mDone.count(canonical)) return true;  // every file once, like #pragma once
        if (mStack.size() >= kMaxIncludeDepth) {
            mDiagnostics.error(from, "#include nests deeper than " + std::to_string(kMaxIncludeDepth) + " files ('" + displayPath + "' would be the next)");
            return false;
        }
        std::string why;
        const auto text = readRegularFile(resolved, kMaxShaderBytes, why);
        if (!text) {
            mDiagnostics.error(from, "cannot read shader file '" + displayPath + "': " + why);
            return false;
        }
        mIncludedBytes += text->size();
        if (mIncludedBytes > kMaxIncludedBytes) {
            mDiagnostics.error(from, "the stage and its includes exceed " + std::to_string(kMaxIncludedBytes >> 20) + " MiB of source at '" + displayPath + "'");
            return false;
        }
        mDone.insert(canonical);
        mOut.dependencies.insert(canonical);
        const int index = static_cast<int>(mOut.files.size());
        mOut.files.push_back(displayPath);
        mStack.push_back(canonical);
        const auto lines = splitLines(*text);
        bool ok = true;
        for (std::size_t i = 0; i < lines.size(); ++i) {
            const int lineNumber = static_cast<int>(i) + 1;
            const std::string_view line = lines[i];
            const std::size_t first = line.find_first_not_of(" \t");
            const std::string_view trimmed = first == std::string_view::npos ? std::string_view() : line.substr(first);
            if (startsWith(trimmed, "#version")) {
                emit("// #version is written by the engine", index, lineNumber);
                continue;
            }
            if (startsWith(trimmed, "#line")) {
                // It would renumber what the driver reports and break the table messages are mapped through.
                mDiagnostics.warning({displayPath, lineNumber, static_cast<int>(first) + 1},
                                     "#line is ignored: the engine maps compiler messages to files and lines itself");
                emit("// #line removed by the engine", index, lineNumber);
                continue;
            }
            if (startsWith(trimmed, "#include")) {
                const SourcePos pos{displayPath, lineNumber, static_cast<int>(first) + 1};
                const std::size_t open = trimmed.find('"');
                const std::size_t close = open == std::string_view::npos ? open : trimmed.find('"', open + 1);
                if (close == std::string_view::npos) {
                    mDiagnostics.error(pos, "expected #include \"file\"");
                    ok = false;
                    continue;
                }
                const std::string name(trimmed.substr(open + 1, close - open - 1));
                // Includes stay inside the project: no absolute paths, nothing that climbs out of the root.
                const std::string climbed = (fs::path(displayPath).parent_path() / name).lexically_normal().string();
                if (fs::path(name).is_absolute() || startsWith(climbed, "..")) {
                    mDiagnostics.error(pos, "#include \"" + name + "\" leaves the project: includes are found next to the including file or in "
                                            "shaders/include/, inside " + mRoots.root());
                    ok = false;
                    continue;
                }
                std::string childDisplay, childResolved;
                if (!resolveInclude(name, displayPath, childDisplay, childResolved)) {
                    mDiagnostics.error(pos, "cannot find include '" + name + "' (looked next to '" + displayPath + "' and in shaders/include/)");
                    ok = false;
                    continue;
                }
                ok = include(childDisplay, childResolved, pos) && ok;
                continue;
            }
            static const std::regex materialBlock(R"(^(layout\s*\([^)]*\)\s*)?uniform\s+Material\b)");
            std::match_results<std::string_view::const_iterator> found;
            if (std::regex_search(trimmed.begin(), trimmed.end(), found, materialBlock)) {
                const std::size_t at = line.find("Material", first);
                mDiagnostics.error({displayPath, lineNumber, static_cast<int>(at) + 1},
                                   "the engine declares the Material block from the effect's parameters: remove this declaration "
                                   "(every numeric parameter is a member, under its own name)");
                ok = false;
            }
            emit(line, index, lineNumber);
        }
        mStack.pop_back();
        return ok;
    }

private:
    bool resolveInclude(const std::string& name, const std::string& parentDisplay, std::string& display, std::string& resolved) const {
        const fs::path sibling = fs::path(parentDisplay).parent_path() / name;
        for (const fs::path& candidate : {sibling, fs::path("shaders/include") / name}) {
            const std::string path = candidate.lexically_normal().string();
            if (pathExists(mRoots.resolve(path))) {
                display = path;
                resolved = mRoots.resolve(path);
                return true;
            }
        }
        return false;
    }

    const asset::AssetRoots& mRoots;
    ShaderSource& mOut;
    Diagnostics& mDiagnostics;
    std::vector<std::string> mStack;
    std::size_t mIncludedBytes = 0;
    std::set<std::string> mDone;
};

}  // namespace

SourcePos ShaderSource::originOfLine(long outputLine) const {
    if (outputLine < 1 || static_cast<std::size_t>(outputLine) > lineOrigin.size()) return {};
    const auto [file, line] = lineOrigin[static_cast<std::size_t>(outputLine) - 1];
    return origin(file, line);
}

SourcePos ShaderSource::origin(int fileIndex, int line) const {
    if (fileIndex < 0 || static_cast<std::size_t>(fileIndex) >= files.size()) return {};
    return {files[static_cast<std::size_t>(fileIndex)], line, 0};
}

SourcePos ShaderSource::findUniformDeclaration(const std::string& name) const {
    const std::regex word("\\b" + name + "\\b");
    const auto lines = splitLines(text);
    bool inBlock = false;
    for (std::size_t i = 0; i < lines.size() && i < lineOrigin.size(); ++i) {
        const std::string line(lines[i]);
        const bool hasUniform = line.find("uniform") != std::string::npos;
        if (hasUniform && line.find('{') != std::string::npos) inBlock = true;
        std::smatch match;
        if ((hasUniform || inBlock) && std::regex_search(line, match, word)) {
            SourcePos pos = origin(lineOrigin[i].first, lineOrigin[i].second);
            pos.column = static_cast<int>(match.position(0)) + 1;
            return pos;
        }
        if (inBlock && line.find('}') != std::string::npos) inBlock = false;
    }
    return {};
}

// A loop with no condition the reader can see: llvmpipe stops it after 65535 iterations, a GPU hangs the frame
// until the driver's watchdog resets the context. Said once per line (comments are ignored).
void warnUnboundedLoops(const ShaderSource& source, Diagnostics& d) {
    static const std::regex unbounded(R"(\b(while\s*\(\s*(true|1)\s*\)|for\s*\([^;]*;\s*;))");
    std::set<std::pair<int, int>> said;
    const std::vector<std::string_view> lines = splitLines(source.text);
    for (std::size_t i = 0; i < lines.size() && i < source.lineOrigin.size(); ++i) {
        std::string_view line = lines[i];
        if (const std::size_t comment = line.find("//"); comment != std::string_view::npos) line = line.substr(0, comment);
        if (!std::regex_search(line.begin(), line.end(), unbounded)) continue;
        const auto [file, number] = source.lineOrigin[i];
        if (!said.insert({file, number}).second) continue;
        d.warning(source.origin(file, number), "a loop with no bound the validator can see: on a GPU it hangs the frame until the driver "
                                               "resets the context (llvmpipe stops it after 65535 iterations); give it a limit");
    }
}

Result<ShaderSource> preprocessShader(const StageRef& stage, Stage kind, const PreprocessOptions& options, const asset::AssetRoots& roots) {
    ShaderSource out;
    Diagnostics d;
    out.files.push_back("<engine prelude>");
    out.text = "#version 450 core\n";
    out.lineOrigin.emplace_back(0, 1);
    Preprocessor pre(roots, out, d);
    for (const std::string& extension : options.extensions) pre.emit("#extension " + extension + " : require", 0, 0);
    pre.emit(std::string("#define ") + stageDefine(kind) + " 1", 0, 0);
    for (const Define& define : options.defines) pre.emit("#define " + define.name + " " + define.value, 0, 0);
    for (std::string_view line : splitLines(options.prelude)) pre.emit(line, 0, 0);
    const SourcePos from = stage.pos.known() ? stage.pos : SourcePos{stage.path};
    if (!roots.contains(stage.path)) {
        d.error(from, "shader file " + roots.outside(stage.path));
        return d;
    }
    pre.include(stage.path, roots.resolve(stage.path), from);
    if (d.hasErrors()) return d;
    warnUnboundedLoops(out, d);
    return Result<ShaderSource>(std::move(out), std::move(d));
}

namespace {
// A number from a driver's log; never throws (std::stoi would on 20 digits).
long logNumber(const std::string& digits) {
    const long value = std::strtol(digits.c_str(), nullptr, 10);
    return value < 0 ? 0 : value;
}
}  // namespace

Diagnostics mapCompilerLog(const std::string& log, const ShaderSource& source, const asset::AssetRoots& roots, const SourcePos& fallback) {
    Diagnostics d;
    static const std::regex mesa(R"(^\s*(\d+):(\d+)\((\d+)\):\s*(?:preprocessor )?(error|warning):\s*(.*)$)");
    static const std::regex nvidia(R"(^\s*(\d+)\((\d+)\)\s*:\s*(error|warning)\s*\w*:\s*(.*)$)");
    for (std::string_view rawLine : splitLines(log)) {
        const std::string line(rawLine);
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        std::smatch m;
        Diagnostic diagnostic;
        // Both formats say source string, then line: there is one string, and its lines are in the table.
        if (std::regex_match(line, m, mesa)) {
            diagnostic.pos = source.originOfLine(logNumber(m[2]));
            diagnostic.pos.column = static_cast<int>(std::min(logNumber(m[3]), 1000000L));
            diagnostic.severity = m[4] == "error" ? Severity::Error : Severity::Warning;
            diagnostic.message = m[5];
        } else if (std::regex_match(line, m, nvidia)) {
            diagnostic.pos = source.originOfLine(logNumber(m[2]));
            diagnostic.severity = m[3] == "error" ? Severity::Error : Severity::Warning;
            diagnostic.message = m[4];
        } else {
            diagnostic.pos = fallback;
            diagnostic.severity = line.find("error") != std::string::npos ? Severity::Error : Severity::Warning;
            diagnostic.message = line;
        }
        if (diagnostic.pos.file.empty()) diagnostic.pos = fallback;
        if (diagnostic.pos.line > 0 && diagnostic.pos.file != "<engine prelude>")
            if (const auto text = readTextFile(roots.resolve(diagnostic.pos.file))) diagnostic.sourceLine = lineOf(*text, diagnostic.pos.line);
        d.add(std::move(diagnostic));
    }
    return d;
}

}  // namespace tessera::effect
