// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What a fuzz target shares with its two drivers: a failure aborts under libFuzzer and is counted by the
// corpus replay (regression_main.cpp, which defines both hooks); with staircast_fuzz_verbose set (the replay's
// --print) a target prints every case it decodes. Included by one translation unit per executable.
#ifndef STAIRCAST_TESTS_FUZZ_FUZZ_HOOKS_H
#define STAIRCAST_TESTS_FUZZ_FUZZ_HOOKS_H

#include <cstdlib>

extern "C" void staircast_fuzz_failure();
extern "C" int staircast_fuzz_verbose;
#ifdef STAIRCAST_LIBFUZZER
extern "C" void staircast_fuzz_failure() { std::abort(); }
extern "C" {
int staircast_fuzz_verbose = 0;
}
#endif

#endif
