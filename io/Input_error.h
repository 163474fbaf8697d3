// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// An input problem: where, and what is wrong (docs/file-formats.md, "Errors").
#ifndef STAIRCAST_IO_INPUT_ERROR_H
#define STAIRCAST_IO_INPUT_ERROR_H

#include <stdexcept>
#include <string>

namespace staircast {

// what() is "FILE:LINE: message", or "FILE: message" for a problem of the whole file (unreadable, empty),
// which has no line.
class Input_error : public std::runtime_error {
 public:
  Input_error(std::string file, long line, std::string message)
      : std::runtime_error(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + message), file_(std::move(file)),
        line_(line), message_(std::move(message))
  {
  }
  const std::string& file() const { return file_; }
  long line() const { return line_; }
  const std::string& message() const { return message_; }

 private:
  std::string file_;
  long line_;
  std::string message_;
};

}  // namespace staircast

#endif
