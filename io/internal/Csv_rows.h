// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Rows of numbers in CSV (docs/file-formats.md): exactly the named columns per line, an optional header of
// exactly those names on the first data line, blank lines and lines starting with '#' skipped. Fields are
// views into the line reader's buffer, numbers parsed in place.
#ifndef STAIRCAST_IO_INTERNAL_CSV_ROWS_H
#define STAIRCAST_IO_INTERNAL_CSV_ROWS_H

#include <staircast/io/Input_error.h>
#include <staircast/io/internal/Line_reader.h>
#include <staircast/io/number_text.h>

#include <CGAL/Exact_rational.h>

#include <array>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace staircast {

enum class Number_reading { nearest_double, exact };

// The longest line a CSV reader accepts: a few fields of at most max_literal_length characters each.
constexpr std::size_t max_line_length = 8192;

namespace internal {

// An exact rational in the kernel's FT. Number types that cannot be made from CGAL::Exact_rational provide
// an overload in their own namespace (kernel/Kernel_with_sqrt.h for CORE::Expr).
template <class FT>
FT rational_to(const CGAL::Exact_rational& q, FT*)
{
  return FT(q);
}

// One number in the kernel's FT. Returns an error text or nothing.
template <class FT>
std::optional<std::string> parse_number(std::string_view literal, Number_reading reading, FT& out)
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

// White space as std::isspace has it in the C locale, without a call per character.
inline bool is_blank(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\v' || c == '\f'; }

inline std::string_view trim(std::string_view s)
{
  while (!s.empty() && is_blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && is_blank(s.back())) s.remove_suffix(1);
  return s;
}

// Rows of N numbers from `lines`, pulled one at a time.
template <class FT, std::size_t N, class Source>
class Number_rows {
 public:
  Number_rows(Line_reader<Source>& lines, const std::array<const char*, N>& columns, Number_reading reading)
      : lines_(lines), columns_(columns), reading_(reading)
  {
  }

  // The next row's numbers and line, or false at the end of the input.
  bool next(std::array<FT, N>& numbers, long& line_number)
  {
    std::string_view line;
    while (lines_.next(line)) {
      const std::string_view t = trim(line);
      if (t.empty() || t[0] == '#') continue;
      line_number = lines_.line_number();
      // Split at commas; a field past the N-th only counts (for the message).
      std::size_t count = 0, from = 0;
      for (;;) {
        const std::size_t comma = t.find(',', from);
        const std::string_view field = t.substr(from, comma == std::string_view::npos ? std::string_view::npos : comma - from);
        if (count < N) fields_[count] = trim(field);
        ++count;
        if (comma == std::string_view::npos) break;
        from = comma + 1;
      }
      if (!seen_first_) {
        seen_first_ = true;
        if (std::isalpha(static_cast<unsigned char>(t[0])) || t[0] == '_') {
          check_header(t, count);
          continue;
        }
      }
      if (count != N)
        throw Input_error(lines_.name(), line_number, "expected " + std::to_string(N) + " columns, found " + std::to_string(count));
      for (std::size_t k = 0; k < N; ++k)
        if (auto err = parse_number(fields_[k], reading_, numbers[k]))
          throw Input_error(lines_.name(), line_number, std::string("column ") + columns_[k] + ": " + *err);
      return true;
    }
    return false;
  }

 private:
  void check_header(std::string_view t, std::size_t count) const
  {
    bool same = count == N;
    for (std::size_t k = 0; same && k < N; ++k) same = fields_[k] == columns_[k];
    if (same) return;
    std::string expected;
    for (const char* c : columns_) expected += (expected.empty() ? "" : ",") + std::string(c);
    throw Input_error(lines_.name(), lines_.line_number(), "unexpected header " + excerpt(t) + " (expected '" + expected + "')");
  }

  Line_reader<Source>& lines_;
  std::array<const char*, N> columns_;
  Number_reading reading_;
  std::array<std::string_view, N> fields_;
  bool seen_first_ = false;
};

}  // namespace internal
}  // namespace staircast

#endif
