// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// Writing the report: Markdown text, the raw CSV beside it, and gnuplot scripts that turn the CSV into SVG.
#ifndef STAIRCAST_APPS_REPORT_DOCUMENT_H
#define STAIRCAST_APPS_REPORT_DOCUMENT_H

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace staircast_app {

// A number for the report: fixed decimals, or "-" when there is nothing finite to show (a report never
// prints nan or inf).
inline std::string num(double v, int decimals = 0)
{
  if (!std::isfinite(v)) return "-";
  std::ostringstream s;
  s << std::fixed << std::setprecision(decimals) << v;
  return s.str();
}
// Three significant digits, for values spanning decades.
inline std::string sig(double v)
{
  if (!std::isfinite(v)) return "-";
  const double a = std::abs(v);
  return num(v, a >= 100 ? 0 : a >= 10 ? 1 : a >= 1 ? 2 : 3);
}

class Markdown_table {
 public:
  explicit Markdown_table(std::vector<std::string> header) : header_(std::move(header)) {}
  void row(std::vector<std::string> cells) { rows_.push_back(std::move(cells)); }
  std::string str() const
  {
    std::ostringstream s;
    line(s, header_);
    s << '|';
    for (std::size_t i = 0; i < header_.size(); ++i) s << (i == 0 ? "---|" : "---:|");
    s << '\n';
    for (const auto& r : rows_) line(s, r);
    return s.str();
  }

 private:
  static void line(std::ostringstream& s, const std::vector<std::string>& cells)
  {
    s << '|';
    for (const auto& c : cells) s << ' ' << c << " |";
    s << '\n';
  }
  std::vector<std::string> header_;
  std::vector<std::vector<std::string>> rows_;
};

class Csv_file {
 public:
  Csv_file(const std::string& path, const std::vector<std::string>& columns) : out_(path)
  {
    if (!out_) throw std::runtime_error("report: cannot write " + path);
    for (std::size_t i = 0; i < columns.size(); ++i) out_ << (i ? "," : "") << columns[i];
    out_ << '\n';
    out_ << std::setprecision(10);
  }
  template <class... T>
  void row(const T&... values)
  {
    bool first = true;
    ((out_ << (first ? "" : ",") << values, first = false), ...);
    out_ << '\n' << std::flush;  // gnuplot reads the file while this object is alive
  }
  void row_of(const std::vector<std::string>& values)
  {
    for (std::size_t i = 0; i < values.size(); ++i) out_ << (i ? "," : "") << values[i];
    out_ << '\n' << std::flush;
  }

 private:
  std::ofstream out_;
};

// Runs gnuplot on a script in the report folder (the script reads the CSV files next to it).
inline void run_gnuplot(const std::string& dir, const std::string& script_name, const std::string& script)
{
  {
    std::ofstream out(dir + "/" + script_name);
    out << "set terminal svg size 760,480 dynamic font 'Helvetica,13' background rgb 'white'\nset datafile separator ','\n"
        << "set key top left\nset grid lc rgb '#dddddd'\n"
        << script;
  }
  const std::string command = "cd '" + dir + "' && gnuplot '" + script_name + "' 2> '" + script_name + ".log'";
  if (std::system(command.c_str()) != 0)
    throw std::runtime_error("report: gnuplot failed on " + dir + "/" + script_name + " (see " + script_name + ".log)");
}

}  // namespace staircast_app

#endif
