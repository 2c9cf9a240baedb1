#pragma once
// Typed reading of document nodes. Every failure becomes a diagnostic at the node's position; reading
// continues so that one pass over a file reports all of its problems.
#include <array>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "tessera/core/enum_names.hpp"
#include "tessera/describe/document.hpp"

namespace tessera::describe {

// Reads the keys of one mapping; finish() reports every key nobody asked for, with the nearest valid one.
class MapReader {
public:
    MapReader(const Node& node, Diagnostics& diagnostics, std::string context, std::vector<std::string> allowedKeys);
    ~MapReader();
    MapReader(const MapReader&) = delete;
    MapReader& operator=(const MapReader&) = delete;

    [[nodiscard]] bool valid() const { return mValid; }
    [[nodiscard]] const Node* optional(const std::string& key);
    [[nodiscard]] const Node* required(const std::string& key);
    void finish();

private:
    const Node& mNode;
    Diagnostics& mDiagnostics;
    std::string mContext;
    std::vector<std::string> mAllowed;
    bool mValid = false;
    bool mFinished = false;
};

[[nodiscard]] std::optional<double> readNumber(const Node& node, Diagnostics& d);
[[nodiscard]] std::optional<int> readInt(const Node& node, Diagnostics& d);
[[nodiscard]] std::optional<bool> readBool(const Node& node, Diagnostics& d);
[[nodiscard]] std::optional<std::string> readString(const Node& node, Diagnostics& d);
// A number or a list of `count` numbers (a single number is rejected unless `count` is 1).
[[nodiscard]] std::optional<std::vector<float>> readFloats(const Node& node, std::size_t count, Diagnostics& d);
// One of `names`; the diagnostic lists them: "unknown blend mode 'addd' (expected: off, alpha, add, multiply)".
[[nodiscard]] std::optional<std::size_t> readEnum(const Node& node, const std::string& what, const std::vector<std::string>& names,
                                                  Diagnostics& d);
// The enum's own name table (tessera/core/enum_names.hpp).
template <typename E>
[[nodiscard]] std::optional<E> readEnum(const Node& node, const std::string& what, Diagnostics& d) {
    const auto i = readEnum(node, what, enumNameList<E>(), d);
    return i ? std::optional<E>(static_cast<E>(*i)) : std::nullopt;
}
// Checks `schema: kind/N`; reports a missing, malformed or unsupported version.
void readSchemaVersion(const Node* node, const Node& root, const std::string& kind, int supported, Diagnostics& d);

}  // namespace tessera::describe
