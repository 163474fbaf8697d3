// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The paper's claims as the report judges them (docs/report.md, "The paper's claims"): each a quantity
// measured, and the interval where it confirms the paper's statement and the wider one where the statement's
// kind holds but not its number. The verdict is computed from those alone, by the rule it prints.
#ifndef STAIRCAST_APPS_REPORT_CLAIMS_H
#define STAIRCAST_APPS_REPORT_CLAIMS_H

#include <limits>
#include <string>
#include <vector>

namespace staircast_app {

struct Claim_interval {
  double lo = -std::numeric_limits<double>::infinity(), hi = std::numeric_limits<double>::infinity();
  bool contains(double v) const { return lo <= v && v <= hi; }
};

struct Claim {
  std::string id, section;
  std::string paper_says;  // the paper's statement in English (its words, translated)
  std::string measured;    // what was measured, in words with its numbers
  std::string quantity;    // the name of the deciding number, as the rule prints it
  double value = std::numeric_limits<double>::quiet_NaN();  // NaN: not tested
  Claim_interval confirm;  // the paper's statement holds, its number included
  Claim_interval holds;    // its kind holds (contains confirm); outside it the statement is refuted
};

// confirmed (value in confirm), differs (in holds only), refuted (outside holds), not tested (no value).
std::string verdict_of(const Claim& c);
// The rule in words: "confirmed if 40 <= n <= 160; differs if n <= 10000; else refuted".
std::string rule_of(const Claim& c);

// claims.csv: id,section,paper_says,measured,verdict,rule,quantity,value,confirm_lo,confirm_hi,holds_lo,holds_hi
// (RFC 4180 quoting; infinite bounds written as -1e308 and 1e308, an untested value as an empty field).
void write_claims_csv(const std::string& path, const std::vector<Claim>& claims);
// The Markdown table of the report.
std::string claims_table(const std::vector<Claim>& claims);

}  // namespace staircast_app

#endif
