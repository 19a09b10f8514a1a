#pragma once
// A fresh, empty directory under the system temporary directory, removed afterwards; shared
// by the tests that write files.
#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <random>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

namespace turgor::test {

struct ScratchDir {
  std::filesystem::path path;
  explicit ScratchDir(std::string_view prefix) {
    std::random_device rd;
    const auto tag = (static_cast<std::uint64_t>(rd()) << 32) ^ rd();
    path = std::filesystem::temp_directory_path() /
           ("turgor_test_" + std::string(prefix) + "_" + std::to_string(tag));
    std::filesystem::create_directories(path);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  /// Sorted names of the entries in the directory.
  [[nodiscard]] std::vector<std::string> listing() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }
  [[nodiscard]] std::size_t entries() const { return listing().size(); }
};

}  // namespace turgor::test
