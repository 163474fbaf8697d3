// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Runs the fuzz target on files (the kept corpus: inputs that once failed, and seeds) without libFuzzer, so
// that every compiler and the sanitizer build replay them as ordinary tests. Fails when an input differs
// from the oracle, and when it was given no input at all.
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size);

namespace {
int failures_in_input = 0;
}

extern "C" void staircast_fuzz_failure() { ++failures_in_input; }
extern "C" {
int staircast_fuzz_verbose = 0;
}

// fuzz_tr1_replay [--print] FILE...   (--print: the decoded scenes and rays of every input)
int main(int argc, char** argv)
{
  int files = 0, failed = 0, first = 1;
  if (argc > 1 && std::string(argv[1]) == "--print") {
    staircast_fuzz_verbose = 1;
    first = 2;
  }
  for (int i = first; i < argc; ++i) {
    std::ifstream in(argv[i], std::ios::binary);
    if (!in) {
      std::fprintf(stderr, "cannot read %s\n", argv[i]);
      return 1;
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    failures_in_input = 0;
    LLVMFuzzerTestOneInput(bytes.data(), bytes.size());
    if (failures_in_input > 0) {
      std::fprintf(stderr, "FAILED: %s\n", argv[i]);
      ++failed;
    }
    ++files;
  }
  std::printf("%d corpus inputs replayed: %d passed, %d failed\n", files, files - failed, failed);
  if (files == 0) {
    std::fprintf(stderr, "no corpus inputs given\n");
    return 1;
  }
  return failed == 0 ? 0 : 1;
}
