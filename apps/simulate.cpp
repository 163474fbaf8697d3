// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `staircast simulate` (docs/simulate.md): paths through a scene with materials, as CSV, a summary, an SVG,
// and with --compare the bounce where each path leaves the exact one.
#include "commands.h"
#include "kernel_dispatch.h"
#include "output_file.h"

#include <staircast/io/optical_scene_io.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/simulate/Optical_scene_2.h>

#include <algorithm>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

namespace staircast_app {

extern template Sim_result simulate_scene<staircast::Kernel_double>(const Simulate_args&, const Path_sink&);
extern template Sim_result simulate_scene<staircast::Kernel_epick>(const Simulate_args&, const Path_sink&);
extern template Sim_result simulate_scene<staircast::Kernel_epeck>(const Simulate_args&, const Path_sink&);
extern template Sim_result simulate_scene<staircast::Kernel_exact>(const Simulate_args&, const Path_sink&);
Sim_result simulate_with_sqrt_kernel(const Simulate_args&, const Path_sink&);  // apps/kernel_epeck_sqrt.cpp

Sim_result simulate_by_kernel(const std::string& kernel, const Simulate_args& a, const Path_sink& sink)
{
  // Refraction needs square roots: an exact kernel asked for a scene with glass is the square-root one.
  if ((kernel == "epeck" || kernel == "exact") && staircast::read_optical_scene<double>(a.scene).uses(staircast::Material_type::glass))
    return simulate_with_sqrt_kernel(a, sink);
  return dispatch_kernel(kernel, [&](auto k) { return simulate_scene<decltype(k)>(a, sink); });
}

Path_divergence divergence(const Sim_path& p, const Sim_path& exact)
{
  Path_divergence d;
  const std::size_t n = std::min(p.events.size(), exact.events.size());
  for (std::size_t i = 0; i < n; ++i) {
    const Sim_event& a = p.events[i];
    const Sim_event& b = exact.events[i];
    // Square-root kernel points are decimals marked '~': those compare as nearest doubles.
    const bool approximate = a.x_exact[0] == '~' || b.x_exact[0] == '~' || a.y_exact[0] == '~' || b.y_exact[0] == '~';
    const bool same = approximate ? a.x == b.x && a.y == b.y : a.x_exact == b.x_exact && a.y_exact == b.y_exact;
    if (d.first_inexact < 0 && !same) d.first_inexact = static_cast<long long>(i);
    if (a.rect != b.rect || a.feature != b.feature) {
      d.first_divergent = static_cast<long long>(i);
      return d;
    }
  }
  if (p.events.size() != exact.events.size() || p.end != exact.end) d.first_divergent = static_cast<long long>(n);
  return d;
}

namespace {

std::string material_colour(staircast::Material_type t)
{
  switch (t) {
    case staircast::Material_type::absorber: return "#6b6b6b";
    case staircast::Material_type::mirror: return "#5aa0e6";
    case staircast::Material_type::glass: return "#9be3c8";
  }
  return "#000";
}

std::string svg_picture(const staircast::Optical_scene_2<double>& scene, const Sim_result& r)
{
  const auto& box = scene.geometry.box();
  const double w = box.xmax - box.xmin, h = box.ymax - box.ymin;
  const double scale = 760.0 / std::max(w > 0 ? w : 1.0, h > 0 ? h : 1.0);
  const auto X = [&](double x) { return 20 + (x - box.xmin) * scale; };
  const auto Y = [&](double y) { return 20 + (box.ymax - y) * scale; };
  std::ostringstream out;
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='" << X(box.xmax) + 20 << "' height='" << Y(box.ymin) + 20
      << "'>\n<rect width='100%' height='100%' fill='white'/>\n<rect x='" << X(box.xmin) << "' y='" << Y(box.ymax) << "' width='"
      << w * scale << "' height='" << h * scale << "' fill='none' stroke='#bbb'/>\n";
  for (std::size_t i = 0; i < scene.geometry.size(); ++i) {
    const auto& q = scene.geometry.rectangle(i);
    out << "<rect x='" << X(q.xmin) << "' y='" << Y(q.ymax) << "' width='" << std::max(0.5, (q.xmax - q.xmin) * scale) << "' height='"
        << std::max(0.5, (q.ymax - q.ymin) * scale) << "' fill='" << material_colour(scene.material(i).type) << "' stroke='#333' stroke-width='0.5'/>\n";
  }
  for (const auto& piece : r.sides)
    out << "<line x1='" << X(piece.x0) << "' y1='" << Y(piece.y0) << "' x2='" << X(piece.x1) << "' y2='" << Y(piece.y1) << "' stroke='"
        << (piece.lit ? "#ffb000" : "#202040") << "' stroke-width='2.5'/>\n";
  const auto rays = scene.emitted_rays();
  for (std::size_t k = 0; k < r.paths.size(); ++k) {
    out << "<polyline fill='none' stroke='#d62728' stroke-width='0.8' stroke-opacity='0.8' points='" << X(rays[k].ox) << ',' << Y(rays[k].oy);
    for (const auto& e : r.paths[k].events) out << ' ' << X(e.x) << ',' << Y(e.y);
    out << "'/>\n";
  }
  if (!scene.lights.empty())
    for (const auto& p : r.paths)
      for (const auto& e : p.events)
        if (e.rect >= 0 && e.feature != staircast::Hit_feature::inside)
          out << "<circle cx='" << X(e.x) << "' cy='" << Y(e.y) << "' r='2.2' fill='" << (e.lit ? "#2ca02c" : "#999") << "'/>\n";
  for (const auto& l : scene.lights)
    out << "<circle cx='" << X(l.x) << "' cy='" << Y(l.y) << "' r='6' fill='#ffd700' stroke='#a80'/>\n";
  out << "</svg>\n";
  return out.str();
}

// The summary's rows: the first 40 paths, and the divergence counts of all.
struct Summary {
  std::ostringstream rows;
  std::size_t shown = 0, inexact = 0, diverged = 0;
};

void summarise(Summary& s, std::size_t k, const Sim_path& p, const Sim_path* exact)
{
  std::optional<Path_divergence> d;
  if (exact) {
    d = divergence(p, *exact);
    s.inexact += d->first_inexact >= 0;
    s.diverged += d->first_divergent >= 0;
  }
  if (s.shown == 40) return;
  ++s.shown;
  unsigned lit = 0;
  for (const auto& e : p.events) lit += e.lit > 0;
  s.rows << std::left << std::setw(6) << k << std::right << std::setw(9) << p.events.size() << std::setw(11) << p.end << std::setw(6) << lit;
  if (d)
    s.rows << std::setw(15) << (d->first_inexact < 0 ? std::string("never") : std::to_string(d->first_inexact)) << std::setw(17)
           << (d->first_divergent < 0 ? std::string("never") : std::to_string(d->first_divergent));
  s.rows << '\n';
}

void write_path(std::ostream& csv, std::size_t k, const Sim_path& p, bool exact_columns)
{
  std::string text;
  for (std::size_t b = 0; b < p.events.size(); ++b) {
    const Sim_event& e = p.events[b];
    text += std::to_string(k) + ',' + std::to_string(b) + ',' + std::to_string(e.rect) + ',' + staircast::to_string(e.feature) + ',' +
            staircast::shortest_decimal(e.x) + ',' + staircast::shortest_decimal(e.y);
    if (exact_columns) text += ',' + e.x_exact + ',' + e.y_exact;
    text += '\n';
  }
  csv << text;
}

}  // namespace

// The paths file is written as the paths are simulated (memory does not grow with the number of emitted
// rays), except with --svg, whose picture needs every path. Both files are opened before either is
// written, and a failure leaves neither.
int run_simulate(const Simulate_args& a)
{
  Sim_result reference;
  if (a.compare) reference = simulate_by_kernel("exact", a);
  const bool picture = !a.svg.empty();
  std::optional<Output_file> svg_file;
  if (picture) svg_file.emplace(a.svg);
  Output_file out(a.out);
  Summary summary;
  bool header = false;
  const auto write = [&](std::size_t k, const Sim_path& p, bool exact_columns) {
    if (!header) {
      out.stream() << "ray,bounce,rect,feature,x,y" << (exact_columns ? ",x_exact,y_exact" : "") << '\n';
      header = true;
    }
    write_path(out.stream(), k, p, exact_columns);
    summarise(summary, k, p, a.compare ? &reference.paths.at(k) : nullptr);
  };
  // Whether this kernel's paths carry exact columns is known once the first path arrives: its kernel's.
  const bool exact_columns = a.kernel != "double" && a.kernel != "epick";
  Sim_result r;
  if (picture) {
    r = simulate_by_kernel(a.kernel, a);
    for (std::size_t k = 0; k < r.paths.size(); ++k) write(k, r.paths[k], r.exact_kernel);
    svg_file->stream() << svg_picture(staircast::read_optical_scene<double>(a.scene), r);
  } else {
    r = simulate_by_kernel(a.kernel, a, [&](std::size_t k, const Sim_path& p) { write(k, p, exact_columns); });
  }
  if (!header) out.stream() << "ray,bounce,rect,feature,x,y" << (r.exact_kernel ? ",x_exact,y_exact" : "") << '\n';
  if (svg_file) svg_file->commit();
  if (!a.out.empty()) out.commit();

  std::ostream& text = a.out.empty() ? std::cerr : std::cout;
  text << "staircast simulate: " << r.path_count << " emitted rays, kernel " << r.kernel << ", method " << a.method << "; " << r.queries
       << " first-hit queries, " << r.shadow_queries << " shadow queries (" << r.picture_shadow_queries << " more for the picture), "
       << r.refractions << " refractions, " << std::fixed << std::setprecision(3) << r.seconds * 1e3 << " ms\n";
  text << std::left << std::setw(6) << "ray" << std::right << std::setw(9) << "events" << std::setw(11) << "end" << std::setw(6) << "lit";
  if (a.compare) text << std::setw(15) << "first_inexact" << std::setw(17) << "first_divergent";
  text << '\n' << summary.rows.str();
  if (r.path_count > summary.shown) text << "(" << r.path_count - summary.shown << " more rays in the CSV)\n";
  if (a.compare)
    text << "against the exact kernel: " << summary.inexact << " of " << r.path_count << " paths leave the exact points, " << summary.diverged
         << " leave the exact sequence of rectangles and features\n";
  return 0;
}

}  // namespace staircast_app
