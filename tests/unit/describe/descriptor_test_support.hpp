#pragma once
// Helpers for descriptor tests: parse text as a file would be parsed, and get at the diagnostics of a
// failure. Every helper reports through GoogleTest when the step it relies on did not behave as expected.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "tessera/core/result.hpp"
#include "tessera/describe/document.hpp"

namespace tessera::test {

// The document of a text that must be well-formed.
inline describe::Node document(const std::string& path, const std::string& text) {
    auto result = describe::parseDocument(path, text);
    if (!result) {
        ADD_FAILURE() << "document " << path << " did not parse:\n" << result.diagnostics().str();
        return {};
    }
    return result.take();
}

// Diagnostics of a step that must fail; empty (and a test failure) when it succeeded.
template <typename T>
Diagnostics failureOf(const Result<T>& result) {
    if (result) {
        ADD_FAILURE() << "expected a failure, but it succeeded";
        return {};
    }
    return result.diagnostics();
}

// `file:line:col: error: message` of the first diagnostic, "" when there is none.
inline std::string firstError(const Diagnostics& d) {
    if (d.empty()) {
        ADD_FAILURE() << "expected at least one diagnostic";
        return {};
    }
    return d.items().front().str();
}

// A fresh folder per test under GoogleTest's temp dir.
inline std::filesystem::path freshTempFolder(const std::string& suite) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path folder =
        std::filesystem::path(::testing::TempDir()) / suite / (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline void writeFile(const std::filesystem::path& path, const std::string& contents) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
}

}  // namespace tessera::test
