#pragma once
// GLSL preprocessing before the driver sees a stage: `#version` and the engine prelude (stage and pass
// defines, user defines, extensions), `#include "file"` resolved relative to the including file and then
// `shaders/include/`, each file once. The result is one source string with a table from its lines to the files
// and lines they came from, through which compiler messages are mapped back.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/core/result.hpp"
#include "tessera/describe/effect_desc.hpp"

namespace tessera::effect {

struct ShaderSource {
    std::string text;
    std::vector<std::string> files;                 // file index -> display path (0 is the engine prelude)
    std::vector<std::pair<int, int>> lineOrigin;    // output line (0-based) -> (file index, 1-based line)
    std::set<std::string> dependencies;             // resolved paths of every file read (hot reload edges)

    // Where a whole-word identifier is declared as a uniform (first line naming it with `uniform` or
    // inside a uniform block); unknown position when not found.
    [[nodiscard]] SourcePos findUniformDeclaration(const std::string& name) const;
    [[nodiscard]] SourcePos origin(int fileIndex, int line) const;
    // The file and line of the text's line `outputLine` (1-based, as drivers number it); unknown past the end.
    [[nodiscard]] SourcePos originOfLine(long outputLine) const;
};

struct PreprocessOptions {
    std::vector<describe::Define> defines;
    std::vector<std::string> extensions;  // "#extension NAME : require"
    std::string prelude;                  // engine declarations before the stage's code (the Material block)
};

[[nodiscard]] Result<ShaderSource> preprocessShader(const describe::StageRef& stage, describe::Stage kind, const PreprocessOptions& options,
                                                    const asset::AssetRoots& roots);

// Turns a driver's info log into diagnostics at the original files and lines. Understands Mesa
// ("0:12(5): error: ...") and NVIDIA ("0(12) : error C0000: ...") formats; anything else is kept whole.
[[nodiscard]] Diagnostics mapCompilerLog(const std::string& log, const ShaderSource& source, const asset::AssetRoots& roots,
                                         const SourcePos& fallback);

}  // namespace tessera::effect
