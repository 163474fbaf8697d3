// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// An output file that appears only when complete (docs/file-formats.md, "Output files"). The path is
// resolved through symbolic links first, so that a link keeps pointing where it did:
//   - a regular file, or nothing yet: written to a temporary beside the resolved target and renamed over it
//     at commit(); removed if the command fails before that;
//   - anything else (a FIFO, a character device, a socket): written directly, never renamed over, since
//     replacing it would replace the device; such a stream cannot be taken back, so a failure after the
//     first byte leaves what was written;
//   - a directory: an error.
// With an empty path it writes to stdout.
#ifndef STAIRCAST_APPS_OUTPUT_FILE_H
#define STAIRCAST_APPS_OUTPUT_FILE_H

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <unistd.h>

namespace staircast_app {

class Output_file {
 public:
  explicit Output_file(std::string path) : path_(std::move(path))
  {
    if (path_.empty()) return;
    const std::filesystem::path target = resolved(path_);
    std::error_code ec;
    const std::filesystem::file_status status = std::filesystem::status(target, ec);
    if (std::filesystem::is_directory(status)) throw std::runtime_error(path_ + ": is a directory");
    if (std::filesystem::exists(status) && !std::filesystem::is_regular_file(status)) {
      file_.open(target, std::ios::binary);  // a FIFO or device: written in place
      if (!file_) throw std::runtime_error(path_ + ": cannot open for writing");
      return;
    }
    target_ = target.string();
    temp_ = target_ + ".tmp." + std::to_string(::getpid());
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
  // Whether what was written disappears if the command fails before commit() (a regular file's temporary),
  // unlike standard output, a FIFO or a device.
  bool can_take_back() const { return !temp_.empty(); }

  void commit()
  {
    if (path_.empty()) {
      std::cout.flush();
      return;
    }
    file_.close();
    if (!file_) throw std::runtime_error(path_ + ": write error");
    if (!temp_.empty() && std::rename(temp_.c_str(), target_.c_str()) != 0)
      throw std::runtime_error(path_ + ": cannot rename temporary file");
    committed_ = true;
  }

 private:
  // The path with every symbolic link followed (a dangling link gives its missing target).
  static std::filesystem::path resolved(const std::filesystem::path& path)
  {
    std::filesystem::path p = path;
    for (int depth = 0; depth < 40; ++depth) {
      std::error_code ec;
      if (!std::filesystem::is_symlink(std::filesystem::symlink_status(p, ec))) return p;
      const std::filesystem::path link = std::filesystem::read_symlink(p, ec);
      if (ec) return p;
      p = link.is_absolute() ? link : p.parent_path() / link;
    }
    throw std::runtime_error(path.string() + ": too many levels of symbolic links");
  }

  std::string path_, target_, temp_;
  std::ofstream file_;
  bool committed_ = false;
};

}  // namespace staircast_app

#endif
