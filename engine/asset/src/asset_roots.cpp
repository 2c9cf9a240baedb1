#include "tessera/asset/asset_roots.hpp"

#include <cstdlib>
#include <filesystem>
#include <system_error>

namespace tessera::asset {

namespace fs = std::filesystem;

namespace {

// Absolute and lexically normal, without a trailing separator, so prefix tests in display() are exact.
fs::path normalised(const fs::path& path) {
    std::error_code error;
    fs::path absolute = fs::absolute(path, error);
    if (error) absolute = path;
    fs::path normal = absolute.lexically_normal();
    if (!normal.has_filename() && normal.has_parent_path() && normal != normal.root_path())
        normal = normal.parent_path();
    return normal;
}

// With every symbolic link of its existing part resolved (the part that does not exist yet kept as written).
fs::path realPath(const fs::path& path) {
    std::error_code error;
    const fs::path real = fs::weakly_canonical(path, error);
    return error ? path : normalised(real);
}

bool below(const fs::path& path, const fs::path& folder) {
    const fs::path relative = path.lexically_relative(folder);
    return !relative.empty() && *relative.begin() != "..";
}

bool isProjectRoot(const fs::path& folder) {
    std::error_code error;
    return fs::is_directory(folder / "data", error) && fs::is_directory(folder / "shaders", error);
}

}  // namespace

AssetRoots::AssetRoots(std::string root) : mRoot(normalised(root).string()) {}

std::optional<AssetRoots> AssetRoots::discover(const std::string& start) {
    // An explicit override wins, and a wrong one is reported (nullopt) rather than silently replaced by a
    // folder found by walking up, which would load someone else's data.
    if (const char* override = std::getenv("TESSERA_ROOT"); override && *override) {
        std::error_code error;
        if (!fs::is_directory(override, error)) return std::nullopt;
        return AssetRoots(override);
    }
    fs::path folder = normalised(start.empty() ? fs::path(".") : fs::path(start));
    std::error_code error;
    if (!fs::is_directory(folder, error)) folder = folder.parent_path();
    while (true) {
        if (isProjectRoot(folder)) return AssetRoots(folder.string());
        if (!folder.has_parent_path() || folder.parent_path() == folder) return std::nullopt;
        folder = folder.parent_path();
    }
}

std::string AssetRoots::resolve(const std::string& path) const {
    if (path.empty()) return mRoot;
    const fs::path given(path);
    if (given.is_absolute()) return path;
    return (fs::path(mRoot) / given).lexically_normal().string();
}

std::string AssetRoots::display(const std::string& path) const {
    if (path.empty()) return path;
    const fs::path full = normalised(fs::path(resolve(path)));
    const fs::path relative = full.lexically_relative(fs::path(mRoot));
    if (relative.empty()) return path;
    if (relative == ".") return ".";
    // Outside the root: the absolute path is the only unambiguous way to print it.
    if (*relative.begin() == "..") return full.string();
    return relative.string();
}

void AssetRoots::allow(const std::string& folder) {
    if (folder.empty() || contains(folder)) return;
    const fs::path normal = normalised(fs::path(folder));
    std::erase_if(mAllowed, [&](const std::string& a) { return below(fs::path(a), normal); });
    mAllowed.push_back(normal.string());
}

void AssetRoots::allowFolderOf(const std::string& file) {
    if (file.empty() || contains(file)) return;
    allow(normalised(fs::path(resolve(file))).parent_path().string());
}

bool AssetRoots::inside(const std::string& path, const std::string& folder) {
    const fs::path p = normalised(fs::path(path)), f = normalised(fs::path(folder));
    return below(p, f) && below(realPath(p), realPath(f));  // as written and where it really is (see contains)
}

bool AssetRoots::contains(const std::string& path) const {
    const fs::path full = normalised(fs::path(resolve(path)));
    auto inAny = [&](const fs::path& p, auto&& folder) {
        if (below(p, folder(mRoot))) return true;
        for (const std::string& a : mAllowed)
            if (below(p, folder(a))) return true;
        return false;
    };
    // As written first, then where it really is: a symbolic link inside a root that leads out of every root is
    // outside (issue #39 case 9: textures, models and `validate` followed such links to any file on the machine).
    if (!inAny(full, [](const std::string& f) { return fs::path(f); })) return false;
    return inAny(realPath(full), [](const std::string& f) { return realPath(fs::path(f)); });
}

std::string AssetRoots::outside(const std::string& path) const {
    std::string roots = "the project root " + mRoot;
    for (const std::string& a : mAllowed) roots += ", " + a;
    return "'" + path + "' is outside the asset roots (searched " + roots + "); allow its folder on purpose with --allow-root DIR";
}

}  // namespace tessera::asset
