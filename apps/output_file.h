// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// An output file that appears only when complete: written to a temporary file beside the target and renamed
// over it at commit(); removed if the command fails before that. With an empty path it writes to stdout.
#ifndef STAIRCAST_APPS_OUTPUT_FILE_H
#define STAIRCAST_APPS_OUTPUT_FILE_H

#include <cstdio>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <unistd.h>

namespace staircast_app {

class Output_file {
 public:
  explicit Output_file(std::string path) : path_(std::move(path))
  {
    if (path_.empty()) return;
    temp_ = path_ + ".tmp." + std::to_string(::getpid());
    file_.open(temp_, std::ios::binary | std::ios::trunc);
    if (!file_) throw std::runtime_error(path_ + ": cannot open for writing");
  }
  Output_file(const Output_file&) = delete;
  Output_file& operator=(const Output_file&) = delete;
  ~Output_file()
  {
    if (!temp_.empty() && !committed_) {
      file_.close();
      std::remove(temp_.c_str());
    }
  }

  std::ostream& stream() { return path_.empty() ? std::cout : static_cast<std::ostream&>(file_); }

  void commit()
  {
    if (path_.empty()) {
      std::cout.flush();
      return;
    }
    file_.close();
    if (!file_) throw std::runtime_error(path_ + ": write error");
    if (std::rename(temp_.c_str(), path_.c_str()) != 0) throw std::runtime_error(path_ + ": cannot rename temporary file");
    committed_ = true;
  }

 private:
  std::string path_, temp_;
  std::ofstream file_;
  bool committed_ = false;
};

}  // namespace staircast_app

#endif
