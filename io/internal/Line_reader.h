// Copyright (c) 2026 staircast authors. SPDX-License-Identifier: GPL-3.0-or-later
//
// The lines of a file or of bytes in memory, read in large blocks into one buffer and handed out as views
// into it: no copy of a line, no string per line, memory bounded by the block size whatever the file's
// size. A UTF-8 byte-order mark at the start is skipped, a line's '\r' before its '\n' dropped, and a last
// line without '\n' is a line.
#ifndef STAIRCAST_IO_INTERNAL_LINE_READER_H
#define STAIRCAST_IO_INTERNAL_LINE_READER_H

#include <staircast/io/Input_error.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

namespace staircast {
namespace internal {

// Bytes from a file (POSIX read: no stream buffering on top of ours).
class File_source {
 public:
  explicit File_source(const std::string& path) : path_(path), fd_(::open(path.c_str(), O_RDONLY | O_CLOEXEC))
  {
    if (fd_ < 0) throw Input_error(path, 0, "cannot open file for reading");
    struct stat st;
    if (::fstat(fd_, &st) == 0 && S_ISDIR(st.st_mode)) {
      ::close(fd_);
      throw Input_error(path, 0, "is a directory, not a file");
    }
    if (::fstat(fd_, &st) == 0 && S_ISREG(st.st_mode)) size_ = static_cast<std::size_t>(st.st_size);
  }
  File_source(const File_source&) = delete;
  File_source& operator=(const File_source&) = delete;
  ~File_source() { ::close(fd_); }

  // Up to n bytes into buffer; 0 at the end.
  std::size_t read(char* buffer, std::size_t n)
  {
    for (;;) {
      const ssize_t got = ::read(fd_, buffer, n);
      if (got >= 0) return static_cast<std::size_t>(got);
      if (errno != EINTR) throw Input_error(path_, 0, "read error");
    }
  }
  const std::string& name() const { return path_; }
  std::size_t size() const { return size_; }  // 0 when not a regular file

 private:
  std::string path_;
  int fd_;
  std::size_t size_ = 0;
};

// Bytes in memory (tests, the readers' fuzz target).
class Memory_source {
 public:
  Memory_source(std::string name, std::string_view bytes) : name_(std::move(name)), bytes_(bytes) {}
  std::size_t read(char* buffer, std::size_t n)
  {
    const std::size_t count = std::min(n, bytes_.size() - at_);
    std::memcpy(buffer, bytes_.data() + at_, count);
    at_ += count;
    return count;
  }
  const std::string& name() const { return name_; }
  std::size_t size() const { return bytes_.size(); }

 private:
  std::string name_;
  std::string_view bytes_;
  std::size_t at_ = 0;
};

template <class Source>
class Line_reader {
 public:
  static constexpr std::size_t default_block = std::size_t(1) << 22;

  // Lines longer than max_line bytes are an error ("line longer than ..."), found before the line is read
  // whole; the buffer holds a block and one such line.
  Line_reader(Source& source, std::size_t max_line, std::size_t block = default_block)
      : source_(source), max_line_(max_line), block_(std::max<std::size_t>(block, 1)), buffer_(block_ + max_line_ + 1)
  {
  }

  // The next line (a view into the buffer, valid until the next call), or false at the end.
  bool next(std::string_view& line)
  {
    for (;;) {
      if (const char* newline = static_cast<const char*>(std::memchr(buffer_.data() + begin_, '\n', end_ - begin_))) {
        const std::size_t length = static_cast<std::size_t>(newline - (buffer_.data() + begin_));
        if (length > max_line_) too_long(length);
        line = cut(length);
        begin_ += length + 1;
        return true;
      }
      if (end_ - begin_ > max_line_) too_long(end_ - begin_);
      if (at_end_) {
        if (begin_ == end_) return false;
        line = cut(end_ - begin_);  // the last line, without '\n'
        begin_ = end_;
        return true;
      }
      refill();
    }
  }
  // About how many lines the whole input has, from the size of the input and the lines of the bytes read
  // so far (for reserving); 0 when the size is not known.
  std::size_t estimated_lines() const
  {
    if (source_.size() == 0 || end_ == 0) return 0;
    const std::size_t newlines = static_cast<std::size_t>(std::count(buffer_.begin(), buffer_.begin() + static_cast<std::ptrdiff_t>(end_), '\n'));
    const double per_byte = static_cast<double>(newlines + 1) / static_cast<double>(end_);
    return static_cast<std::size_t>(per_byte * static_cast<double>(source_.size()) * 1.02) + 16;
  }
  // The number of the line `next` returned last (1 for the first).
  long line_number() const { return line_number_; }
  const std::string& name() const { return source_.name(); }
  std::size_t bytes_read() const { return bytes_read_; }

 private:
  std::string_view cut(std::size_t length)
  {
    ++line_number_;
    std::string_view line(buffer_.data() + begin_, length);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line_number_ == 1 && line.substr(0, 3) == "\xEF\xBB\xBF") line.remove_prefix(3);  // UTF-8 byte-order mark
    return line;
  }
  // Moves the unfinished line to the front and reads a block after it.
  void refill()
  {
    const std::size_t pending = end_ - begin_;
    std::memmove(buffer_.data(), buffer_.data() + begin_, pending);
    begin_ = 0;
    end_ = pending;
    std::size_t room = buffer_.size() - end_;
    std::size_t got = 0;
    while (room > 0) {  // a source may return less than asked before its end
      const std::size_t n = source_.read(buffer_.data() + end_, std::min(room, block_));
      if (n == 0) {
        at_end_ = true;
        break;
      }
      end_ += n;
      room -= n;
      got += n;
      if (got >= block_) break;
    }
    bytes_read_ += got;
  }
  [[noreturn]] void too_long(std::size_t length) const
  {
    throw Input_error(source_.name(), line_number_ + 1,
                      "line longer than " + std::to_string(max_line_) + " bytes (" + (at_end_ || length <= max_line_ ? "" : "at least ") +
                          std::to_string(length) + ")");
  }

  Source& source_;
  std::size_t max_line_, block_;
  std::vector<char> buffer_;
  std::size_t begin_ = 0, end_ = 0;  // the unread bytes
  bool at_end_ = false;
  long line_number_ = 0;
  std::size_t bytes_read_ = 0;
};

}  // namespace internal
}  // namespace staircast

#endif
