// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `staircast robustness`: the robustness suite (validate/robustness.h) under every kernel, as a table of
// wrong answers per kernel and case against the exact oracle, and PGM maps of the ulp-grid answers.
#include "commands.h"
#include "robustness_instances.h"

#include <staircast/validate/robustness.h>

#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>


namespace staircast_app {

namespace {

// A binary PGM, one grey level per distinct answer (in order of first appearance in the oracle's map).
void write_map(const std::string& path, const std::vector<int>& codes, int width, int height, std::map<int, int>& levels)
{
  std::ofstream out(path, std::ios::binary);
  out << "P5\n" << width << ' ' << height << "\n255\n";
  for (int code : codes) {
    auto it = levels.find(code);
    if (it == levels.end()) it = levels.emplace(code, static_cast<int>(levels.size())).first;
    const int level = std::min(255, 40 + 70 * it->second);
    out.put(static_cast<char>(level));
  }
}

}  // namespace

int run_robustness(const Robustness_args& args)
{
  using namespace staircast;
  if (!args.out_dir.empty()) std::filesystem::create_directories(args.out_dir);
  std::cout << "robustness suite: TR1 under each kernel against the exact oracle (TR2, Simple_cartesian<Exact_rational>)\n"
            << "cells: wrong answers / rays; other failures (non-finite numbers, points outside the box, t not scaled\n"
            << "exactly, non-monotone answer sequences) are listed after the table when they occur\n\n";
  std::cout << std::left << std::setw(20) << "case" << std::right << std::setw(8) << "rays";
  for (const char* k : {"double", "epick", "epeck", "exact"}) std::cout << std::setw(14) << k;
  std::cout << '\n';
  bool exact_ok = true;
  std::vector<std::string> notes;
  for (const Robustness_case& c : robustness_cases()) {
    const Robustness_oracle oracle = robustness_oracle(c);
    const Robustness_outcome results[4] = {run_robustness_case<Kernel_double>(c, oracle), run_robustness_case<Kernel_epick>(c, oracle),
                                           run_robustness_case<Kernel_epeck>(c, oracle), run_robustness_case<Kernel_exact>(c, oracle)};
    const char* names[4] = {"double", "epick", "epeck", "exact"};
    std::cout << std::left << std::setw(20) << c.name << std::right << std::setw(8) << results[0].rays;
    for (int k = 0; k < 4; ++k) {
      const auto& r = results[k];
      std::cout << std::setw(14) << (std::to_string(r.wrong) + "/" + std::to_string(r.rays));
      const std::size_t other = r.non_finite + r.outside_box + r.t_not_scaled + r.non_monotone;
      if (other)
        notes.push_back(c.name + " " + names[k] + ": " + std::to_string(r.non_finite) + " non-finite, " +
                        std::to_string(r.outside_box) + " outside the box, " + std::to_string(r.t_not_scaled) +
                        " t not scaled, " + std::to_string(r.non_monotone) + " non-monotone");
      if (k > 0 && (r.wrong || other)) exact_ok = false;
    }
    std::cout << '\n';
    if (c.map_width > 0 && !args.out_dir.empty()) {
      std::map<int, int> levels;
      std::vector<int> oracle_codes;
      for (const auto& a : oracle.answers[0]) oracle_codes.push_back(a.code());
      write_map(args.out_dir + "/" + c.name + "_oracle.pgm", oracle_codes, c.map_width, c.map_height, levels);
      for (int k = 0; k < 4; ++k)
        write_map(args.out_dir + "/" + c.name + "_" + names[k] + ".pgm", results[k].map, c.map_width, c.map_height, levels);
    }
  }
  for (const auto& n : notes) std::cout << "  " << n << '\n';
  if (!args.out_dir.empty())
    std::cout << "\nmaps: " << args.out_dir << "/ulp_grid_{oracle,double,epick,epeck,exact}.pgm (256 x 256 origins, one grey per answer)\n";
  return exact_ok ? 0 : 1;
}

}  // namespace staircast_app
