// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scene and ray files (docs/file-formats.md). Every reader either returns complete, valid data or throws
// Input_error naming the file, the line and the problem; nothing is half-read.
//   rectangles CSV  xmin,ymin,xmax,ymax per line, header optional, '#' comments and blank lines ignored
//   scene JSON      {"box": [xmin,ymin,xmax,ymax] (optional), "rectangles": [[xmin,ymin,xmax,ymax], ...]}
//   rays CSV        ox,oy,dx,dy per line, header optional
// Numbers are read as the nearest double for every kernel, so that all kernels see the same input; with
// Number_reading::exact an exact kernel reads decimal and p/q literals exactly.
#ifndef STAIRCAST_IO_SCENE_IO_H
#define STAIRCAST_IO_SCENE_IO_H

#include <staircast/kernel/Query_ray_2.h>
#include <staircast/io/number_text.h>
#include <staircast/kernel/Scene_2.h>
#include <staircast/io/internal/json_dom.h>

#include <array>
#include <cctype>
#include <fstream>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace staircast {

enum class Number_reading { nearest_double, exact };

// An input problem: where, and what is wrong. what() is "FILE:LINE: message", or "FILE: message" for a
// problem of the whole file (unreadable, empty), which has no line.
class Input_error : public std::runtime_error {
 public:
  Input_error(std::string file, int line, std::string message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message), file_(std::move(file)), line_(line),
        message_(std::move(message))
  {
  }
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  int line_;
  std::string message_;
};

namespace internal {

inline std::string read_whole_file(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Input_error(path, 0, "cannot open file for reading");
  std::ostringstream s;
  s << in.rdbuf();
  if (in.bad()) throw Input_error(path, 0, "read error");
  return s.str();
}

// An exact rational in the kernel's FT. Number types that cannot be made from CGAL::Exact_rational provide
// an overload in their own namespace (kernel/Kernel_with_sqrt.h for CORE::Expr).
template <class FT>
FT rational_to(const CGAL::Exact_rational& q, FT*)
{
  return FT(q);
}

// One number in the kernel's FT. Returns an error text or nothing.
template <class FT>
std::optional<std::string> parse_number(const std::string& literal, Number_reading reading, FT& out)
{
  if (reading == Number_reading::exact) {
    if constexpr (std::is_floating_point<FT>::value) {
      return std::string("exact input needs an exact kernel (epeck or exact)");
    } else {
      CGAL::Exact_rational q;
      if (auto err = parse_exact_rational(literal, q)) return err;
      out = rational_to(q, static_cast<FT*>(nullptr));  // found by ADL for number types not made from rationals
      return std::nullopt;
    }
  }
  double d;
  if (auto err = parse_double(literal, d)) return err;
  out = FT(d);
  return std::nullopt;
}

inline std::vector<std::string> split_fields(const std::string& line)
{
  std::vector<std::string> fields;
  std::string field;
  std::istringstream s(line);
  while (std::getline(s, field, ',')) fields.push_back(field);
  if (!line.empty() && line.back() == ',') fields.emplace_back();
  return fields;
}

inline std::string trim(const std::string& s)
{
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

// The longest line a CSV reader accepts: a few fields of at most max_literal_length characters each.
constexpr std::size_t max_line_length = 8192;

// Reads a CSV of rows of exactly `columns.size()` numbers. The first data line may instead be the header
// naming exactly those columns. Calls row(line_number, numbers) for each row.
template <class FT, class Row>
void read_number_csv(const std::string& path, const std::vector<std::string>& columns, Number_reading reading, Row row)
{
  const std::string text = read_whole_file(path);
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  bool seen_first = false;
  std::vector<FT> numbers(columns.size());
  while (std::getline(in, line)) {
    ++line_number;
    if (line.size() > max_line_length)
      throw Input_error(path, line_number, "line longer than " + std::to_string(max_line_length) + " bytes (" + std::to_string(line.size()) + ")");
    const std::string t = trim(line);
    if (t.empty() || t[0] == '#') continue;
    std::vector<std::string> fields = split_fields(t);
    if (!seen_first) {
      seen_first = true;
      const bool looks_like_header = std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_';
      if (looks_like_header) {
        bool same = fields.size() == columns.size();
        for (std::size_t k = 0; same && k < fields.size(); ++k) same = trim(fields[k]) == columns[k];
        if (!same) {
          std::string expected;
          for (const auto& c : columns) expected += (expected.empty() ? "" : ",") + c;
          throw Input_error(path, line_number, "unexpected header " + excerpt(t) + " (expected '" + expected + "')");
        }
        continue;
      }
    }
    if (fields.size() != columns.size())
      throw Input_error(path, line_number,
                        "expected " + std::to_string(columns.size()) + " columns, found " + std::to_string(fields.size()));
    for (std::size_t k = 0; k < fields.size(); ++k)
      if (auto err = parse_number(trim(fields[k]), reading, numbers[k]))
        throw Input_error(path, line_number, "column " + columns[k] + ": " + *err);
    row(line_number, numbers);
  }
}

template <class FT>
Rectangle_2<FT> checked_rectangle(const std::string& path, int line, const std::vector<FT>& v, const char* what)
{
  Rectangle_2<FT> r{v[0], v[1], v[2], v[3]};
  if (v[2] < v[0]) throw Input_error(path, line, std::string(what) + " has xmin > xmax");
  if (v[3] < v[1]) throw Input_error(path, line, std::string(what) + " has ymin > ymax");
  return r;
}

template <class FT>
std::vector<FT> json_numbers(const std::string& path, const Json_value& v, std::size_t count, Number_reading reading,
                             const std::string& what)
{
  if (v.type != Json_value::Type::array || v.items.size() != count)
    throw Input_error(path, v.line, what + " must be an array of " + std::to_string(count) + " numbers");
  std::vector<FT> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Json_value& item = v.items[k];
    if (item.type != Json_value::Type::number)
      throw Input_error(path, item.line, what + ": element " + std::to_string(k) + " is " +
                                             Json_value::type_name(item.type) + ", not a number");
    if (auto err = parse_number(item.text, reading, out[k])) throw Input_error(path, item.line, what + ": " + *err);
  }
  return out;
}

inline bool ends_with(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace internal

// The line of each rectangle in its file (for error messages of later checks).
struct Scene_source {
  std::string path;
  std::vector<int> rectangle_lines;
  int box_line = 0;
};

// A scene as a rectangles CSV, or a scene JSON (chosen by the ".json" ending).
template <class FT>
Scene_2<FT> read_scene(const std::string& path, Number_reading reading = Number_reading::nearest_double,
                       Scene_source* source = nullptr)
{
  std::vector<Rectangle_2<FT>> rects;
  std::vector<int> lines;
  std::optional<Rectangle_2<FT>> box;
  int box_line = 0;
  if (internal::ends_with(path, ".json")) {
    const std::string text = internal::read_whole_file(path);
    internal::Json_value root;
    try {
      root = internal::parse_json_with_lines(text);
    } catch (const internal::Json_syntax_error& e) {
      throw Input_error(path, e.line, e.what());
    }
    using T = internal::Json_value::Type;
    if (root.type != T::object) throw Input_error(path, root.line, "a scene must be a JSON object");
    for (const auto& m : root.members)
      if (m.first != "box" && m.first != "rectangles" && m.first != "materials" && m.first != "emitters" &&
          m.first != "lights" && m.first != "max_depth" && m.first != "rays")
        throw Input_error(path, m.second.line, "unknown key " + excerpt(m.first));
    if (const internal::Json_value* b = root.find("box")) {
      box = internal::checked_rectangle(path, b->line, internal::json_numbers<FT>(path, *b, 4, reading, "box"), "the box");
      box_line = b->line;
    }
    const internal::Json_value* list = root.find("rectangles");
    if (!list) throw Input_error(path, root.line, "missing key 'rectangles'");
    if (list->type != T::array) throw Input_error(path, list->line, "'rectangles' must be an array");
    for (std::size_t i = 0; i < list->items.size(); ++i) {
      const internal::Json_value* item = &list->items[i];
      const std::string what = "rectangle " + std::to_string(i);
      if (item->type == T::object) {  // {"box": [...], "material": ...}; materials are read by the simulator
        const internal::Json_value* inner = item->find("box");
        if (!inner) throw Input_error(path, item->line, what + ": missing key 'box'");
        item = inner;
      }
      rects.push_back(internal::checked_rectangle(path, item->line, internal::json_numbers<FT>(path, *item, 4, reading, what),
                                                  what.c_str()));
      lines.push_back(item->line);
    }
    if (rects.empty()) throw Input_error(path, list->line, "the scene has no rectangles");
  } else {
    internal::read_number_csv<FT>(path, {"xmin", "ymin", "xmax", "ymax"}, reading,
                                  [&](int line, const std::vector<FT>& v) {
                                    rects.push_back(internal::checked_rectangle(path, line, v, "rectangle"));
                                    lines.push_back(line);
                                  });
    if (rects.empty()) throw Input_error(path, 0, "the scene has no rectangles");
  }
  if (box)
    for (std::size_t i = 0; i < rects.size(); ++i)
      if (!box->contains(rects[i]))
        throw Input_error(path, lines[i], "rectangle " + std::to_string(i) + " is not inside the box (line " +
                                              std::to_string(box_line) + ")");
  if (source) *source = Scene_source{path, lines, box_line};
  return Scene_2<FT>(std::move(rects), box);
}

template <class FT>
std::vector<Query_ray_2<FT>> read_rays(const std::string& path, Number_reading reading = Number_reading::nearest_double)
{
  std::vector<Query_ray_2<FT>> rays;
  internal::read_number_csv<FT>(path, {"ox", "oy", "dx", "dy"}, reading, [&](int line, const std::vector<FT>& v) {
    Query_ray_2<FT> r(v[0], v[1], v[2], v[3]);
    if (r.has_zero_direction()) throw Input_error(path, line, "zero direction (dx = dy = 0)");
    rays.push_back(r);
  });
  if (rays.empty()) throw Input_error(path, 0, "the file has no rays");
  return rays;
}

}  // namespace staircast

#endif
