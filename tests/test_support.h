// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#ifndef STAIRCAST_TESTS_TEST_SUPPORT_H
#define STAIRCAST_TESTS_TEST_SUPPORT_H

#include <string>
#include <vector>

namespace staircast_test {

// The folder of tests/data (set by CMake) and the fixture chosen with --fixture NAME (empty: all of them).
std::string data_dir();
std::string& selected_fixture();
// Paths of the degenerate fixtures to run: the selected one, or every tests/data/degenerate/*.json, sorted.
std::vector<std::string> fixture_paths();

}  // namespace staircast_test

#endif
