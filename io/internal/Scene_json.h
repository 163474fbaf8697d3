// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The scene JSON (docs/file-formats.md) read in one pass of nlohmann-json's SAX parser: the rectangles go
// straight into their vector as numbers of the kernel's type, without a document node per number; the other
// top-level members (box, materials, emitters, lights, max_depth, rays), which are small, become Json_value
// trees that keep each value's line and each number's literal. A rectangle given as an object keeps its
// members other than "box" (the material) for the optical scene's reader.
#ifndef STAIRCAST_IO_INTERNAL_SCENE_JSON_H
#define STAIRCAST_IO_INTERNAL_SCENE_JSON_H

#include <staircast/io/Input_error.h>
#include <staircast/io/internal/Csv_rows.h>
#include <staircast/io/internal/json_dom.h>
#include <staircast/kernel/Scene_2.h>

#include <staircast/kernel/internal/Large_array.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <string_view>

#include <fcntl.h>
#include <sys/mman.h>
#include <unistd.h>
#include <string>
#include <utility>
#include <vector>

namespace staircast {
namespace internal {

// The bytes of a whole file: a regular file mapped read-only (no copy, no fill), anything else read.
class File_bytes {
 public:
  explicit File_bytes(const std::string& path)
  {
    File_source source(path);
    if (source.size() > 0) {
      const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
      if (fd >= 0) {
        void* p = ::mmap(nullptr, source.size(), PROT_READ, MAP_PRIVATE, fd, 0);
        ::close(fd);
        if (p != MAP_FAILED) {
          (void)::madvise(p, source.size(), MADV_SEQUENTIAL);
          mapped_ = p;
          size_ = source.size();
          return;
        }
      }
    }
    std::size_t at = 0;
    for (;;) {
      if (at == read_.size()) read_.resize(std::max<std::size_t>(2 * read_.size(), 4096));
      const std::size_t got = source.read(&read_[at], read_.size() - at);
      if (got == 0) break;
      at += got;
    }
    read_.resize(at);
  }
  File_bytes(const File_bytes&) = delete;
  File_bytes& operator=(const File_bytes&) = delete;
  ~File_bytes()
  {
    if (mapped_) ::munmap(mapped_, size_);
  }
  std::string_view text() const { return mapped_ ? std::string_view(static_cast<const char*>(mapped_), size_) : std::string_view(read_); }

 private:
  void* mapped_ = nullptr;
  std::size_t size_ = 0;
  std::string read_;
};

template <class FT>
struct Scene_document {
  std::vector<Rectangle_2<FT>> rectangles;
  std::vector<int> lines;                                // per rectangle, the line its numbers start on
  std::vector<std::pair<std::size_t, Json_value>> rectangle_objects;  // object rectangles: index, members but "box"
  Json_value top;                                        // the top-level object without "rectangles"
  int rectangles_line = 0;                               // the line of the "rectangles" array (0: absent)
};

// One rectangle from its four numbers (checked: xmin <= xmax, ymin <= ymax).
template <class FT>
Rectangle_2<FT> checked_rectangle(const std::string& path, long line, const FT (&v)[4], const std::string& what)
{
  if (v[2] < v[0]) throw Input_error(path, line, what + " has xmin > xmax");
  if (v[3] < v[1]) throw Input_error(path, line, what + " has ymin > ymax");
  return Rectangle_2<FT>{v[0], v[1], v[2], v[3]};
}

// The numbers of a Json_value array of `count` numbers.
template <class FT>
std::vector<FT> json_numbers(const std::string& path, const Json_value& v, std::size_t count, Number_reading reading, const std::string& what)
{
  if (v.type != Json_value::Type::array || v.items.size() != count)
    throw Input_error(path, v.line, what + " must be an array of " + std::to_string(count) + " numbers");
  std::vector<FT> out(count);
  for (std::size_t k = 0; k < count; ++k) {
    const Json_value& item = v.items[k];
    if (item.type != Json_value::Type::number)
      throw Input_error(path, item.line, what + ": element " + std::to_string(k) + " is " + Json_value::type_name(item.type) + ", not a number");
    if (auto err = parse_number(item.text, reading, out[k])) throw Input_error(path, item.line, what + ": " + *err);
  }
  return out;
}

// The SAX handler. States: before the document; in the top-level object (members other than "rectangles"
// go to a Json_dom_builder); in "rectangles" (each element an array of numbers, read in place, or an
// object, built as a tree and taken apart when it closes).
template <class FT>
class Scene_json_handler {
 public:
  using json = nlohmann::json;
  Scene_json_handler(const std::string& path, Number_reading reading, const int* token_line, Scene_document<FT>& doc)
      : path_(path), reading_(reading), line_(token_line), doc_(doc), dom_(token_line)
  {
  }

  bool null() { return scalar(Json_value::Type::null, [&] { return dom_.null(); }); }
  bool boolean(bool b) { return scalar(Json_value::Type::boolean, [&] { return dom_.boolean(b); }); }
  bool number_integer(json::number_integer_t x) { return number(std::to_string(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return number(std::to_string(x)); }
  bool number_float(json::number_float_t, const std::string& literal) { return number(literal); }
  bool string(std::string& s) { return scalar(Json_value::Type::string, [&] { return dom_.string(s); }); }
  bool binary(json::binary_t&) { return false; }
  bool key(std::string& k)
  {
    if (state_ == State::top && depth_ == 1) {
      if (k == "rectangles") {
        if (doc_.rectangles_line != 0) throw Json_syntax_error(*line_, "duplicate key 'rectangles'");
        state_ = State::rectangles_expected;
        return true;
      }
    }
    return dom_.key(k);  // the builder refuses a key given twice in one object
  }
  bool start_object(std::size_t n) { return open(true, n); }
  bool end_object() { return close(); }
  bool start_array(std::size_t n) { return open(false, n); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t position, const std::string& token, const nlohmann::detail::exception& ex)
  {
    return dom_.parse_error(position, token, ex);
  }

 private:
  enum class State { before, top, rectangles_expected, rectangles, rectangle_array, rectangle_object };

  std::string what() const { return "rectangle " + std::to_string(doc_.rectangles.size()); }
  [[noreturn]] void fail(long line, const std::string& message) const { throw Input_error(path_, line, message); }

  template <class Dom_call>
  bool scalar(Json_value::Type type, Dom_call dom_call)
  {
    switch (state_) {
      case State::before: fail(*line_, "a scene must be a JSON object");
      case State::rectangles_expected: fail(*line_, "'rectangles' must be an array");
      case State::rectangles: fail(*line_, what() + " must be an array of 4 numbers");
      case State::rectangle_array:
        fail(*line_, what() + ": element " + std::to_string(count_) + " is " + Json_value::type_name(type) + ", not a number");
      default: return dom_call();
    }
  }
  bool number(std::string literal)
  {
    if (state_ != State::rectangle_array) return scalar(Json_value::Type::number, [&] { return dom_.number_literal(std::move(literal)); });
    if (count_ < 4) {
      if (auto err = parse_number(literal, reading_, numbers_[count_])) fail(*line_, what() + ": " + *err);
    }
    ++count_;
    return true;
  }
  bool open(bool object, std::size_t)
  {
    ++depth_;
    switch (state_) {
      case State::before:
        if (!object) fail(*line_, "a scene must be a JSON object");
        state_ = State::top;
        doc_.top.type = Json_value::Type::object;
        doc_.top.line = *line_;
        dom_.adopt(&doc_.top);
        return true;
      case State::rectangles_expected:
        if (object) fail(*line_, "'rectangles' must be an array");
        state_ = State::rectangles;
        doc_.rectangles_line = *line_;
        rectangles_depth_ = depth_;
        return true;
      case State::rectangles:
        element_line_ = *line_;
        if (object) {
          state_ = State::rectangle_object;
          element_ = Json_value();
          element_.type = Json_value::Type::object;
          element_.line = *line_;
          dom_.adopt(&element_);
        } else {
          state_ = State::rectangle_array;
          count_ = 0;
        }
        return true;
      case State::rectangle_array: fail(*line_, what() + ": element " + std::to_string(count_) + " is an array, not a number");
      default: return object ? dom_.start_object(0) : dom_.start_array(0);
    }
  }
  bool close()
  {
    --depth_;
    switch (state_) {
      case State::rectangle_array: {
        if (count_ != 4) fail(element_line_, what() + " must be an array of 4 numbers");
        doc_.rectangles.push_back(checked_rectangle(path_, element_line_, numbers_, what()));
        doc_.lines.push_back(element_line_);
        state_ = State::rectangles;
        return true;
      }
      case State::rectangles:  // the end of "rectangles"
        state_ = State::top;
        dom_.adopt(&doc_.top);
        return true;
      case State::rectangle_object:
        if (depth_ == rectangles_depth_) {  // the element itself closes
          take_rectangle_object();
          state_ = State::rectangles;
          return true;
        }
        return dom_.close();
      default: return dom_.close();
    }
  }
  // {"box": [...], "material": ...}: the box is the rectangle; the other members are the optical reader's.
  void take_rectangle_object()
  {
    const Json_value* box = element_.find("box");
    if (!box) fail(element_.line, what() + ": missing key 'box'");
    const std::vector<FT> v = json_numbers<FT>(path_, *box, 4, reading_, what());
    const FT numbers[4] = {v[0], v[1], v[2], v[3]};
    doc_.rectangles.push_back(checked_rectangle(path_, box->line, numbers, what()));
    doc_.lines.push_back(box->line);
    Json_value rest;
    rest.type = Json_value::Type::object;
    rest.line = element_.line;
    for (auto& m : element_.members)
      if (m.first != "box") rest.members.push_back(std::move(m));
    doc_.rectangle_objects.emplace_back(doc_.rectangles.size() - 1, std::move(rest));
  }

  const std::string& path_;
  Number_reading reading_;
  const int* line_;
  Scene_document<FT>& doc_;
  Json_dom_builder dom_;
  State state_ = State::before;
  int depth_ = 0, rectangles_depth_ = 0;
  long element_line_ = 0;
  std::size_t count_ = 0;
  FT numbers_[4];
  Json_value element_;
};

// Parses the scene JSON text of `path`.
template <class FT>
Scene_document<FT> parse_scene_json(const std::string& path, std::string_view text, Number_reading reading)
{
  Scene_document<FT> doc;
  // At most one rectangle per '[' (its numbers, or its box's): reserved up front.
  doc.rectangles.reserve(static_cast<std::size_t>(std::count(text.begin(), text.end(), '[')));
  advise_huge_pages(doc.rectangles.data(), doc.rectangles.capacity() * sizeof(Rectangle_2<FT>));
  int line = 1, token_line = 1;
  Scene_json_handler<FT> handler(path, reading, &token_line, doc);
  Line_counting_iterator first(text.data(), &line, &token_line), last(text.data() + text.size(), &line, &token_line);
  try {
    nlohmann::json::sax_parse(first, last, &handler);
  } catch (const Json_syntax_error& e) {
    throw Input_error(path, e.line, e.what());
  }
  return doc;
}

}  // namespace internal
}  // namespace staircast

#endif
