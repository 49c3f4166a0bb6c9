#pragma once
// A test fixture with a scratch folder of its own (removed afterwards) and a way to put a file in it.

#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

namespace fa::testing {

class ScratchDirTest : public ::testing::Test {
 protected:
  //! `name` tells the folders of different suites apart.
  explicit ScratchDirTest(const std::string& name)
      : dir_(std::filesystem::temp_directory_path() / ("featureatlas_" + name + "_" + std::to_string(::getpid()))) {}
  void SetUp() override { std::filesystem::create_directories(dir_); }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  //! Writes `contents` (bytes as given) to dir_/name and returns its path.
  std::string write(const std::string& name, const std::string& contents) const {
    const std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << contents;
    return path;
  }

  std::filesystem::path dir_;
};

}  // namespace fa::testing
