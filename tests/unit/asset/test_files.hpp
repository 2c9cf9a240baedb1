#pragma once
// Helpers for tests that write small input files: one fresh folder per test under GoogleTest's temp dir.
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

namespace tessera::asset::test {

inline std::filesystem::path freshTempFolder() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    const std::filesystem::path folder =
        std::filesystem::path(::testing::TempDir()) / "tessera_asset_tests" / (std::string(info->test_suite_name()) + "." + info->name());
    std::filesystem::remove_all(folder);
    std::filesystem::create_directories(folder);
    return folder;
}

inline std::string writeFile(const std::filesystem::path& path, const std::string& contents) {
    std::filesystem::create_directories(path.parent_path());
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(contents.data(), static_cast<std::streamsize>(contents.size()));
    return path.string();
}

}  // namespace tessera::asset::test
