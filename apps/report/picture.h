// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The partition of a small scene drawn like the paper's Figs. 1 and 2, as SVG: rectangles, walls (the parts
// of region boundaries on rectangle sides), extensions, regions shaded, a few rays with the regions they cross.
#ifndef STAIRCAST_APPS_REPORT_PICTURE_H
#define STAIRCAST_APPS_REPORT_PICTURE_H

#include <string>

namespace staircast_app {

// Writes the pictures into `dir`; returns the Markdown that shows them.
std::string write_partition_pictures(const std::string& dir);

}  // namespace staircast_app

#endif
