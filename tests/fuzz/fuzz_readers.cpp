// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Fuzz target (libFuzzer) of the readers, the only code that takes bytes from outside: arbitrary bytes as a
// rectangles CSV, a rays CSV, a scene JSON or a scene JSON with materials (the first byte chooses, and the
// block size of the CSV readers, so that blocks end inside numbers and lines). Each must either return data
// that satisfies its contract (rectangles with xmin <= xmax and ymin <= ymax inside the box, finite numbers,
// rays with a non-zero direction) or throw Input_error; any other exception, a crash, a hang or a sanitizer
// report is a finding.
#include "fuzz_hooks.h"

#include <staircast/io/optical_scene_io.h>
#include <staircast/io/scene_io.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>
#include <vector>

using namespace staircast;


namespace {

bool is_finite(double v) { return std::isfinite(v); }

bool valid_scene(const Scene_2<double>& s)
{
  for (const auto& r : s.rectangles())
    if (!is_finite(r.xmin) || !is_finite(r.ymin) || !is_finite(r.xmax) || !is_finite(r.ymax) || !r.is_valid() || !s.box().contains(r)) return false;
  return !s.rectangles().empty();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  if (size == 0) return 0;
  const unsigned mode = data[0] % 4;
  const std::size_t block = data[0] < 128 ? 1 + data[0] % 61 : internal::Line_reader<internal::Memory_source>::default_block;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  bool ok = true;
  try {
    switch (mode) {
      case 0: ok = valid_scene(read_scene_csv_text<double>("fuzz.csv", text, Number_reading::nearest_double, block)); break;
      case 1: {
        Ray_reader<double, internal::Memory_source> reader("fuzz.csv", text, Number_reading::nearest_double, block);
        std::vector<Query_ray_2<double>> rays;
        while (reader.read(rays, 7) > 0) {
        }
        for (const auto& r : rays) ok = ok && is_finite(r.ox) && is_finite(r.oy) && is_finite(r.dx) && is_finite(r.dy) && !r.has_zero_direction();
        break;
      }
      case 2: ok = valid_scene(read_scene_json_text<double>("fuzz.json", text)); break;
      default: {
        const auto s = read_optical_scene_json_text<double>("fuzz.json", text);
        ok = valid_scene(s.geometry) && s.material_of.size() == s.geometry.size();
        for (std::size_t m : s.material_of) ok = ok && m < s.materials.size();
        break;
      }
    }
  } catch (const Input_error&) {
    return 0;  // one FILE:LINE error: what bad input must get
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fuzz_readers: mode %u: not an Input_error: %s\n", mode, e.what());
    staircast_fuzz_failure();
    return 0;
  }
  if (!ok) {
    std::fprintf(stderr, "fuzz_readers: mode %u: data that breaks the readers' contract\n", mode);
    staircast_fuzz_failure();
  }
  return 0;
}
