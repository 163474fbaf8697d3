// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef STAIRCAST_TESTS_TEST_SUPPORT_H
#define STAIRCAST_TESTS_TEST_SUPPORT_H

#include <cstdint>
#include <string>
#include <vector>

namespace staircast_test {

// The folder of tests/data (set by CMake) and the fixture chosen with --fixture NAME (empty: all of them).
std::string data_dir();
// The real VLSI scenes of the repository (scenes/real/).
std::string real_scene_dir();
std::string& selected_fixture();
// Paths of the degenerate fixtures to run: the selected one, or every tests/data/degenerate/*.json, sorted.
std::vector<std::string> fixture_paths();
// Multiplier of the number of generated scenes in the long cross-checks: the environment variable
// STAIRCAST_TEST_SCALE (default 1), for the longer runs documented in docs/robustness.md.
std::uint64_t test_scale();

}  // namespace staircast_test

#endif
