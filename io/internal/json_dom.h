// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// A small JSON document tree built by nlohmann-json's SAX parser (io/internal/Scene_json.h builds the
// scene's with it), for one reason: it keeps what the ordinary nlohmann DOM throws away, the source line of
// every value (so that errors name the line) and the literal text of every number (so that --exact-input
// can read 0.1 as 1/10).
#ifndef STAIRCAST_IO_INTERNAL_JSON_DOM_H
#define STAIRCAST_IO_INTERNAL_JSON_DOM_H

#include <staircast/io/number_text.h>

#include <nlohmann/json.hpp>

#include <cstddef>
#include <iterator>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace staircast {
namespace internal {

struct Json_value {
  enum class Type { null, boolean, number, string, array, object };
  Type type = Type::null;
  std::string text;  // number literal or string contents
  bool boolean = false;
  std::vector<Json_value> items;                              // array elements
  std::vector<std::pair<std::string, Json_value>> members;   // object members, in document order
  int line = 0;

  const Json_value* find(const std::string& key) const
  {
    for (const auto& m : members)
      if (m.first == key) return &m.second;
    return nullptr;
  }
  static const char* type_name(Type t)
  {
    switch (t) {
      case Type::null: return "null";
      case Type::boolean: return "a boolean";
      case Type::number: return "a number";
      case Type::string: return "a string";
      case Type::array: return "an array";
      case Type::object: return "an object";
    }
    return "?";
  }
};

struct Json_syntax_error : std::runtime_error {
  Json_syntax_error(int l, const std::string& m) : std::runtime_error(m), line(l) {}
  int line;
};

// Counts lines as nlohmann's lexer consumes characters; `token_line` is the line of the last non-blank one.
class Line_counting_iterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;

  Line_counting_iterator(const char* p, int* line, int* token_line) : p_(p), line_(line), token_line_(token_line) {}
  reference operator*() const { return *p_; }
  Line_counting_iterator& operator++()
  {
    const char c = *p_;
    if (c == '\n') ++*line_;
    else if (c != ' ' && c != '\t' && c != '\r') *token_line_ = *line_;
    ++p_;
    return *this;
  }
  bool operator==(const Line_counting_iterator& o) const { return p_ == o.p_; }
  bool operator!=(const Line_counting_iterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  int* line_;
  int* token_line_;
};

class Json_dom_builder {
 public:
  using json = nlohmann::json;
  explicit Json_dom_builder(const int* token_line) : token_line_(token_line) {}

  bool null() { return add(make(Json_value::Type::null)); }
  bool boolean(bool b)
  {
    Json_value v = make(Json_value::Type::boolean);
    v.boolean = b;
    return add(std::move(v));
  }
  bool number_integer(json::number_integer_t x) { return number(std::to_string(x)); }
  bool number_unsigned(json::number_unsigned_t x) { return number(std::to_string(x)); }
  bool number_float(json::number_float_t, const std::string& literal) { return number(literal); }
  bool string(std::string& s)
  {
    Json_value v = make(Json_value::Type::string);
    v.text = s;
    return add(std::move(v));
  }
  bool binary(json::binary_t&) { return false; }
  bool start_object(std::size_t) { return open(Json_value::Type::object); }
  bool key(std::string& k)
  {
    pending_key_ = k;
    return true;
  }
  bool end_object() { return close(); }
  bool start_array(std::size_t) { return open(Json_value::Type::array); }
  bool end_array() { return close(); }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception& ex)
  {
    std::string what = ex.what();
    // nlohmann's text: "[json.exception.parse_error.101] parse error at line 3, column 5: syntax error ..."
    const std::size_t colon = what.find(": ", what.find("parse error"));
    std::string message = colon == std::string::npos ? what : "JSON " + what.substr(colon + 2);
    if (what.find("number overflow") != std::string::npos) message = "JSON number out of double range";
    if (message.size() > 200) message = message.substr(0, 200) + "...";  // nlohmann quotes the last token read, whole
    throw Json_syntax_error(*token_line_, message);
  }

  // Values from now on go into `node` (a container the caller owns), as if it were the innermost one open.
  void adopt(Json_value* node) { stack_.assign(1, node); }
  bool number_literal(std::string literal) { return number(std::move(literal)); }
  bool close()
  {
    stack_.pop_back();
    return true;
  }

 private:
  Json_value make(Json_value::Type t) const
  {
    Json_value v;
    v.type = t;
    v.line = *token_line_;
    return v;
  }
  bool number(std::string literal)
  {
    Json_value v = make(Json_value::Type::number);
    v.text = std::move(literal);
    return add(std::move(v));
  }
  // Precondition: a container was adopted and is open.
  bool add(Json_value v)
  {
    Json_value& top = *stack_.back();
    if (top.type == Json_value::Type::array) {
      top.items.push_back(std::move(v));
      return true;
    }
    // JSON leaves a repeated key's meaning to the reader; here it is an error, never a silent choice.
    if (top.find(pending_key_)) throw Json_syntax_error(v.line, "duplicate key " + excerpt(pending_key_));
    top.members.emplace_back(pending_key_, std::move(v));
    return true;
  }
  bool open(Json_value::Type t)
  {
    add(make(t));
    Json_value* slot =
        stack_.back()->type == Json_value::Type::array ? &stack_.back()->items.back() : &stack_.back()->members.back().second;
    stack_.push_back(slot);
    return true;
  }
  const int* token_line_;
  std::vector<Json_value*> stack_;
  std::string pending_key_;
};

}  // namespace internal
}  // namespace staircast

#endif
