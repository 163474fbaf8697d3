// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// What the Arrangement_2 cross-check (Arrangement_check_2.h) found; apart so that code reading reports
// need not compile CGAL's arrangements.
#ifndef STAIRCAST_VALIDATE_ARRANGEMENT_CHECK_REPORT_H
#define STAIRCAST_VALIDATE_ARRANGEMENT_CHECK_REPORT_H

#include <cstddef>
#include <string>
#include <vector>

namespace staircast {

struct Arrangement_check_report {
  std::size_t arr_vertices = 0, arr_edges = 0, arr_faces = 0;  // faces: bounded ones
  bool counts_match = false;     // formulas == partition == arrangement, for m_p, m_e, m_b
  bool faces_match = false;      // every region is exactly one face with the same boundary, and vice versa
  bool sides_match = false;      // below/above of every edge agree with the faces on its two sides
  std::vector<std::string> problems;  // the first few, for the user

  bool consistent() const { return counts_match && faces_match && sides_match; }
};

}  // namespace staircast

#endif
