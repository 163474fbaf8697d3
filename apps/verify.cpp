// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// `staircast verify`: the partition of each scene, in all four quadrants, against the paper's formulas and
// CGAL's Arrangement_2 (docs/partition.md, section 4). The partition compares input coordinates only, which
// is exact in every kernel, so one number type serves all kernels (tests/test_partition.cpp checks that every
// kernel builds the identical partition). Its own translation unit: Arrangement_2 is costly to compile.
#include "commands.h"

#include <staircast/partition/Staircase_partition_2.h>
#include <staircast/io/scene_io.h>
#include <staircast/validate/Arrangement_check_2.h>
#include <staircast/validate/generators.h>

#include <nlohmann/json.hpp>

#include <iomanip>
#include <iostream>
#include <sstream>

namespace staircast_app {

namespace {

std::string triple(std::size_t formula, std::size_t partition, std::size_t arrangement)
{
  std::ostringstream s;
  s << formula << "/" << partition << "/" << arrangement;
  return s.str();
}

}  // namespace

std::vector<Quadrant_result> verify_partition(const staircast::Scene_2<double>& scene)
{
  std::vector<Quadrant_result> quadrants;
  for (staircast::Quadrant_2 q : staircast::Quadrant_2::all()) {
    Quadrant_result r;
    try {
      const staircast::Staircase_partition_2<double> part(scene, q, staircast::Partition_options{true});
      r.counters = part.counters();
      r.report = staircast::check_with_arrangement(part);
    } catch (const staircast::Partition_error& e) {
      r.error = e.what();
    }
    quadrants.push_back(r);
  }
  return quadrants;
}

int run_verify(const Verify_args& args)
{
  std::vector<std::pair<std::string, staircast::Scene_2<double>>> scenes;
  for (const std::string& path : args.scenes) scenes.emplace_back(path, staircast::read_scene<double>(path));
  if (!args.generate.empty())
    for (std::uint64_t seed = 0; seed < args.seeds; ++seed) {
      std::ostringstream name;
      name << args.generate << "-n" << args.n << "-seed" << seed;
      scenes.emplace_back(name.str(), args.generate == "paper" ? staircast::generate_paper_scene(args.n, seed)
                                                               : staircast::generate_grid_scene(args.n, args.grid_size, seed));
    }
  if (scenes.empty()) throw std::invalid_argument("verify: give scene files or --generate");

  if (!args.json)
    std::cout << std::left << std::setw(34) << "scene" << std::right << std::setw(8) << "n" << std::setw(7) << "n1"
              << std::setw(7) << "n2" << std::setw(7) << "chains" << std::setw(24) << "m_p form/part/arr" << std::setw(24)
              << "m_e form/part/arr" << std::setw(24) << "m_b form/part/arr" << std::setw(12) << "consistent" << '\n';
  bool all_consistent = true;
  for (const auto& [name, scene] : scenes) {
    const std::vector<Quadrant_result> quadrants = verify_partition(scene);
    bool consistent = true;
    for (const auto& q : quadrants) consistent = consistent && q.consistent();
    all_consistent = all_consistent && consistent;
    const Quadrant_result& c = quadrants.front();  // the canonical quadrant x+y-
    const auto& k = c.counters;
    if (args.json) {
      nlohmann::ordered_json row = {{"scene", name},
                            {"n", k.n},
                            {"n1", k.n1},
                            {"n2", k.n2},
                            {"chains", k.chains},
                            {"m_p", k.m_p},
                            {"m_e", k.m_e},
                            {"m_b", k.m_b},
                            {"arr_vertices", c.report.arr_vertices},
                            {"arr_edges", c.report.arr_edges},
                            {"arr_faces", c.report.arr_faces},
                            {"consistent", consistent}};
      nlohmann::ordered_json detail = nlohmann::ordered_json::array();
      for (std::size_t i = 0; i < quadrants.size(); ++i) {
        const auto& q = quadrants[i];
        detail.push_back({{"quadrant", staircast::Quadrant_2::all()[i].name()},
                          {"n1", q.counters.n1},
                          {"n2", q.counters.n2},
                          {"chains", q.counters.chains},
                          {"m_p", {q.counters.formula_m_p(), q.counters.m_p, q.report.arr_vertices}},
                          {"m_e", {q.counters.formula_m_e(), q.counters.m_e, q.report.arr_edges}},
                          {"m_b", {q.counters.formula_m_b(), q.counters.m_b, q.report.arr_faces}},
                          {"faces_match", q.report.faces_match},
                          {"sides_match", q.report.sides_match},
                          {"mean_candidate_range", q.counters.mean_candidate_range},
                          {"problems", q.error.empty() ? q.report.problems : std::vector<std::string>{q.error}}});
      }
      row["quadrants"] = detail;
      std::cout << row.dump() << '\n';
    } else {
      std::cout << std::left << std::setw(34) << name << std::right << std::setw(8) << k.n << std::setw(7) << k.n1
                << std::setw(7) << k.n2 << std::setw(7) << k.chains << std::setw(24)
                << triple(k.formula_m_p(), k.m_p, c.report.arr_vertices) << std::setw(24)
                << triple(k.formula_m_e(), k.m_e, c.report.arr_edges) << std::setw(24)
                << triple(k.formula_m_b(), k.m_b, c.report.arr_faces) << std::setw(12) << (consistent ? "yes" : "NO") << '\n';
      for (std::size_t i = 0; i < quadrants.size(); ++i) {
        const auto& q = quadrants[i];
        if (!q.error.empty()) std::cout << "  " << staircast::Quadrant_2::all()[i].name() << ": " << q.error << '\n';
        for (const auto& p : q.report.problems) std::cout << "  " << staircast::Quadrant_2::all()[i].name() << ": " << p << '\n';
      }
    }
  }
  if (!args.json)
    std::cout << "\ncounts shown for the canonical quadrant x+y-; 'consistent' covers all four quadrants: formulas,\n"
                 "partition and Arrangement_2 agree, every region is one arrangement face, every edge's sides agree.\n";
  return all_consistent ? 0 : 1;
}

}  // namespace staircast_app
