// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The staircast command-line tool. The string-to-kernel map lives here and nowhere else.
#include "commands.h"
#include "kernel_dispatch.h"
#include "output_file.h"

#include <staircast/kernel/Supported_kernels.h>
#include <staircast/io/number_text.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/generators.h>

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <map>
#include <new>
#include <sstream>

namespace staircast_app {

void write_scene(std::ostream& out, const staircast::Scene_2<double>& s, bool json)
{
  const auto row = [](const staircast::Rectangle_2<double>& r, const char* sep) {
    return staircast::shortest_decimal(r.xmin) + sep + staircast::shortest_decimal(r.ymin) + sep + staircast::shortest_decimal(r.xmax) + sep +
           staircast::shortest_decimal(r.ymax);
  };
  if (json) {
    out << "{\"box\": [" << row(s.box(), ", ") << "],\n \"rectangles\": [\n";
    for (std::size_t i = 0; i < s.size(); ++i)
      out << "  [" << row(s.rectangle(i), ", ") << "]" << (i + 1 < s.size() ? ",\n" : "\n");
    out << " ]}\n";
  } else {
    out << "xmin,ymin,xmax,ymax\n";
    for (const auto& r : s.rectangles()) out << row(r, ",") << '\n';
  }
}

void write_rays(std::ostream& out, const std::vector<staircast::Query_ray_2<double>>& rays)
{
  out << "ox,oy,dx,dy\n";
  for (const auto& r : rays)
    out << staircast::shortest_decimal(r.ox) << ',' << staircast::shortest_decimal(r.oy) << ',' << staircast::shortest_decimal(r.dx) << ','
        << staircast::shortest_decimal(r.dy) << '\n';
}

}  // namespace staircast_app

namespace {

using namespace staircast_app;
using staircast::shortest_decimal;

constexpr int input_error_status = 2;

bool ends_with_json(const std::string& p) { return p.size() >= 5 && p.compare(p.size() - 5, 5, ".json") == 0; }

// The real layouts for the report: the given folder, else scenes/real/ below the working directory, else
// the source tree's (the build knows where it is).
std::string find_real_scenes(const std::string& given, std::vector<std::string>& files)
{
  std::vector<std::string> candidates;
  if (!given.empty()) candidates.push_back(given);
  else candidates = {"scenes/real", std::string(STAIRCAST_SOURCE_DIR) + "/scenes/real"};
  for (const auto& dir : candidates) {
    if (!std::filesystem::is_directory(dir)) continue;
    for (const auto& e : std::filesystem::directory_iterator(dir))
      if (e.path().extension() == ".csv") files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    if (!files.empty()) return dir;
  }
  if (!given.empty()) throw std::invalid_argument("report: no *.csv scenes in " + given);
  return "";
}

// The scenes with materials beside the real ones: scenes/*.json.
void find_optical_scenes(const std::string& real_dir, std::vector<std::string>& files)
{
  if (real_dir.empty()) return;
  const std::filesystem::path dir = std::filesystem::path(real_dir).parent_path();
  if (!std::filesystem::is_directory(dir)) return;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().extension() == ".json") files.push_back(e.path().string());
  std::sort(files.begin(), files.end());
}

// The paper's names of the methods and the descriptive ones, each mapped to the paper's (tr3 only for trace).
std::map<std::string, std::string> method_aliases(bool with_sorted_lists = true)
{
  std::map<std::string, std::string> m = {{"auto", "auto"},         {"tr1", "tr1"}, {"staircase", "tr1"}, {"tr2", "tr2"},
                                          {"brute-force", "tr2"},    {"grid", "grid"}, {"uniform-grid", "grid"},
                                          {"bvh", "bvh"},            {"box-tree", "bvh"}};
  if (with_sorted_lists) {
    m["tr3"] = "tr3";
    m["sorted-lists"] = "tr3";
  }
  return m;
}

int run_demo_command(std::size_t n, std::uint64_t seed)
{
  Demo_input in{staircast::generate_paper_scene(n, seed), {}};
  in.rays = staircast::generate_paper_rays(in.scene.box(), 45, seed + 1, staircast::Ray_quadrants::all);
  std::vector<Demo_row> rows;
  const auto append = [&](std::vector<Demo_row> v) { rows.insert(rows.end(), v.begin(), v.end()); };
  append(run_demo<staircast::Kernel_double>(in));
  append(run_demo<staircast::Kernel_epick>(in));
  append(run_demo<staircast::Kernel_epeck>(in));
  append(run_demo<staircast::Kernel_exact>(in));
  // The oracle: TR2 under the exact kernel (Simple_cartesian<Exact_rational>).
  const auto oracle = std::find_if(rows.begin(), rows.end(), [](const Demo_row& r) {
    return r.kernel == "exact" && r.method == "tr2";
  })->answers;

  std::cout << "staircast demo: paper scene n = " << n << " (seed " << seed << "), " << in.rays.size()
            << " rays (45 x 45 origins, random directions in all quadrants)\n"
            << "oracle: TR2 under the exact kernel (Simple_cartesian<Exact_rational>)\n\n";
  std::cout << std::left << std::setw(8) << "kernel" << std::setw(8) << "method" << std::right << std::setw(7)
            << "hits" << std::setw(7) << "exits" << std::setw(7) << "misses" << std::setw(12) << "ns/ray"
            << std::setw(17) << "agree w/ oracle" << '\n';
  bool all_exact_agree = true;
  for (const Demo_row& r : rows) {
    std::size_t agree = 0;
    for (std::size_t i = 0; i < r.answers.size(); ++i) agree += r.answers[i] == oracle[i];
    if (r.kernel != "double" && agree != r.rays) all_exact_agree = false;
    std::ostringstream a;
    a << agree << "/" << r.rays;
    std::cout << std::left << std::setw(8) << r.kernel << std::setw(8) << r.method << std::right << std::setw(7)
              << r.hits << std::setw(7) << r.exits << std::setw(7) << r.misses << std::setw(12) << std::fixed
              << std::setprecision(0) << r.ns_per_ray << std::setw(17) << a.str() << '\n';
  }
  std::cout << "\nns/ray: median over up to 3 passes over all rays (1 pass when a pass exceeds 1 s), one thread.\n";
  if (!all_exact_agree) {
    std::cerr << "staircast demo: an exact-predicates kernel disagrees with the oracle\n";
    return 1;
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv)
{
  CLI::App app{"staircast: exact first-hit ray shooting among axis-parallel rectangles (Taguchi & Iijima 1986)"};
  app.require_subcommand(1);

  Trace_args targs;
  CLI::App* trace = app.add_subcommand("trace", "trace rays through a scene, one CSV row per ray");
  trace->add_option("scene", targs.scene, "scene: rectangles CSV or scene JSON")->required();
  trace->add_option("--rays", targs.rays, "rays CSV (ox,oy,dx,dy)")->required();
  trace->add_option("--kernel", targs.kernel, "double|epick|epeck|exact")
      ->check(CLI::IsMember({"double", "epick", "epeck", "exact"}))
      ->capture_default_str();
  trace->add_option("--method", targs.method, "auto (the exact method chosen for the scene: docs/manual.md) | tr1 or staircase (the staircase partition) | grid or "
                    "uniform-grid (the exact uniform grid) | bvh or box-tree (the exact bounding-box hierarchy) | tr2 or brute-force | tr3 or sorted-lists")
      ->transform(CLI::CheckedTransformer(method_aliases()))
      ->capture_default_str();
  trace->add_option("--threads", targs.threads, "threads (0: all cores, at most 1024); answers do not depend on it")
      ->check(CLI::Range(0u, 1024u))
      ->capture_default_str();
  trace->add_option("--memory-budget", targs.memory_budget_gb,
                    "GiB a structure may take, estimated before it is built: tr1 and grid refuse, auto avoids a larger one (0: half the physical memory)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  trace->add_option("--mode", targs.mode, "closed | exclude-origin")
      ->check(CLI::IsMember({"closed", "exclude-origin"}))
      ->capture_default_str();
  trace->add_option("--out", targs.out, "output CSV (default: stdout)");
  trace->add_flag("--exact-input", targs.exact_input, "read decimal and p/q literals exactly (epeck, exact)");
  trace->add_flag("--explain", targs.explain, "after the answers, one line on standard error: the method used and, for auto, the numbers its rule decided from");

  CLI::App* generate = app.add_subcommand("generate", "generate scenes and rays");
  generate->require_subcommand(1);
  std::size_t gen_n = 1000;
  std::uint64_t gen_seed = 1;
  std::int64_t gen_size = 16;
  double gen_scale = 2.5;
  std::string gen_out, gen_scene, gen_quadrant = "x+y-";
  std::size_t gen_grid = 45, gen_count = 1000;
  CLI::App* gen_paper = generate->add_subcommand("paper", "the paper's scene: corners in (0,1)^2, sides U(0, 2.5/n)");
  CLI::App* gen_grid_scene = generate->add_subcommand("grid", "integer grid scene with heavy coincidences");
  CLI::App* gen_rays = generate->add_subcommand("rays", "the paper's grid x grid ray origins, random directions");
  CLI::App* gen_grid_rays = generate->add_subcommand("grid-rays", "integer rays for grid scenes (corners, sides)");
  std::string hard_dir;
  CLI::App* gen_hard = generate->add_subcommand("hard", "families of hard cases with their exact answers, for judging a tracer (docs/judge.md)");
  gen_hard->add_option("--out", hard_dir, "folder to write (one folder per family, a README.md)")->required();
  gen_hard->add_option("--seed", gen_seed, "random seed")->capture_default_str();
  for (CLI::App* g : {gen_paper, gen_grid_scene, gen_rays, gen_grid_rays}) {
    g->add_option("--seed", gen_seed, "random seed")->capture_default_str();
    g->add_option("--out", gen_out, "output file (default: stdout; a .json scene carries its box)");
  }
  gen_paper->add_option("--n", gen_n, "number of rectangles")->capture_default_str();
  gen_paper->add_option("--scale", gen_scale, "side-length scale c: sides U(0, c/n)")->capture_default_str();
  gen_grid_scene->add_option("--n", gen_n, "number of rectangles")->capture_default_str();
  gen_grid_scene->add_option("--size", gen_size, "grid size G: coordinates in [0, G]")->capture_default_str();
  gen_rays->add_option("--scene", gen_scene, "scene whose box the origins cover")->required();
  gen_rays->add_option("--grid", gen_grid, "origins per axis")->capture_default_str();
  gen_rays->add_option("--quadrant", gen_quadrant, "x+y- | all")->check(CLI::IsMember({"x+y-", "all"}))->capture_default_str();
  gen_grid_rays->add_option("--size", gen_size, "grid size G")->capture_default_str();
  gen_grid_rays->add_option("--count", gen_count, "number of rays")->capture_default_str();

  std::size_t demo_n = 1000;
  std::uint64_t demo_seed = 1;
  CLI::App* demo = app.add_subcommand("demo", "trace the paper's 45 x 45 rays with every method and kernel");
  demo->add_option("--n", demo_n, "number of rectangles")->capture_default_str();
  demo->add_option("--seed", demo_seed, "random seed")->capture_default_str();

  Verify_args vargs;
  CLI::App* verify = app.add_subcommand("verify", "check the partition against the formulas and CGAL's Arrangement_2");
  verify->add_option("scenes", vargs.scenes, "scene files (rectangles CSV or scene JSON)");
  verify->add_option("--generate", vargs.generate, "also verify generated scenes: paper | grid")
      ->check(CLI::IsMember({"paper", "grid"}));
  verify->add_option("--n", vargs.n, "rectangles per generated scene")->capture_default_str();
  verify->add_option("--seeds", vargs.seeds, "number of generated scenes (seeds 0..K-1)")->capture_default_str();
  verify->add_option("--size", vargs.grid_size, "grid size for --generate grid")->capture_default_str();
  verify->add_flag("--json", vargs.json, "one JSON object per line");

  Robustness_args rargs;
  Judge_args jargs;
  CLI::App* judge = app.add_subcommand("judge", "another tracer's first hits decided exactly against the contract (docs/judge.md)");
  judge->add_option("scene", jargs.scene, "scene: rectangles CSV or scene JSON")->required();
  judge->add_option("--rays", jargs.rays, "rays CSV (ox,oy,dx,dy)")->required();
  judge->add_option("--hits", jargs.hits, "their answers: CSV ray,rect[,t[,x,y]] (rect -1: no hit), one line per ray")->required();
  judge->add_option("--ties", jargs.ties, "any: a rectangle met at exactly the first-hit t is right | least: only the least index is")
      ->check(CLI::IsMember({"any", "least"}))
      ->capture_default_str();
  judge->add_option("--t-tolerance", jargs.t_tolerance, "largest relative error of their t (when given) still right")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  judge->add_option("--out", jargs.out, "VERDICTS.csv: ray,verdict,their_rect,rect,t_exact (default: stdout, the summary then goes to stderr)");
  CLI::App* robustness = app.add_subcommand("robustness", "wrong answers per kernel on the robustness cases, with PGM maps");
  robustness->add_option("--out-dir", rargs.out_dir, "folder for the PGM maps (empty: none)")->capture_default_str();

  Simulate_args sargs;
  CLI::App* simulate = app.add_subcommand("simulate", "paths through a scene with materials, emitters and lights (docs/simulate.md)");
  simulate->add_option("scene", sargs.scene, "scene JSON with materials, emitters, lights")->required();
  simulate->add_option("--kernel", sargs.kernel, "double|epick|epeck|exact")
      ->check(CLI::IsMember({"double", "epick", "epeck", "exact"}))
      ->capture_default_str();
  simulate->add_option("--method", sargs.method, "auto | tr1 or staircase | grid or uniform-grid | bvh or box-tree | tr2 or brute-force (for checking)")
      ->transform(CLI::CheckedTransformer(method_aliases(false)))
      ->capture_default_str();
  simulate->add_option("--out", sargs.out, "PATHS.csv (default: stdout, the summary then goes to stderr)");
  simulate->add_option("--svg", sargs.svg, "picture of the scene and the paths");
  simulate->add_flag("--compare", sargs.compare, "also under the exact kernel: the bounce where each path leaves the exact one");
  simulate->add_flag("--exact-input", sargs.exact_input, "read decimal and p/q literals exactly (epeck, exact)");

  Report_args report_args;
  bool report_quick = false, report_full = false;
  std::string report_scene_dir;
  CLI::App* report = app.add_subcommand("report", "the paper's experiments, the formulas, accuracy and peers: Markdown + SVG");
  report->add_option("--out", report_args.out, "output folder")->capture_default_str();
  report->add_flag("--quick", report_quick, "a smoke run of every section (CI: a few minutes)");
  report->add_flag("--full", report_full, "the complete run (docs/report/; about 6 minutes)");
  report->add_option("--scenes", report_scene_dir, "folder of real scenes (*.csv); default: scenes/real of the source tree");

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    if (e.get_exit_code() == 0) return app.exit(e);  // --help
    std::cerr << "staircast: " << e.what() << " (see --help)\n";  // one line, like every other error
    return input_error_status;
  }

  try {
    if (trace->parsed())
      return dispatch_kernel(targs.kernel, [&](auto k) { return run_trace<decltype(k)>(targs); });
    if (demo->parsed()) return run_demo_command(demo_n, demo_seed);
    if (verify->parsed()) return run_verify(vargs);
    if (robustness->parsed()) return run_robustness(rargs);
    if (judge->parsed()) return run_judge(jargs);
    if (simulate->parsed()) return run_simulate(sargs);
    if (report->parsed()) {
      if (report_quick && report_full) throw std::invalid_argument("report: --quick and --full exclude each other");
      report_args.level = report_quick ? "quick" : report_full ? "full" : "default";
      report_args.real_scenes_origin = find_real_scenes(report_scene_dir, report_args.real_scenes);
      find_optical_scenes(report_args.real_scenes_origin, report_args.optical_scenes);
      return run_report(report_args);
    }
    if (gen_hard->parsed()) {
      std::vector<std::string> real;
      find_real_scenes("", real);
      const auto placed = std::find_if(real.begin(), real.end(), [](const std::string& f) { return f.find("asap7_aes_placed") != std::string::npos; });
      return run_generate_hard(hard_dir, gen_seed, placed == real.end() ? std::string() : *placed);
    }
    if (generate->parsed()) {
      Output_file out(gen_out);
      if (gen_paper->parsed()) write_scene(out.stream(), staircast::generate_paper_scene(gen_n, gen_seed, gen_scale), ends_with_json(gen_out));
      if (gen_grid_scene->parsed()) {
        if (gen_size < 1) throw std::invalid_argument("--size must be at least 1");
        write_scene(out.stream(), staircast::generate_grid_scene(gen_n, gen_size, gen_seed), ends_with_json(gen_out));
      }
      if (gen_rays->parsed()) {
        const auto scene = staircast::read_scene<double>(gen_scene);
        write_rays(out.stream(), staircast::generate_paper_rays(scene.box(), gen_grid, gen_seed,
                                                                gen_quadrant == "all" ? staircast::Ray_quadrants::all
                                                                                      : staircast::Ray_quadrants::canonical));
      }
      if (gen_grid_rays->parsed()) write_rays(out.stream(), staircast::generate_grid_rays(gen_size, gen_count, gen_seed));
      out.commit();
      return 0;
    }
  } catch (const staircast::Input_error& e) {
    std::cerr << e.what() << '\n';
    return input_error_status;
  } catch (const std::bad_alloc&) {
    std::cerr << "staircast: out of memory: the structures of this scene do not fit (TR1 needs O(n + n1) per direction "
                 "quadrant, n1 the crossings of overlapping rectangles; the grid O(n + listings)); --method tr3 needs O(n)\n";
    return input_error_status;
  } catch (const std::exception& e) {
    std::cerr << "staircast: " << e.what() << '\n';
    return input_error_status;
  }
  return 0;
}
