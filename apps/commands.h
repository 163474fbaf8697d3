// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The kernel-dependent commands of the CLI. Each is a template instantiated once per kernel, each kernel in
// its own translation unit (apps/kernel_*.cpp), so that the CGAL-heavy code compiles in parallel.
#ifndef STAIRCAST_APPS_COMMANDS_H
#define STAIRCAST_APPS_COMMANDS_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/kernel/Ray_hit_2.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/trace/Memory_budget.h>
#include <staircast/validate/Arrangement_check_report.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

namespace staircast_app {

struct Trace_args {
  std::string scene, rays, out;
  std::string kernel = "epick", method = "auto", mode = "closed";
  bool exact_input = false;
  bool explain = false;  // after the answers, one line on standard error: the method and why
  unsigned threads = 0;  // batches: 0 = all cores
  double memory_budget_gb = 0;  // refuse (tr1, grid) or avoid (auto) a structure that would need more (0: half the physical memory)
};

// The memory budget in bytes: `gb` GiB, or the library's default (half of the physical memory) when gb is 0.
inline std::size_t memory_budget_bytes(double gb)
{
  return gb > 0 ? static_cast<std::size_t>(gb * 1073741824.0) : staircast::default_memory_budget();
}
// Bytes for messages, in the largest binary unit that keeps the number at least 1 (one decimal from KiB up):
// "512 bytes", "3.4 MiB", "12.0 GiB".
inline std::string readable_bytes(std::size_t bytes)
{
  static const char* const units[] = {"KiB", "MiB", "GiB", "TiB"};
  if (bytes < 1024) return std::to_string(bytes) + " bytes";
  double v = static_cast<double>(bytes) / 1024;
  int u = 0;
  for (; v >= 1024 && u < 3; ++u) v /= 1024;
  std::ostringstream s;
  s.setf(std::ios::fixed);
  s.precision(1);
  s << v << ' ' << units[u];
  return s.str();
}

// The kernel-independent part of an answer, to compare kernels and methods with each other.
struct Answer {
  staircast::Hit_kind kind;
  staircast::Hit_feature feature;
  std::size_t rect;
  bool operator==(const Answer& o) const { return kind == o.kind && feature == o.feature && rect == o.rect; }
};

struct Demo_row {
  std::string kernel, method;
  std::size_t hits = 0, exits = 0, misses = 0, rays = 0;
  double ns_per_ray = 0;
  int passes = 0;
  std::vector<Answer> answers;  // per ray, to compare with the oracle
};

struct Demo_input {
  staircast::Scene_2<double> scene;
  std::vector<staircast::Query_ray_2<double>> rays;
};

struct Verify_args {
  std::vector<std::string> scenes;
  std::string generate;  // "", "paper" or "grid"
  std::size_t n = 1000;
  std::uint64_t seeds = 1;
  std::int64_t grid_size = 64;
  bool json = false;
};
int run_verify(const Verify_args& args);  // apps/verify.cpp

// One quadrant's partition checked against the formulas and CGAL's Arrangement_2.
struct Quadrant_result {
  staircast::Partition_counters counters;
  staircast::Arrangement_check_report report;
  std::string error;  // Partition_error, if the build failed
  bool consistent() const { return error.empty() && report.consistent(); }
};
std::vector<Quadrant_result> verify_partition(const staircast::Scene_2<double>& scene);  // apps/verify.cpp

struct Robustness_args {
  std::string out_dir = "robustness";
};
int run_robustness(const Robustness_args& args);  // apps/robustness.cpp

struct Judge_args {
  std::string scene, rays, hits, out;
  std::string ties = "any";   // any | least
  double t_tolerance = 1e-9;  // relative
};
int run_judge(const Judge_args& args);  // apps/judge.cpp
// `generate hard`: the families of validate/hard_cases.h with their exact answers in DIR (apps/judge.cpp);
// `placed_layout`, when not empty, the placed ASAP7 layout for the abutting-rows family.
int run_generate_hard(const std::string& dir, std::uint64_t seed, const std::string& placed_layout);
// Scenes and rays as the readers read them back, every number exactly (apps/main.cpp).
void write_scene(std::ostream& out, const staircast::Scene_2<double>& s, bool json);
void write_rays(std::ostream& out, const std::vector<staircast::Query_ray_2<double>>& rays);

struct Report_args {
  std::string out = "report";
  std::string level = "default";          // quick | default | full
  std::vector<std::string> real_scenes;   // the real layouts (default: scenes/real/*.csv)
  std::string real_scenes_origin;         // where they were found, for the report's header
  std::vector<std::string> optical_scenes;  // scenes with materials for section 8 (default: scenes/*.json)
};
int run_report(const Report_args& args);  // apps/report/report.cpp

struct Simulate_args {
  std::string scene, kernel = "epeck", method = "auto", out, svg;
  bool compare = false;     // also under the exact kernel: where the path leaves the exact one
  bool exact_input = false;
};
// One path event, kernel-independent: the point rounded (for files and pictures) and exactly (as a
// fraction in lowest terms, so that equal strings mean equal numbers).
struct Sim_event {
  long long rect = -1;
  staircast::Hit_feature feature = staircast::Hit_feature::exit;
  double x = 0, y = 0;
  std::string x_exact, y_exact;
  bool exact = false;
  unsigned lit = 0;
};
struct Sim_path {
  std::vector<Sim_event> events;
  std::string end;
};
// A piece of a rectangle side and whether some light sees its midpoint (for the picture).
struct Sim_side_piece {
  double x0, y0, x1, y1;
  bool lit;
};
struct Sim_result {
  std::vector<Sim_path> paths;        // without a Path_sink only
  std::size_t path_count = 0;
  std::vector<Sim_side_piece> sides;  // scenes with lights: every side in pieces
  std::size_t queries = 0, shadow_queries = 0, refractions = 0;
  std::size_t picture_shadow_queries = 0;  // the SVG's lit sides (only with --svg)
  double seconds = 0;  // simulation only, the structures built on the way included
  bool exact_kernel = false;
  std::string kernel;  // the kernel used: epeck-sqrt replaces epeck and exact in scenes with glass
};
// Called with every path as it is simulated (emitted ray k); with a sink the paths are not kept in the result.
using Path_sink = std::function<void(std::size_t k, const Sim_path& path)>;
template <class K> Sim_result simulate_scene(const Simulate_args& args, const Path_sink& sink);
int run_simulate(const Simulate_args& args);  // apps/simulate.cpp
Sim_result simulate_by_kernel(const std::string& kernel, const Simulate_args& args, const Path_sink& sink = Path_sink());
// Where a path leaves the exact one: the first event whose point differs, and the first whose rectangle or
// feature differs (or the path ends differently); -1: never.
struct Path_divergence {
  long long first_inexact = -1, first_divergent = -1;
};
Path_divergence divergence(const Sim_path& path, const Sim_path& exact);

template <class K> int run_trace(const Trace_args& args);
template <class K> std::vector<Demo_row> run_demo(const Demo_input& input);

}  // namespace staircast_app

#endif
