#pragma once
// Diagnostics: data and run-time failures with a source position (STYLE.md "Errors: three channels").
#include <string>
#include <vector>

namespace tessera {

// 1-based line and column; 0 means "unknown" (a whole-file problem).
struct SourcePos {
    std::string file;
    int line = 0;
    int column = 0;
    // Set on values merged through `extends:`: the positions of the same value in the base files it merges
    // with, nearest base first. Travels with the position so every diagnostic about the value can say so.
    std::vector<SourcePos> inheritedFrom;

    [[nodiscard]] std::string str() const;  // "file:line:col", "file:line" or "file"
    [[nodiscard]] bool known() const { return line > 0; }
};

enum class Severity { Error, Warning, Note };

[[nodiscard]] const char* severityName(Severity severity);

struct Diagnostic {
    Severity severity = Severity::Error;
    SourcePos pos;
    std::string message;
    // Where an inherited or related value came from ("inherited from x.yaml:9:3", "declared at ...").
    std::vector<SourcePos> related;
    std::string sourceLine;  // the offending line of text, when known

    // "file:line:col: error: message (inherited from base:9:3)" followed by related notes and the source line.
    [[nodiscard]] std::string str() const;
};

// All diagnostics of one operation (a file load collects every problem, not only the first).
class Diagnostics {
public:
    void error(SourcePos pos, std::string message);
    void warning(SourcePos pos, std::string message);
    void add(Diagnostic diagnostic) { mItems.push_back(std::move(diagnostic)); }
    void append(const Diagnostics& other);

    [[nodiscard]] bool hasErrors() const;
    [[nodiscard]] bool empty() const { return mItems.empty(); }
    [[nodiscard]] std::size_t size() const { return mItems.size(); }
    [[nodiscard]] const std::vector<Diagnostic>& items() const { return mItems; }
    [[nodiscard]] std::vector<Diagnostic>& items() { return mItems; }
    [[nodiscard]] std::string str() const;  // one diagnostic per line
    // True when some diagnostic's formatted text contains the fragment (used by tests and tools).
    [[nodiscard]] bool contains(const std::string& fragment) const;

private:
    std::vector<Diagnostic> mItems;
};

}  // namespace tessera
