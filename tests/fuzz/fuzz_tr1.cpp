// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Differential fuzz target (libFuzzer): bytes -> a small scene and a ray, built from a table of numbers full
// of ties (0, 1, 0.1, 0.3, 1/3 rounded, subnormals, huge values); aborts when TR1 under epick or epeck (epick also with the paper's Mf-piece steps) gives
// another answer (kind, rectangle, feature) than TR2 under the exact kernel, in either mode, or when TR1
// under double returns a point outside the box, a NaN or a negative t.
//   clang++-14 -fsanitize=fuzzer,address,undefined ... ; ./fuzz_tr1 -max_total_time=60 tests/fuzz/corpus
#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/kernel/number_io.h>
#include <staircast/trace/Brute_force_tracer_2.h>
#include <staircast/trace/Staircase_tracer_2.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

using namespace staircast;

namespace {

void print_input(const std::vector<Rectangle_2<double>>& rects, const Query_ray_2<double>& ray)
{
  for (const auto& r : rects) std::fprintf(stderr, "  rect %a %a %a %a\n", r.xmin, r.ymin, r.xmax, r.ymax);
  std::fprintf(stderr, "  ray %a %a %a %a\n", ray.ox, ray.oy, ray.dx, ray.dy);
}

const double table[32] = {0, 1, 2, 3, 0.1, 0.3, 0.7, 1.0 / 3, 2.0 / 3, -1, -0.1, 0.5, 0.25, 4, 5, 7,
                          1e-300, 3e-300, 0x1p-1074, 0x1p-1070, 1e300, 3e300, 0.2, 0.6, 0.9, 1.5, 2.5, 6, 1e-8, 1 + 1e-15, -2, 8};

struct Reader {
  const std::uint8_t* data;
  std::size_t size, at = 0;
  std::uint8_t byte() { return at < size ? data[at++] : 0; }
  double number() { return table[byte() % 32]; }
};

template <class K>
Query_ray_2<typename K::FT> convert(const Query_ray_2<double>& r)
{
  using FT = typename K::FT;
  return Query_ray_2<FT>(FT(r.ox), FT(r.oy), FT(r.dx), FT(r.dy));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
  Reader in{data, size};
  const std::size_t n = 1 + in.byte() % 8;
  std::vector<Rectangle_2<double>> rects;
  for (std::size_t i = 0; i < n; ++i) {
    double x0 = in.number(), x1 = in.number(), y0 = in.number(), y1 = in.number();
    if (x1 < x0) std::swap(x0, x1);
    if (y1 < y0) std::swap(y0, y1);
    rects.push_back({x0, y0, x1, y1});
  }
  const Query_ray_2<double> ray(in.number(), in.number(), in.number() - in.number(), in.number() - in.number());
  if (ray.has_zero_direction()) return 0;
  const Scene_2<double> scene(rects);

  using Exact = Ray_shooting_traits_2<Kernel_exact>;
  const Brute_force_tracer_2<Exact> oracle(convert_scene<Kernel_exact::FT>(scene));
  // epick walks asking for memory ahead and looking ahead along the line, as on structures beyond the
  // caches (large_from_bytes = lookahead_from_bytes = 0); epeck walks without (the default on scenes this
  // small): both paths are checked against the oracle.
  Tracer_options ahead;
  ahead.large_from_bytes = 0;
  ahead.lookahead_from_bytes = 0;
  ahead.pieces_from_bytes = 0;  // and walked in pieces, one from every anchor row (column) the line crosses
  ahead.piece_lines = 1;
  const Staircase_tracer_2<Ray_shooting_traits_2<Kernel_epick>> epick(scene, ahead);
  Tracer_options paper_steps;
  paper_steps.narrowing = Narrowing::mf_pieces;
  const Staircase_tracer_2<Ray_shooting_traits_2<Kernel_epick>> epick_pieces(scene, paper_steps);
  const Staircase_tracer_2<Ray_shooting_traits_2<Kernel_epeck>> epeck(convert_scene<Kernel_epeck::FT>(scene));
  const Staircase_tracer_2<Ray_shooting_traits_2<Kernel_double>> plain(scene);
  for (Origin_mode mode : {Origin_mode::closed, Origin_mode::exclude_origin}) {
    const auto want = oracle.first_hit(convert<Kernel_exact>(ray), mode);
    const auto a = epick.first_hit(ray, mode);
    const auto b = epeck.first_hit(convert<Kernel_epeck>(ray), mode);
    const auto c = epick_pieces.first_hit(ray, mode);
    const auto same = [&](const auto& h) {
      return h.kind() == want.kind() && h.feature() == want.feature() && (!h.is_hit() || h.rectangle() == want.rectangle());
    };
    if (!same(a) || !same(b) || !same(c)) {
      std::fprintf(stderr, "TR1 differs from the exact TR2 (mode %d): epick %s, epeck %s, epick by Mf pieces %s, oracle %s\n", int(mode),
                   to_string(a.feature()), to_string(b.feature()), to_string(c.feature()), to_string(want.feature()));
      print_input(rects, ray);
      std::abort();
    }
    // The double kernel may answer wrongly (a rounded side test can even pick a line almost parallel to the
    // ray, and t then overflows); but nothing may be NaN and its point must lie in the box.
    const auto d = plain.first_hit(ray, mode);
    if (!d.is_miss() && (std::isnan(d.t()) || d.t() < 0 || !std::isfinite(d.x()) || !std::isfinite(d.y()) ||
                         !scene.box().contains(d.x(), d.y()))) {
      std::fprintf(stderr, "double kernel (mode %d): %s t %a x %a y %a\n", int(mode), to_string(d.feature()), d.t(), d.x(), d.y());
      print_input(rects, ray);
      std::abort();
    }
  }
  return 0;
}
