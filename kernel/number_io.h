// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Reading and writing numbers without silent rounding: input literals as the nearest double (every kernel sees
// the same input) or, on request, as exact rationals; output as shortest round-trip decimals and as exact
// fractions p/q.
#ifndef STAIRCAST_KERNEL_NUMBER_IO_H
#define STAIRCAST_KERNEL_NUMBER_IO_H

#include <staircast/kernel/internal/number_traits.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/number_utils.h>

#include <charconv>
#include <cmath>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>

namespace staircast {

// ---- input -------------------------------------------------------------------------------------------------

// Parses a decimal floating-point literal (no leading '+', no hex, no "nan"/"inf") into the nearest double.
// Returns an error text, or an empty optional on success. Leading and trailing blanks are ignored.
inline std::optional<std::string> parse_double(std::string_view text, double& value)
{
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  if (text.empty()) return std::string("empty field");
  const char* first = text.data();
  const char* last = text.data() + text.size();
  // from_chars accepts "inf" and "nan"; the contract rejects them with their own message.
  for (const char* p = first; p != last; ++p) {
    const char c = *p;
    const bool ok = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
    if (!ok) {
      std::string lower(text);
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (lower.find("nan") != std::string::npos) return "not a number: '" + std::string(text) + "'";
      if (lower.find("inf") != std::string::npos) return "infinite number: '" + std::string(text) + "'";
      return "malformed number: '" + std::string(text) + "'";
    }
  }
  if (*first == '+') return "malformed number: '" + std::string(text) + "'";
  const std::from_chars_result res = std::from_chars(first, last, value, std::chars_format::general);
  if (res.ec == std::errc::result_out_of_range) return "number out of double range: '" + std::string(text) + "'";
  if (res.ec != std::errc() || res.ptr != last) return "malformed number: '" + std::string(text) + "'";
  if (!std::isfinite(value)) return "infinite number: '" + std::string(text) + "'";
  return std::nullopt;
}

// Parses a decimal literal (123, -1.25, 3e-7) or a fraction p/q of integers exactly.
inline std::optional<std::string> parse_exact_rational(std::string_view text, CGAL::Exact_rational& value)
{
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  const std::string all(text);
  const auto malformed = [&] { return std::optional<std::string>("malformed number: '" + all + "'"); };
  if (text.empty()) return std::string("empty field");

  const auto digits_only = [](std::string_view s) {
    if (s.empty()) return false;
    for (char c : s) if (c < '0' || c > '9') return false;
    return true;
  };
  bool negative = false;
  if (text.front() == '-') { negative = true; text.remove_prefix(1); }

  using FTr = CGAL::Fraction_traits<CGAL::Exact_rational>;
  using Integer = FTr::Numerator_type;
  const std::size_t slash = text.find('/');
  CGAL::Exact_rational result;
  if (slash != std::string_view::npos) {
    const std::string_view p = text.substr(0, slash), q = text.substr(slash + 1);
    if (!digits_only(p) || !digits_only(q)) return malformed();
    const Integer den(std::string(q).c_str());
    if (CGAL::is_zero(den)) return "zero denominator: '" + all + "'";
    result = FTr::Compose()(Integer(std::string(p).c_str()), den);
  } else {
    std::string_view mantissa = text, exponent_text;
    const std::size_t e = text.find_first_of("eE");
    if (e != std::string_view::npos) { mantissa = text.substr(0, e); exponent_text = text.substr(e + 1); }
    const std::size_t dot = mantissa.find('.');
    std::string int_digits(mantissa.substr(0, dot));
    std::string frac_digits(dot == std::string_view::npos ? std::string_view() : mantissa.substr(dot + 1));
    if (int_digits.empty() && frac_digits.empty()) return malformed();
    if (!int_digits.empty() && !digits_only(int_digits)) return malformed();
    if (!frac_digits.empty() && !digits_only(frac_digits)) return malformed();
    long exponent = 0;
    if (e != std::string_view::npos) {
      std::string_view ex = exponent_text;
      bool ex_negative = false;
      if (!ex.empty() && (ex.front() == '-' || ex.front() == '+')) { ex_negative = ex.front() == '-'; ex.remove_prefix(1); }
      if (!digits_only(ex) || ex.size() > 6) return malformed();
      exponent = std::stol(std::string(ex));
      if (ex_negative) exponent = -exponent;
    }
    exponent -= static_cast<long>(frac_digits.size());
    const std::string all_digits = (int_digits + frac_digits).empty() ? "0" : int_digits + frac_digits;
    Integer numerator(all_digits.c_str());
    Integer power(1);
    for (long k = 0; k < (exponent < 0 ? -exponent : exponent); ++k) power = power * Integer(10);
    result = exponent >= 0 ? FTr::Compose()(numerator * power, Integer(1)) : FTr::Compose()(numerator, power);
  }
  value = negative ? -result : result;
  return std::nullopt;
}

// ---- exact values of a kernel number ------------------------------------------------------------------------

namespace internal {
template <class FT>
decltype(auto) exact_value(const FT& x)
{
  if constexpr (std::is_floating_point<FT>::value) return CGAL::Exact_rational(x);
  else if constexpr (Is_lazy_exact_nt<FT>::value) return CGAL::exact(x);
  else return (x);
}
}  // namespace internal

// The double nearest to x (ties to even), also for exact numbers: CGAL::to_double of a rational truncates.
template <class FT>
double nearest_double(const FT& x)
{
  if constexpr (std::is_floating_point<FT>::value) {
    return static_cast<double>(x);
  } else {
    const auto& e = internal::exact_value(x);
    using ET = std::decay_t<decltype(e)>;
    const std::pair<double, double> iv = CGAL::to_interval(e);
    if (iv.first == iv.second) return iv.first;
    // Beyond the largest double: IEEE rounds to infinity from half an ulp above DBL_MAX (2^1024 - 2^970).
    constexpr double max = std::numeric_limits<double>::max();
    if (!std::isfinite(iv.second)) return e < ET(max) + ET(std::ldexp(1.0, 970)) ? max : iv.second;
    if (!std::isfinite(iv.first)) return e > ET(-max) - ET(std::ldexp(1.0, 970)) ? -max : iv.first;
    // iv.first < e < iv.second are adjacent doubles (to_interval is tight for rationals).
    const ET mid = (ET(iv.first) + ET(iv.second)) / ET(2);
    const CGAL::Comparison_result c = CGAL::compare(e, mid);
    if (c == CGAL::SMALLER) return iv.first;
    if (c == CGAL::LARGER) return iv.second;
    // Exactly half-way: the one with an even mantissa.
    int exp_lo;
    const double m_lo = std::frexp(iv.first, &exp_lo);
    const double scaled = std::ldexp(m_lo, 53);
    return std::fmod(scaled, 2.0) == 0.0 ? iv.first : iv.second;
  }
}

// Shortest decimal that reads back as the same double.
inline std::string shortest_decimal(double x)
{
  char buffer[64];
  const std::to_chars_result res = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, res.ptr);
}

// An exact number as "p/q" in lowest terms, or "p" when it is an integer.
template <class FT>
std::string exact_fraction(const FT& x)
{
  const auto& e = internal::exact_value(x);
  using ET = std::decay_t<decltype(e)>;
  using FTr = CGAL::Fraction_traits<ET>;
  typename FTr::Numerator_type num;
  typename FTr::Denominator_type den;
  typename FTr::Decompose()(e, num, den);
  std::ostringstream out;
  out << num;
  if (den != typename FTr::Denominator_type(1)) out << '/' << den;
  return out.str();
}

}  // namespace staircast

#endif
