// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "picture.h"

#include <staircast/kernel/Ray_shooting_traits_2.h>
#include <staircast/kernel/Supported_kernels.h>
#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/trace/Staircase_tracer_2.h>
#include <staircast/validate/generators.h>

#include <fstream>
#include <sstream>
#include <stdexcept>
#include <vector>

namespace staircast_app {

namespace {

using staircast::Rectangle_2;
using staircast::Scene_2;
using Partition = staircast::Staircase_partition_2<double>;
using Point = std::pair<double, double>;

// Region k's polygon in real coordinates: Eu(k), then El(k) backwards. Canonical quadrant: no reflection.
std::vector<Point> region_polygon(const Partition& p, Partition::Index k)
{
  std::vector<Point> poly;
  const auto& keys = p.keys();
  const auto at = [&](Partition::Index v) { return Point(keys.x_value(p.vertex_x(v)), keys.y_value(p.vertex_y(v))); };
  for (const auto* v = p.upper_begin(k); v != p.upper_end(k); ++v) poly.push_back(at(*v));
  for (const auto* v = p.lower_end(k); v != p.lower_begin(k);) poly.push_back(at(*--v));
  return poly;
}

bool inside(const std::vector<Point>& poly, Point q)
{
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const auto& a = poly[i];
    const auto& b = poly[j];
    if ((a.second > q.second) != (b.second > q.second) &&
        q.first < (b.first - a.first) * (q.second - a.second) / (b.second - a.second) + a.first)
      in = !in;
  }
  return in;
}

class Svg {
 public:
  Svg(const Rectangle_2<double>& box, double size) : box_(box), scale_(size / std::max(box.xmax - box.xmin, box.ymax - box.ymin))
  {
    s_ << "<svg xmlns='http://www.w3.org/2000/svg' width='" << X(box.xmax) + 20 << "' height='" << Y(box.ymin) + 20
       << "' font-family='Helvetica' font-size='11'>\n<rect width='100%' height='100%' fill='white'/>\n";
  }
  double X(double x) const { return 10 + (x - box_.xmin) * scale_; }
  double Y(double y) const { return 10 + (box_.ymax - y) * scale_; }
  void polygon(const std::vector<Point>& pts, const std::string& style)
  {
    s_ << "<polygon points='";
    for (const auto& p : pts) s_ << X(p.first) << ',' << Y(p.second) << ' ';
    s_ << "' style='" << style << "'/>\n";
  }
  void line(Point a, Point b, const std::string& style)
  {
    s_ << "<line x1='" << X(a.first) << "' y1='" << Y(a.second) << "' x2='" << X(b.first) << "' y2='" << Y(b.second) << "' style='" << style
       << "'/>\n";
  }
  void text(Point a, const std::string& t, const std::string& style = "")
  {
    s_ << "<text x='" << X(a.first) << "' y='" << Y(a.second) << "' style='" << style << "'>" << t << "</text>\n";
  }
  std::string str() const { return s_.str() + "</svg>\n"; }

 private:
  Rectangle_2<double> box_;
  double scale_;
  std::ostringstream s_;
};

const char* const region_fill[] = {"#f3f0e0", "#e4eef7", "#eaf4e4", "#f6e8ee", "#efe9f6", "#f7f1e6"};

std::string draw(const Scene_2<double>& scene, const std::vector<staircast::Query_ray_2<double>>& rays, const std::string& title)
{
  const Partition p(scene, staircast::Quadrant_2::all()[0], staircast::Partition_options{true});
  using Traits = staircast::Ray_shooting_traits_2<staircast::Kernel_epick>;
  const staircast::Staircase_tracer_2<Traits> tracer(scene);
  Svg svg(scene.box(), 620);
  std::vector<std::vector<Point>> polys;
  for (std::size_t k = 0; k < p.region_count(); ++k) polys.push_back(region_polygon(p, static_cast<Partition::Index>(k)));
  // The regions each ray crosses, found by sampling the segment from the origin to its answer.
  std::vector<bool> crossed(polys.size(), false);
  std::vector<std::pair<Point, Point>> segments;
  for (const auto& r : rays) {
    const auto h = tracer.first_hit(r);
    const Point a(r.ox, r.oy), b(h.x(), h.y());
    segments.emplace_back(a, b);
    for (int i = 0; i <= 4000; ++i) {
      const double f = i / 4000.0;
      const Point q(a.first + f * (b.first - a.first), a.second + f * (b.second - a.second));
      for (std::size_t k = 0; k < polys.size(); ++k)
        if (inside(polys[k], q)) crossed[k] = true;
    }
  }
  for (std::size_t k = 0; k < polys.size(); ++k)
    svg.polygon(polys[k], std::string("fill:") + (crossed[k] ? "#ffd27a" : region_fill[k % 6]) + ";stroke:none");
  for (const auto& r : scene.rectangles())
    svg.polygon({{r.xmin, r.ymin}, {r.xmax, r.ymin}, {r.xmax, r.ymax}, {r.xmin, r.ymax}}, "fill:#8a8a8a;stroke:#333;stroke-width:0.6");
  // Edges: a wall when it lies on its owner's side, an extension otherwise (docs/algorithm.md section 3).
  const auto& keys = p.keys();
  for (std::size_t v = 0; v < p.vertex_count(); ++v)
    for (const staircast::Direction d : {staircast::Direction::east, staircast::Direction::north}) {
      const auto e = Partition::edge_id(static_cast<Partition::Index>(v), d);
      if (!p.edge_exists(e)) continue;
      const auto w = p.edge_target(e);
      const Point a(keys.x_value(p.vertex_x(static_cast<Partition::Index>(v))), keys.y_value(p.vertex_y(static_cast<Partition::Index>(v))));
      const Point b(keys.x_value(p.vertex_x(w)), keys.y_value(p.vertex_y(w)));
      const auto owner = p.edge_owner(e);
      bool wall = owner < 0;
      if (owner >= 0) {
        const auto& r = scene.rectangle(static_cast<std::size_t>(owner));
        const double mx = 0.5 * (a.first + b.first), my = 0.5 * (a.second + b.second);
        wall = d == staircast::Direction::east ? (my == r.ymax && mx >= r.xmin && mx <= r.xmax) : (mx == r.xmin && my >= r.ymin && my <= r.ymax);
      }
      svg.line(a, b, wall ? "stroke:#000;stroke-width:2.2" : "stroke:#1d5fa8;stroke-width:1;stroke-dasharray:5,3");
    }
  for (const auto& [a, b] : segments) {
    svg.line(a, b, "stroke:#d62728;stroke-width:1.6");
    svg.text(a, "o", "fill:#d62728");
  }
  svg.text({scene.box().xmin, scene.box().ymax}, title, "font-size:13px");
  return svg.str();
}

}  // namespace

std::string write_partition_pictures(const std::string& dir)
{
  std::ostringstream md;
  const auto write = [&](const std::string& file, const std::string& svg) {
    std::ofstream out(dir + "/" + file);
    out << svg;
    if (!out) throw std::runtime_error("report: cannot write " + dir + "/" + file);
  };
  {
    const Scene_2<double> scene = staircast::generate_paper_scene(14, 5, 2.5);
    std::vector<staircast::Query_ray_2<double>> rays = {{0.08, 0.9, 1, -0.35}, {0.3, 0.62, 0.6, -1}, {0.05, 0.4, 1, -0.2}};
    write("partition_paper.svg", draw(scene, rays, "paper scene, n = 14, quadrant x+y-"));
  }
  {
    const Scene_2<double> scene = staircast::generate_grid_scene(10, 8, 3);
    std::vector<staircast::Query_ray_2<double>> rays = {{0, 8, 1, -1}, {1, 6, 2, -1}, {0, 3, 1, 0}};
    write("partition_grid.svg", draw(scene, rays, "grid scene with ties, n = 10, G = 8"));
  }
  md << "The canonical quadrant's partition (rays going right and down), drawn from the structure itself: rectangles "
        "grey, walls (region boundaries on rectangle sides and the box) solid black, extensions dashed blue, regions "
        "in pale colours, the regions crossed by the red rays in orange (the rays run from their origin to TR1's answer). "
        "In the grid scene coincident coordinates make some edges of the symbolic partition zero-length: they "
        "collapse in the drawing.\n\n![paper scene](partition_paper.svg)\n\n![grid scene](partition_grid.svg)\n";
  return md.str();
}

}  // namespace staircast_app
