#include "tessera/core/diagnostic.hpp"

namespace tessera {

std::string SourcePos::str() const {
    std::string out = file.empty() ? std::string("<input>") : file;
    if (line > 0) {
        out += ":" + std::to_string(line);
        if (column > 0) out += ":" + std::to_string(column);
    }
    return out;
}

const char* severityName(Severity severity) {
    switch (severity) {
        case Severity::Error: return "error";
        case Severity::Warning: return "warning";
        case Severity::Note: return "note";
    }
    return "error";
}

std::string Diagnostic::str() const {
    std::string out = pos.str() + ": " + severityName(severity) + ": " + message;
    for (std::size_t i = 0; i < pos.inheritedFrom.size(); ++i)
        out += (i == 0 ? " (inherited from " : ", from ") + pos.inheritedFrom[i].str() + (i + 1 == pos.inheritedFrom.size() ? ")" : "");
    for (const SourcePos& r : related) out += " (see " + r.str() + ")";
    if (!sourceLine.empty()) out += "\n    " + sourceLine;
    return out;
}

void Diagnostics::error(SourcePos pos, std::string message) {
    mItems.push_back(Diagnostic{Severity::Error, std::move(pos), std::move(message), {}, {}});
}

void Diagnostics::warning(SourcePos pos, std::string message) {
    mItems.push_back(Diagnostic{Severity::Warning, std::move(pos), std::move(message), {}, {}});
}

void Diagnostics::append(const Diagnostics& other) {
    mItems.insert(mItems.end(), other.mItems.begin(), other.mItems.end());
}

bool Diagnostics::hasErrors() const {
    for (const Diagnostic& d : mItems)
        if (d.severity == Severity::Error) return true;
    return false;
}

std::string Diagnostics::str() const {
    std::string out;
    for (const Diagnostic& d : mItems) out += d.str() + "\n";
    return out;
}

bool Diagnostics::contains(const std::string& fragment) const {
    for (const Diagnostic& d : mItems)
        if (d.str().find(fragment) != std::string::npos) return true;
    return false;
}

}  // namespace tessera
