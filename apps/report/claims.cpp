// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
#include "claims.h"

#include "document.h"

#include <cmath>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace staircast_app {

namespace {

std::string bound(double v)
{
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

// "lo <= q <= hi", "q <= hi" or "q >= lo".
std::string interval_text(const Claim_interval& i, const std::string& q)
{
  const bool low = std::isfinite(i.lo), high = std::isfinite(i.hi);
  if (low && high) return i.lo == i.hi ? q + " = " + bound(i.lo) : bound(i.lo) + " <= " + q + " <= " + bound(i.hi);
  if (high) return q + " <= " + bound(i.hi);
  if (low) return q + " >= " + bound(i.lo);
  return "always";
}

std::string csv_field(const std::string& s)
{
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string out = "\"";
  for (char ch : s) out += ch == '"' ? std::string("\"\"") : std::string(1, ch);
  return out + "\"";
}

std::string csv_number(double v)
{
  if (std::isnan(v)) return "";
  if (v == std::numeric_limits<double>::infinity()) return "1e308";
  if (v == -std::numeric_limits<double>::infinity()) return "-1e308";
  std::ostringstream s;
  s.precision(10);
  s << v;
  return s.str();
}

}  // namespace

std::string verdict_of(const Claim& c)
{
  if (std::isnan(c.value)) return "not tested";
  if (c.confirm.contains(c.value)) return "confirmed";
  if (c.holds.contains(c.value)) return "differs";
  return "refuted";
}

std::string rule_of(const Claim& c)
{
  std::string r = "confirmed if " + interval_text(c.confirm, c.quantity);
  if (c.holds.lo != c.confirm.lo || c.holds.hi != c.confirm.hi) r += "; differs if " + interval_text(c.holds, c.quantity);
  return r + "; else refuted";
}

void write_claims_csv(const std::string& path, const std::vector<Claim>& claims)
{
  std::ofstream out(path);
  if (!out) throw std::runtime_error("report: cannot write " + path);
  out << "id,section,paper_says,measured,verdict,rule,quantity,value,confirm_lo,confirm_hi,holds_lo,holds_hi\n";
  for (const Claim& c : claims)
    out << csv_field(c.id) << ',' << csv_field(c.section) << ',' << csv_field(c.paper_says) << ',' << csv_field(c.measured) << ','
        << csv_field(verdict_of(c)) << ',' << csv_field(rule_of(c)) << ',' << csv_field(c.quantity) << ',' << csv_number(c.value) << ','
        << csv_number(c.confirm.lo) << ',' << csv_number(c.confirm.hi) << ',' << csv_number(c.holds.lo) << ',' << csv_number(c.holds.hi)
        << '\n';
}

std::string claims_table(const std::vector<Claim>& claims)
{
  Markdown_table t({"id", "the paper says", "measured", "rule", "verdict"});
  for (const Claim& c : claims) {
    const std::string v = verdict_of(c);
    t.row({"`" + c.id + "`", c.paper_says + " (" + c.section + ")", c.measured, rule_of(c), v == "confirmed" ? v : "**" + v + "**"});
  }
  return t.str();
}

}  // namespace staircast_app
