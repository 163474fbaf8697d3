// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The Catch2 main of the suite, with one extra option: --fixture NAME runs the fixture tests on one named
// degenerate case only, so that CTest lists each case as a test of its own.
#define CATCH_CONFIG_RUNNER
#include "test_support.h"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

namespace staircast_test {

std::string data_dir() { return STAIRCAST_TEST_DATA_DIR; }
std::string real_scene_dir() { return (std::filesystem::path(data_dir()) / ".." / ".." / "scenes" / "real").string(); }

std::string& selected_fixture()
{
  static std::string name;
  return name;
}

std::vector<std::string> fixture_paths()
{
  const std::filesystem::path dir = std::filesystem::path(data_dir()) / "degenerate";
  std::vector<std::string> paths;
  if (!selected_fixture().empty()) {
    const auto p = dir / (selected_fixture() + ".json");
    if (!std::filesystem::exists(p)) throw std::runtime_error("no fixture " + p.string());
    paths.push_back(p.string());
    return paths;
  }
  for (const auto& entry : std::filesystem::directory_iterator(dir))
    if (entry.path().extension() == ".json") paths.push_back(entry.path().string());
  std::sort(paths.begin(), paths.end());
  return paths;
}

std::uint64_t test_scale()
{
  const char* v = std::getenv("STAIRCAST_TEST_SCALE");
  const long long k = v ? std::atoll(v) : 1;
  return k > 0 ? static_cast<std::uint64_t>(k) : 1;
}

}  // namespace staircast_test

int main(int argc, char* argv[])
{
  Catch::Session runner;
  using namespace Catch::clara;
  auto cli = runner.cli() | Opt(staircast_test::selected_fixture(), "name")["--fixture"]("run one degenerate fixture");
  runner.cli(cli);
  const int rc = runner.applyCommandLine(argc, argv);
  if (rc != 0) return rc;
  return runner.run();
}
