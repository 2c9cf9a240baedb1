#pragma once
// What happens to a descriptor's document between reading and parsing: old schema versions are migrated to
// the current one, and `extends: base.file.yaml` chains are merged into one document. Both work on Node
// trees, so every value keeps the position of the file that wrote it; merged values also carry the positions
// they override (SourcePos::inheritedFrom), which every diagnostic about them prints.
#include <string>
#include <vector>

#include "tessera/asset/asset_roots.hpp"
#include "tessera/describe/document.hpp"

namespace tessera::describe {

inline constexpr int kMaxInheritanceDepth = 8;

struct ResolvedDocument {
    Node root;                       // merged: no `extends`, the child's `schema` and `abstract`
    std::vector<std::string> files;  // resolved paths read, the file itself first (hot reload edges)
    std::vector<std::string> chain;  // display paths, the file itself first
};

// Reads `path` (shown as `displayPath`), migrates it and merges its bases. `kind` is the schema kind the
// whole chain must have ("effect", "material"). Cycles and chains deeper than kMaxInheritanceDepth are
// errors at the `extends` that closes them, naming the chain.
[[nodiscard]] Result<ResolvedDocument> loadResolvedDocument(const std::string& path, const std::string& displayPath,
                                                            const std::string& kind, const asset::AssetRoots& roots,
                                                            int maxDepth = kMaxInheritanceDepth);

// A file a descriptor names (`what`: "model file", "shader file", ...): inside the asset roots and present, or
// an error at `pos` saying which. True when it may be read.
bool checkNamedFile(const asset::AssetRoots& roots, const std::string& path, const SourcePos& pos, const std::string& what, Diagnostics& d);

// The child's values win: mappings merge key by key (base order first, then the child's new keys), anything
// else is replaced whole. Top-level keys that describe the file itself (schema, extends, abstract, tests) are
// never inherited.
[[nodiscard]] Node mergeDocuments(const Node& base, const Node& child);

// Explicit schema migrations, oldest first; each rewrites one version's document into the next.
struct Migration {
    const char* kind;
    int from;
    const char* summary;
    void (*apply)(Node& root, Diagnostics& d);
};
[[nodiscard]] const std::vector<Migration>& migrations();
// Applies every migration from the document's `schema:` version up to the current one. Adds a note per step
// (at the schema key) so nobody is surprised that an old file still loads. No-op on current files.
void migrateDocument(Node& root, const std::string& kind, Diagnostics& d);

}  // namespace tessera::describe
