#include "tessera/describe/document_resolve.hpp"

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <set>

#include "tessera/core/text.hpp"

namespace tessera::describe {

namespace fs = std::filesystem;

namespace {

// A base position and everything it itself was inherited from, flattened so positions never nest.
std::vector<SourcePos> chainOf(const SourcePos& base) {
    SourcePos plain{base.file, base.line, base.column, {}};
    std::vector<SourcePos> out{plain};
    out.insert(out.end(), base.inheritedFrom.begin(), base.inheritedFrom.end());
    return out;
}

Node mergeMaps(const Node& base, const Node& child, const std::set<std::string>& notInherited);

Node mergeValue(const Node& base, const Node& child) {
    if (!base.isMap() || !child.isMap()) return child;  // scalars, lists and a change of kind: replaced whole
    return mergeMaps(base, child, {});
}

Node mergeMaps(const Node& base, const Node& child, const std::set<std::string>& notInherited) {
    SourcePos pos = child.pos();
    pos.inheritedFrom = chainOf(base.pos());
    Node out = Node::map(pos);
    // Base order first: parameters keep their declaration order (texture units follow it) when a child
    // overrides some of them.
    for (std::size_t i = 0; i < base.size(); ++i) {
        const Node& baseKey = base.keys()[i];
        if (notInherited.count(baseKey.text())) continue;
        const int c = child.indexOf(baseKey.text());
        if (c < 0) {
            out.insert(baseKey, base.items()[i]);
            continue;
        }
        Node key = child.keys()[static_cast<std::size_t>(c)];
        SourcePos keyPos = key.pos();
        keyPos.inheritedFrom = chainOf(baseKey.pos());
        key.setPos(keyPos);
        out.insert(std::move(key), mergeValue(base.items()[i], child.items()[static_cast<std::size_t>(c)]));
    }
    for (std::size_t i = 0; i < child.size(); ++i) {
        const std::string& name = child.keys()[i].text();
        if (base.indexOf(name) < 0 || notInherited.count(name)) out.insert(child.keys()[i], child.items()[i]);
    }
    return out;
}

// effect/0 named the stage map `shaders:` with short keys (vs, tcs, tes, gs, fs, cs), at the top and in passes.
void renameShaders(Node& map, Diagnostics& d) {
    if (const int stages = map.indexOf("stages"); stages >= 0)
        d.error(map.keys()[static_cast<std::size_t>(stages)].pos(), "effect/0 names the stages 'shaders' (or say 'schema: effect/1')");
    const int at = map.indexOf("shaders");
    if (at < 0) return;
    map.keys()[static_cast<std::size_t>(at)].setText("stages");
    Node& stages = map.items()[static_cast<std::size_t>(at)];
    if (!stages.isMap()) return;
    const std::pair<const char*, const char*> kNames[] = {{"vs", "vertex"},   {"tcs", "tess_control"}, {"tes", "tess_evaluation"},
                                                          {"gs", "geometry"}, {"fs", "fragment"},      {"cs", "compute"}};
    for (Node& key : stages.keys()) {
        bool known = false;
        for (const auto& [old, current] : kNames)
            if (key.text() == old) {
                key.setText(current);
                known = true;
                break;
            }
        // A current key in an old file would otherwise pass silently through the migration.
        if (!known) d.error(key.pos(), "unknown key '" + key.text() + "' in effect/0 shaders (expected one of: vs, tcs, tes, gs, fs, cs)");
    }
}

void migrateEffect0(Node& root, Diagnostics& d) {
    renameShaders(root, d);
    if (Node* passes = root.find("passes"); passes && passes->isMap())
        for (Node& pass : passes->items())
            if (pass.isMap()) renameShaders(pass, d);
}

std::optional<int> versionOf(const Node& schema, const std::string& kind) {
    if (!schema.isScalar() || !startsWith(schema.text(), kind + "/")) return std::nullopt;
    const std::string number = schema.text().substr(kind.size() + 1);
    int version = 0;
    const auto [end, error] = std::from_chars(number.data(), number.data() + number.size(), version);
    if (error != std::errc() || end != number.data() + number.size()) return std::nullopt;
    return version;
}

class ChainLoader {
public:
    ChainLoader(const asset::AssetRoots& roots, std::string kind, int maxDepth) : mRoots(roots), mKind(std::move(kind)), mMaxDepth(maxDepth) {}

    std::optional<Node> load(const std::string& resolved, const std::string& display) {
        auto document = loadDocument(resolved, display);
        if (!document) {
            mDiagnostics.append(document.diagnostics());
            return std::nullopt;
        }
        Node root = document.take();
        mOut.files.push_back(resolved);
        mOut.chain.push_back(display);
        migrateDocument(root, mKind, mDiagnostics);
        const Node* extends = root.isMap() ? root.find("extends") : nullptr;
        if (!extends) return root;
        auto base = loadBase(resolved, display, *extends);
        if (!base) return std::nullopt;
        return mergeDocuments(*base, root);
    }

    ResolvedDocument& out() { return mOut; }
    Diagnostics& diagnostics() { return mDiagnostics; }

private:
    std::optional<Node> loadBase(const std::string& resolved, const std::string& display, const Node& extends) {
        if (!extends.isScalar() || extends.text().empty()) {
            mDiagnostics.error(extends.pos(), "extends must name a " + mKind + " file, found " + Node::kindName(extends.kind()));
            return std::nullopt;
        }
        const std::string baseResolved = resolveBase(resolved, extends.text());
        const std::string baseDisplay = mRoots.display(baseResolved);
        std::vector<std::string> chain = mOut.chain;
        chain.push_back(baseDisplay);
        if (std::find(mOut.files.begin(), mOut.files.end(), baseResolved) != mOut.files.end()) {
            mDiagnostics.error(extends.pos(), "inheritance cycle: " + joinList(chain, " -> "));
            return std::nullopt;
        }
        if (static_cast<int>(mOut.files.size()) > mMaxDepth) {
            mDiagnostics.error(extends.pos(), "inheritance chain is deeper than " + std::to_string(mMaxDepth) + " levels: " + joinList(chain, " -> "));
            return std::nullopt;
        }
        if (!mRoots.contains(baseResolved)) {
            mDiagnostics.error(extends.pos(), "base " + mKind + " " + mRoots.outside(extends.text()));
            return std::nullopt;
        }
        if (!pathExists(baseResolved)) {
            mDiagnostics.error(extends.pos(), "base " + mKind + " '" + extends.text() + "' does not exist");
            return std::nullopt;
        }
        auto base = load(baseResolved, baseDisplay);
        if (base && base->isMap()) {
            const Node* schema = base->find("schema");
            if (!schema || !versionOf(*schema, mKind)) {
                mDiagnostics.error(extends.pos(), "'" + baseDisplay + "' is not " + (mKind.front() == 'e' ? "an " : "a ") + mKind + " file (its schema is '" +
                                                      (schema && schema->isScalar() ? schema->text() : std::string("missing")) + "')");
                return std::nullopt;
            }
        }
        if (!base) mDiagnostics.add({Severity::Note, extends.pos(), "while loading '" + baseDisplay + "', the base of '" + display + "'", {}, {}});
        return base;
    }

    // Relative to the extending file's folder first (siblings read naturally), then to the asset root like
    // every other path in a descriptor.
    std::string resolveBase(const std::string& resolvedChild, const std::string& name) const {
        if (fs::path(name).is_absolute()) return name;
        const fs::path sibling = (fs::path(resolvedChild).parent_path() / name).lexically_normal();
        if (pathExists(sibling.string())) return sibling.string();
        return mRoots.resolve(name);
    }

    const asset::AssetRoots& mRoots;
    std::string mKind;
    int mMaxDepth;
    ResolvedDocument mOut;
    Diagnostics mDiagnostics;
};

}  // namespace

bool checkNamedFile(const asset::AssetRoots& roots, const std::string& path, const SourcePos& pos, const std::string& what, Diagnostics& d) {
    if (!roots.contains(path)) {
        d.error(pos, what + " " + roots.outside(path));
        return false;
    }
    if (!pathExists(roots.resolve(path))) {
        d.error(pos, what + " '" + path + "' does not exist");
        return false;
    }
    return true;
}

Node mergeDocuments(const Node& base, const Node& child) {
    if (!base.isMap() || !child.isMap()) return child;
    Node out = mergeMaps(base, child, {"schema", "extends", "abstract", "tests"});
    (void)out.erase("extends");
    return out;
}

const std::vector<Migration>& migrations() {
    static const std::vector<Migration> kMigrations = {
        {"effect", 0, "'shaders' with vs/tcs/tes/gs/fs/cs keys became 'stages' with vertex/tess_control/.../compute", &migrateEffect0},
    };
    return kMigrations;
}

void migrateDocument(Node& root, const std::string& kind, Diagnostics& d) {
    Node* schema = root.isMap() ? root.find("schema") : nullptr;
    if (!schema) return;
    auto version = versionOf(*schema, kind);
    if (!version) return;  // the parser reports a malformed version
    const std::string original = schema->text();
    for (const Migration& m : migrations()) {
        if (kind != m.kind || *version != m.from) continue;
        m.apply(root, d);
        schema = root.find("schema");
        *version += 1;
        schema->setText(kind + "/" + std::to_string(*version));
        d.add({Severity::Note, schema->pos(), "read as " + schema->text() + " through the " + original + " migration (" + m.summary + ")", {}, {}});
    }
}

Result<ResolvedDocument> loadResolvedDocument(const std::string& path, const std::string& displayPath, const std::string& kind,
                                              const asset::AssetRoots& roots, int maxDepth) {
    ChainLoader loader(roots, kind, maxDepth);
    auto root = loader.load(path, displayPath.empty() ? path : displayPath);
    if (!root || loader.diagnostics().hasErrors()) {
        if (!loader.diagnostics().hasErrors()) loader.diagnostics().error({displayPath}, "cannot read " + kind);
        return std::move(loader.diagnostics());
    }
    loader.out().root = std::move(*root);
    return Result<ResolvedDocument>(std::move(loader.out()), std::move(loader.diagnostics()));
}

}  // namespace tessera::describe
