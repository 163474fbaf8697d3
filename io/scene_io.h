// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Scene and ray files (docs/file-formats.md). Every reader either returns complete, valid data or throws
// Input_error naming the file, the line and the problem; nothing is half-read.
//   rectangles CSV  xmin,ymin,xmax,ymax per line, header optional, '#' comments and blank lines ignored
//   scene JSON      {"box": [xmin,ymin,xmax,ymax] (optional), "rectangles": [[xmin,ymin,xmax,ymax], ...]}
//   rays CSV        ox,oy,dx,dy per line, header optional
// Numbers are read as the nearest double for every kernel, so that all kernels see the same input; with
// Number_reading::exact an exact kernel reads decimal and p/q literals exactly. The CSV readers read in
// large blocks and parse in place, and the rectangles go straight into the vector the scene keeps; rays can
// be read a chunk at a time (Ray_reader), so that their number is bounded by the disk, not by memory.
#ifndef STAIRCAST_IO_SCENE_IO_H
#define STAIRCAST_IO_SCENE_IO_H

#include <staircast/io/Input_error.h>
#include <staircast/io/internal/Csv_rows.h>
#include <staircast/io/internal/Line_reader.h>
#include <staircast/io/internal/Scene_json.h>
#include <staircast/kernel/internal/Large_array.h>
#include <staircast/kernel/Query_ray_2.h>
#include <staircast/kernel/Scene_2.h>

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace staircast {

// The line of each rectangle in its file (for error messages of later checks).
struct Scene_source {
  std::string path;
  std::vector<int> rectangle_lines;
  int box_line = 0;
};

// Called now and then while a file is read: bytes read so far and the file's size (0: unknown).
using Read_progress = std::function<void(std::size_t bytes, std::size_t size)>;

namespace internal {

inline bool ends_with(const std::string& s, const std::string& suffix)
{
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

// The scene of a parsed scene JSON: the top-level keys checked, the box read and every rectangle checked
// against it.
template <class FT>
Scene_2<FT> scene_of_document(const std::string& path, Scene_document<FT>& doc, Number_reading reading, Scene_source* source)
{
  for (const auto& m : doc.top.members)
    if (m.first != "box" && m.first != "materials" && m.first != "emitters" && m.first != "lights" && m.first != "max_depth" &&
        m.first != "rays")
      throw Input_error(path, m.second.line, "unknown key " + excerpt(m.first));
  std::optional<Rectangle_2<FT>> box;
  int box_line = 0;
  if (const Json_value* b = doc.top.find("box")) {
    const std::vector<FT> v = json_numbers<FT>(path, *b, 4, reading, "box");
    const FT numbers[4] = {v[0], v[1], v[2], v[3]};
    box = checked_rectangle(path, b->line, numbers, "the box");
    box_line = b->line;
  }
  if (doc.rectangles_line == 0) throw Input_error(path, doc.top.line, "missing key 'rectangles'");
  if (doc.rectangles.empty()) throw Input_error(path, doc.rectangles_line, "the scene has no rectangles");
  if (box)
    for (std::size_t i = 0; i < doc.rectangles.size(); ++i)
      if (!box->contains(doc.rectangles[i]))
        throw Input_error(path, doc.lines[i], "rectangle " + std::to_string(i) + " is not inside the box (line " + std::to_string(box_line) + ")");
  if (source) *source = Scene_source{path, doc.lines, box_line};
  return Scene_2<FT>(std::move(doc.rectangles), box);
}

// The rectangles CSV from `source`.
template <class FT, class Source>
Scene_2<FT> read_scene_csv(Source& source, Number_reading reading, Scene_source* scene_source, const Read_progress& progress,
                           std::size_t block = Line_reader<Source>::default_block)
{
  Line_reader<Source> lines(source, max_line_length, block);
  Number_rows<FT, 4, Source> rows(lines, {"xmin", "ymin", "xmax", "ymax"}, reading);
  std::vector<Rectangle_2<FT>> rects;
  std::vector<int> line_numbers;
  std::array<FT, 4> v;
  long line = 0;
  std::size_t reported = 0;
  while (rows.next(v, line)) {
    if (rects.empty()) {
      rects.reserve(lines.estimated_lines());
      internal::advise_huge_pages(rects.data(), rects.capacity() * sizeof(Rectangle_2<FT>));
    }
    const FT numbers[4] = {v[0], v[1], v[2], v[3]};
    rects.push_back(checked_rectangle(source.name(), line, numbers, "rectangle"));
    if (scene_source) line_numbers.push_back(static_cast<int>(line));
    if (progress && lines.bytes_read() >= reported + (std::size_t(64) << 20)) {
      reported = lines.bytes_read();
      progress(reported, source.size());
    }
  }
  if (rects.empty()) throw Input_error(source.name(), 0, "the scene has no rectangles");
  if (scene_source) *scene_source = Scene_source{source.name(), std::move(line_numbers), 0};
  return Scene_2<FT>(std::move(rects));
}

}  // namespace internal

// A scene as a rectangles CSV, or a scene JSON (chosen by the ".json" ending).
template <class FT>
Scene_2<FT> read_scene(const std::string& path, Number_reading reading = Number_reading::nearest_double, Scene_source* source = nullptr,
                       const Read_progress& progress = Read_progress())
{
  if (internal::ends_with(path, ".json")) {
    const internal::File_bytes file(path);
    internal::Scene_document<FT> doc = internal::parse_scene_json<FT>(path, file.text(), reading);
    return internal::scene_of_document(path, doc, reading, source);
  }
  internal::File_source file(path);
  return internal::read_scene_csv<FT>(file, reading, source, progress);
}

// A rectangles CSV held in memory, `name` standing for the file in messages (tests, fuzzing).
template <class FT>
Scene_2<FT> read_scene_csv_text(const std::string& name, std::string_view text, Number_reading reading = Number_reading::nearest_double,
                                std::size_t block = internal::Line_reader<internal::Memory_source>::default_block)
{
  internal::Memory_source memory(name, text);
  return internal::read_scene_csv<FT>(memory, reading, nullptr, Read_progress(), block);
}

// A scene JSON held in memory.
template <class FT>
Scene_2<FT> read_scene_json_text(const std::string& name, std::string_view text, Number_reading reading = Number_reading::nearest_double)
{
  internal::Scene_document<FT> doc = internal::parse_scene_json<FT>(name, text, reading);
  return internal::scene_of_document(name, doc, reading, nullptr);
}

// The rays of a rays CSV, a chunk at a time. The whole file is checked as it is read: a bad line throws
// when its chunk is read, and a file with no rays throws at its end.
template <class FT, class Source = internal::File_source>
class Ray_reader {
 public:
  using Ray = Query_ray_2<FT>;

  explicit Ray_reader(const std::string& path, Number_reading reading = Number_reading::nearest_double,
                      std::size_t block = internal::Line_reader<Source>::default_block)
      : source_(std::make_unique<Source>(path)), lines_(*source_, max_line_length, block), rows_(lines_, {"ox", "oy", "dx", "dy"}, reading)
  {
  }
  // From bytes in memory (Source = internal::Memory_source).
  Ray_reader(const std::string& name, std::string_view text, Number_reading reading,
             std::size_t block = internal::Line_reader<Source>::default_block)
      : source_(std::make_unique<Source>(name, text)), lines_(*source_, max_line_length, block), rows_(lines_, {"ox", "oy", "dx", "dy"}, reading)
  {
  }

  // Appends up to `max` rays to `out`; returns how many (0 at the end).
  std::size_t read(std::vector<Ray>& out, std::size_t max)
  {
    std::size_t got = 0;
    std::array<FT, 4> v;
    long line = 0;
    while (got < max && rows_.next(v, line)) {
      Ray r(v[0], v[1], v[2], v[3]);
      if (r.has_zero_direction()) throw Input_error(source_->name(), line, "zero direction (dx = dy = 0)");
      out.push_back(std::move(r));
      ++got;
    }
    total_ += got;
    if (got == 0 && total_ == 0) throw Input_error(source_->name(), 0, "the file has no rays");
    return got;
  }
  std::size_t rays_read() const { return total_; }
  std::size_t bytes_read() const { return lines_.bytes_read(); }
  std::size_t size() const { return source_->size(); }

 private:
  std::unique_ptr<Source> source_;  // on the heap: the line reader keeps a reference
  internal::Line_reader<Source> lines_;
  internal::Number_rows<FT, 4, Source> rows_;
  std::size_t total_ = 0;
};

// Every ray of a rays CSV.
template <class FT>
std::vector<Query_ray_2<FT>> read_rays(const std::string& path, Number_reading reading = Number_reading::nearest_double)
{
  Ray_reader<FT> reader(path, reading);
  std::vector<Query_ray_2<FT>> rays;
  while (reader.read(rays, std::size_t(1) << 20) > 0) {
  }
  return rays;
}

}  // namespace staircast

#endif
