// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `staircast judge`: another tracer's answers decided exactly (docs/judge.md). Reads the scene, the rays and
// the answers (ray,rect[,t[,x,y]]), judges every ray with validate/Judge_2.h, writes one verdict line per ray
// and prints a summary by verdict. Exit 0 when every answer is right, 1 when some are not, 2 on bad input.
#include "commands.h"
#include "output_file.h"

#include <staircast/io/Input_error.h>
#include <staircast/io/internal/Csv_rows.h>
#include <staircast/io/internal/Line_reader.h>
#include <staircast/io/number_text.h>
#include <staircast/kernel/number_conversions.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/Judge_2.h>
#include <staircast/validate/hard_cases.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <optional>
#include <vector>

namespace staircast_app {

namespace {

using staircast::Claimed_hit;
using staircast::Input_error;

// The columns a hits file may have, chosen by its header line.
template <std::size_t N>
std::vector<Claimed_hit> read_hits_rows(staircast::internal::Line_reader<staircast::internal::File_source>& lines, const std::string& path,
                                        const std::array<const char*, N>& columns, std::size_t rays, std::size_t rectangles)
{
  staircast::internal::Number_rows<double, N, staircast::internal::File_source> rows(lines, columns, staircast::Number_reading::nearest_double);
  std::vector<Claimed_hit> hits(rays);
  std::vector<long> line_of(rays, 0);
  std::array<double, N> v;
  long line = 0;
  const auto integer = [&](double x, const char* column) {
    if (!(x == std::floor(x)) || std::fabs(x) > 9e15) throw Input_error(path, line, std::string("column ") + column + ": not an integer");
    return static_cast<long long>(x);
  };
  while (rows.next(v, line)) {
    const long long ray = integer(v[0], "ray"), rect = integer(v[1], "rect");
    if (ray < 0 || static_cast<std::size_t>(ray) >= rays)
      throw Input_error(path, line, "ray " + std::to_string(ray) + " is not one of the " + std::to_string(rays) + " rays (0 to " + std::to_string(rays - 1) + ")");
    if (rect < -1 || (rect >= 0 && static_cast<std::size_t>(rect) >= rectangles))
      throw Input_error(path, line, "rect " + std::to_string(rect) + " is not -1 (no hit) or one of the " + std::to_string(rectangles) + " rectangles");
    if (line_of[static_cast<std::size_t>(ray)] != 0)
      throw Input_error(path, line, "ray " + std::to_string(ray) + " is answered twice (first on line " + std::to_string(line_of[static_cast<std::size_t>(ray)]) + ")");
    line_of[static_cast<std::size_t>(ray)] = line;
    Claimed_hit& h = hits[static_cast<std::size_t>(ray)];
    h.rect = rect < 0 ? Claimed_hit::none : static_cast<std::size_t>(rect);
    if constexpr (N >= 3) h.t = v[2];
  }
  for (std::size_t i = 0; i < rays; ++i)
    if (line_of[i] == 0) throw Input_error(path, 0, "ray " + std::to_string(i) + " has no answer");
  return hits;
}

std::vector<Claimed_hit> read_hits(const std::string& path, std::size_t rays, std::size_t rectangles)
{
  // The header decides the columns: ray,rect | ray,rect,t | ray,rect,t,x,y (x and y are read, not judged).
  std::string header;
  {
    staircast::internal::File_source probe(path);
    staircast::internal::Line_reader<staircast::internal::File_source> lines(probe, staircast::max_line_length);
    std::string_view l;
    while (lines.next(l)) {
      const std::string_view t = staircast::internal::trim(l);
      if (t.empty() || t[0] == '#') continue;
      header = std::string(t);
      break;
    }
  }
  staircast::internal::File_source file(path);
  staircast::internal::Line_reader<staircast::internal::File_source> lines(file, staircast::max_line_length);
  if (header.rfind("ray,rect,t,x,y", 0) == 0) return read_hits_rows<5>(lines, path, {"ray", "rect", "t", "x", "y"}, rays, rectangles);
  if (header.rfind("ray,rect,t", 0) == 0) return read_hits_rows<3>(lines, path, {"ray", "rect", "t"}, rays, rectangles);
  return read_hits_rows<2>(lines, path, {"ray", "rect"}, rays, rectangles);
}

std::string rect_text(std::size_t r) { return r == Claimed_hit::none ? "-1" : std::to_string(r); }

}  // namespace

int run_judge(const Judge_args& a)
{
  const staircast::Scene_2<double> scene = staircast::read_scene<double>(a.scene);
  const std::vector<staircast::Query_ray_2<double>> rays = staircast::read_rays<double>(a.rays);
  const std::vector<Claimed_hit> hits = read_hits(a.hits, rays.size(), scene.size());
  staircast::Judge_options options;
  options.ties = a.ties == "least" ? staircast::Tie_rule::least : staircast::Tie_rule::any;
  options.t_tolerance = a.t_tolerance;
  const std::vector<staircast::Judged_ray> judged = staircast::judge(scene, rays, hits, options);
  const staircast::Judge_summary s = staircast::summarize(judged, options);

  Output_file out(a.out);
  out.stream() << "ray,verdict,their_rect,rect,t_exact\n";
  for (std::size_t i = 0; i < judged.size(); ++i) {
    const auto& j = judged[i];
    out.stream() << i << ',' << staircast::to_string(j.verdict) << ',' << rect_text(j.their_rect) << ',' << rect_text(j.rect) << ','
                 << (j.t_exact ? staircast::exact_fraction(*j.t_exact) : std::string()) << '\n';
  }
  out.commit();
  std::ostream& summary = a.out.empty() ? std::cerr : std::cout;
  summary << "staircast judge: " << s.rays << " rays, " << s.wrong << " wrong under --ties " << a.ties << " (" << s.wrong_origin_on_rectangle
          << " of them with the origin on or in a rectangle)\n";
  for (staircast::Verdict v : staircast::all_verdicts()) {
    const auto k = static_cast<std::size_t>(v);
    summary << "  " << staircast::to_string(v) << ": " << s.by_verdict[k];
    if (s.origin_on_rectangle[k]) summary << " (" << s.origin_on_rectangle[k] << " with the origin on or in a rectangle)";
    summary << '\n';
  }
  return s.wrong == 0 ? 0 : 1;
}

int run_generate_hard(const std::string& dir, std::uint64_t seed, const std::string& placed_layout)
{
  std::optional<staircast::Scene_2<double>> placed;
  if (!placed_layout.empty()) placed = staircast::read_scene<double>(placed_layout);
  const std::vector<staircast::Hard_family> families = staircast::hard_families(seed, placed ? &*placed : nullptr);
  std::filesystem::create_directories(dir);
  using Exact = staircast::Ray_shooting_traits_2<staircast::Kernel_exact>;
  using Q = CGAL::Exact_rational;
  std::ostringstream readme;
  readme << "# Hard cases for a ray tracer among axis-parallel rectangles\n\n"
         << "Written by `staircast generate hard --seed " << seed << "`. One folder per family: `scene.csv` (rectangles "
            "xmin,ymin,xmax,ymax), `rays.csv` (ox,oy,dx,dy: the ray o + t d, t >= 0) and `expected.csv`, the exact first hits "
            "(ray,rect,feature,t_exact,t: the rectangle hit first, the least index among those met at the same t, -1 for none; "
            "t_exact as a fraction, t its nearest double). Every number is written so that it reads back exactly.\n\n"
         << "To judge a tracer: trace each family's rays through its scene, write `ray,rect` (or `ray,rect,t`) per ray, and run\n\n"
            "    staircast judge FAMILY/scene.csv --rays FAMILY/rays.csv --hits YOURS.csv [--ties least]\n\n"
            "which decides every answer exactly and names the wrong ones (docs/judge.md). A ray whose origin lies on or in a "
            "rectangle hits it at t = 0.\n\n| family | rectangles | rays | what it tests |\n|---|---:|---:|---|\n";
  for (const auto& f : families) {
    const std::string folder = dir + "/" + f.name;
    std::filesystem::create_directories(folder);
    // The scene as scene.csv reads back: its bounding box (the answers' rectangles do not depend on the box).
    const staircast::Scene_2<double> scene(f.scene.rectangles());
    {
      Output_file out(folder + "/scene.csv");
      write_scene(out.stream(), scene, false);
      out.commit();
    }
    {
      Output_file out(folder + "/rays.csv");
      write_rays(out.stream(), f.rays);
      out.commit();
    }
    const staircast::Brute_force_tracer_2<Exact> oracle(staircast::convert_scene<Q>(scene));
    Output_file out(folder + "/expected.csv");
    out.stream() << "ray,rect,feature,t_exact,t\n";
    for (std::size_t i = 0; i < f.rays.size(); ++i) {
      const auto& r = f.rays[i];
      const auto h = oracle.first_hit(staircast::Query_ray_2<Q>(Q(r.ox), Q(r.oy), Q(r.dx), Q(r.dy)));
      out.stream() << i << ',' << (h.is_hit() ? std::to_string(h.rectangle()) : std::string("-1")) << ','
                   << (h.is_hit() ? staircast::to_string(h.feature()) : "none") << ','
                   << (h.is_hit() ? staircast::exact_fraction(h.t()) : std::string()) << ','
                   << (h.is_hit() ? staircast::shortest_decimal(staircast::nearest_double(h.t())) : std::string()) << '\n';
    }
    out.commit();
    readme << "| `" << f.name << "` | " << scene.size() << " | " << f.rays.size() << " | " << f.what << " |\n";
  }
  Output_file out(dir + "/README.md");
  out.stream() << readme.str();
  out.commit();
  std::cout << "staircast generate hard: " << families.size() << " families in " << dir << '\n';
  return 0;
}

}  // namespace staircast_app
