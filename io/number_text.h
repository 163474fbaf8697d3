// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Numbers as text, without silent rounding: input literals as the nearest double (every kernel sees the same
// input) or, on request, as exact rationals; output as shortest round-trip decimals, and as decimals of a
// given number of digits where no double holds the value. Exact fractions p/q: kernel/number_conversions.h.
#ifndef STAIRCAST_IO_NUMBER_TEXT_H
#define STAIRCAST_IO_NUMBER_TEXT_H

#include <staircast/kernel/number_conversions.h>

#include <CGAL/Exact_rational.h>
#include <CGAL/Fraction_traits.h>
#include <CGAL/Lazy_exact_nt.h>
#include <CGAL/number_utils.h>

#include <algorithm>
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

// The longest number literal a reader accepts: a double needs at most 17 significant digits, and a literal
// with more (or an exact fraction) still fits; a longer field is an error before anything else is done with it.
constexpr std::size_t max_literal_length = 1024;

// Text quoted in an error message: at most its first 40 characters, then "...", so that a huge field makes
// a short line.
inline std::string excerpt(std::string_view text)
{
  constexpr std::size_t shown = 40;
  if (text.size() <= shown) return "'" + std::string(text) + "'";
  return "'" + std::string(text.substr(0, shown)) + "...' (" + std::to_string(text.size()) + " characters)";
}

// Parses a decimal floating-point literal (no leading '+', no hex, no "nan"/"inf") into the nearest double.
// Returns an error text, or an empty optional on success. Leading and trailing blanks are ignored. The
// literal is parsed first (std::from_chars rejects a leading '+' and hex in this format); only a literal
// that is not a finite double is looked at again, for the message.
inline std::optional<std::string> parse_double(std::string_view text, double& value)
{
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  if (text.empty()) return std::string("empty field");
  if (text.size() > max_literal_length) return "number literal longer than " + std::to_string(max_literal_length) + " characters: " + excerpt(text);
  const char* first = text.data();
  const char* last = text.data() + text.size();
  const std::from_chars_result res = std::from_chars(first, last, value, std::chars_format::general);
  if (res.ec == std::errc() && res.ptr == last && std::isfinite(value)) return std::nullopt;
  // Not a finite double: which error. from_chars also reads "inf" and "nan"; the contract names them.
  for (const char* p = first; p != last; ++p) {
    const char c = *p;
    const bool ok = (c >= '0' && c <= '9') || c == '.' || c == '-' || c == '+' || c == 'e' || c == 'E';
    if (!ok) {
      std::string lower(text);
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (lower.find("nan") != std::string::npos) return "not a number: " + excerpt(text);
      if (lower.find("inf") != std::string::npos) return "infinite number: " + excerpt(text);
      return "malformed number: " + excerpt(text);
    }
  }
  if (res.ec == std::errc::result_out_of_range) return "number out of double range: " + excerpt(text);
  return "malformed number: " + excerpt(text);
}

namespace internal {

// A non-empty run of decimal digits as an integer, read in base 10. The integer types of CGAL's rationals
// read a string with C's base prefixes ("025" is octal, "0x" hex), so the leading zeros are dropped first.
template <class Integer>
Integer decimal_integer(std::string_view digits)
{
  const std::size_t first = std::min(digits.find_first_not_of('0'), digits.size() - 1);
  return Integer(std::string(digits.substr(first)).c_str());
}

// 10^e by repeated squaring.
template <class Integer>
Integer power_of_ten(unsigned long e)
{
  Integer result(1), base(10);
  for (; e > 0; e >>= 1) {
    if (e & 1) result = result * base;
    if (e > 1) base = base * base;
  }
  return result;
}

inline bool is_digits(std::string_view s)
{
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

}  // namespace internal

// The largest decimal exponent an exact literal may carry (|e| <= 9999): 10^9999 is already a 33,000-bit
// integer, and every predicate on such a number pays for its length.
constexpr long max_exact_exponent = 9999;

// Parses a decimal literal (123, -1.25, 3e-7, .5, 007.50) or a fraction p/q of digit strings exactly, in
// base 10 throughout. A leading '+' is rejected, as in parse_double.
inline std::optional<std::string> parse_exact_rational(std::string_view text, CGAL::Exact_rational& value)
{
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t' || text.back() == '\r')) text.remove_suffix(1);
  const std::string_view all = text;
  const auto malformed = [&] { return std::optional<std::string>("malformed number: " + excerpt(all)); };
  if (text.empty()) return std::string("empty field");
  if (text.size() > max_literal_length) return "number literal longer than " + std::to_string(max_literal_length) + " characters: " + excerpt(all);

  bool negative = false;
  if (text.front() == '-') {
    negative = true;
    text.remove_prefix(1);
  }

  using FTr = CGAL::Fraction_traits<CGAL::Exact_rational>;
  using Integer = FTr::Numerator_type;
  CGAL::Exact_rational result;
  if (const std::size_t slash = text.find('/'); slash != std::string_view::npos) {
    const std::string_view p = text.substr(0, slash), q = text.substr(slash + 1);
    if (!internal::is_digits(p) || !internal::is_digits(q)) return malformed();
    const Integer den = internal::decimal_integer<Integer>(q);
    if (CGAL::is_zero(den)) return "zero denominator: " + excerpt(all);
    result = FTr::Compose()(internal::decimal_integer<Integer>(p), den);
  } else {
    std::string_view mantissa = text;
    long exponent = 0;
    if (const std::size_t e = text.find_first_of("eE"); e != std::string_view::npos) {
      mantissa = text.substr(0, e);
      std::string_view ex = text.substr(e + 1);
      bool ex_negative = false;
      if (!ex.empty() && (ex.front() == '-' || ex.front() == '+')) {
        ex_negative = ex.front() == '-';
        ex.remove_prefix(1);
      }
      if (!internal::is_digits(ex)) return malformed();
      const std::string_view significant = ex.substr(std::min(ex.find_first_not_of('0'), ex.size()));
      if (significant.size() > 4 || (significant.size() == 4 && significant > "9999"))
        return "exponent out of range in exact input (at most " + std::to_string(max_exact_exponent) + " in magnitude): " + excerpt(all);
      for (char c : ex) exponent = 10 * exponent + (c - '0');
      if (ex_negative) exponent = -exponent;
    }
    const std::size_t dot = mantissa.find('.');
    const std::string_view int_digits = mantissa.substr(0, dot);
    const std::string_view frac_digits = dot == std::string_view::npos ? std::string_view() : mantissa.substr(dot + 1);
    if (int_digits.empty() && frac_digits.empty()) return malformed();
    if (!int_digits.empty() && !internal::is_digits(int_digits)) return malformed();
    if (!frac_digits.empty() && !internal::is_digits(frac_digits)) return malformed();
    exponent -= static_cast<long>(frac_digits.size());
    const Integer numerator = internal::decimal_integer<Integer>(std::string(int_digits) + std::string(frac_digits));
    const Integer power = internal::power_of_ten<Integer>(static_cast<unsigned long>(exponent < 0 ? -exponent : exponent));
    result = exponent >= 0 ? FTr::Compose()(numerator * power, Integer(1)) : FTr::Compose()(numerator, power);
  }
  value = negative ? -result : result;
  return std::nullopt;
}

// Shortest decimal that reads back as the same double.
inline std::string shortest_decimal(double x)
{
  char buffer[64];
  const std::to_chars_result res = std::to_chars(buffer, buffer + sizeof buffer, x);
  return std::string(buffer, res.ptr);
}

// An exact rational as a decimal of `digits` significant digits (rounded half up), in the form of
// std::to_chars' scientific output ("1.2345e+310"; "0" for zero): for values beyond the double range, where
// no shortest double exists.
inline std::string decimal_digits(const CGAL::Exact_rational& q, int digits)
{
  using FTr = CGAL::Fraction_traits<CGAL::Exact_rational>;
  using Integer = FTr::Numerator_type;
  if (CGAL::is_zero(q)) return "0";
  Integer num, den;
  FTr::Decompose()(q, num, den);
  const bool negative = num < 0;
  if (negative) num = -num;
  // e: the decimal exponent of the leading digit, first estimated from the two lengths, then corrected so
  // that 10^(digits-1) <= round(|q| 10^(digits-1-e)) < 10^digits.
  const auto bits = [](Integer v) {
    long count = 0;
    for (; v > 0; v /= Integer(1 << 16)) count += 16;
    return count;
  };
  long e = static_cast<long>(std::floor(static_cast<double>(bits(num) - bits(den)) * 0.30102999566398120));
  const Integer low = internal::power_of_ten<Integer>(static_cast<unsigned long>(digits - 1));
  const Integer high = low * Integer(10);
  Integer m;
  for (int attempt = 0; attempt < 64; ++attempt) {
    const long shift = digits - 1 - e;
    const Integer scale = internal::power_of_ten<Integer>(static_cast<unsigned long>(shift < 0 ? -shift : shift));
    const Integer n = shift >= 0 ? num * scale : num;
    const Integer d = shift >= 0 ? den : den * scale;
    m = (Integer(2) * n + d) / (Integer(2) * d);  // round half up
    if (m >= high) ++e;
    else if (m < low) --e;
    else break;
  }
  std::ostringstream digits_text;
  digits_text << m;
  std::string text = digits_text.str();
  while (text.size() > 1 && text.back() == '0') text.pop_back();
  std::string out = negative ? "-" : "";
  out += text.substr(0, 1);
  if (text.size() > 1) out += "." + text.substr(1);
  out += (e < 0 ? "e-" : "e+");
  const long magnitude = e < 0 ? -e : e;
  out += (magnitude < 10 ? "0" : "") + std::to_string(magnitude);
  return out;
}

}  // namespace staircast

#endif
