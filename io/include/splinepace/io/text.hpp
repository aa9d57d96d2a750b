// Reading whole input files and writing output files completely or not at all.
#pragma once

#include <cstdio>
#include <string>
#include <string_view>

#include "splinepace/large_allocator.hpp"

namespace splinepace::io {

/// The name used in messages for a path: "<stdin>" for "-".
std::string display_name(const std::string& path);

/// The whole content of a file, or of standard input for "-".
/// @throws splinepace::Error (io_error) naming the file: missing, a directory, unreadable.
std::string read_text(const std::string& path);

/// An output that appears completely or not at all: writes go to a temporary file in the
/// target's directory, renamed over the target by commit(); destroyed without commit()
/// (an exception on the way), the temporary file is removed. "-" writes to stdout.
class OutputFile {
 public:
  /// @throws splinepace::Error (io_error) if the file cannot be created.
  explicit OutputFile(const std::string& path);
  OutputFile(const OutputFile&) = delete;
  OutputFile& operator=(const OutputFile&) = delete;
  ~OutputFile();

  /// @throws splinepace::Error (io_error) on a write error (a full disk).
  void write(std::string_view data);
  /// False for stdout.
  bool seekable() const;
  /// Overwrites bytes already written, from `offset` (a header whose numbers are known only at
  /// the end), then goes on at the end.
  /// @throws splinepace::Error (io_error) on stdout or a write error.
  void write_at(std::size_t offset, std::string_view data);
  /// @throws splinepace::Error (io_error) if flushing or renaming fails.
  void commit();

 private:
  std::string path_;
  std::string temp_;
  std::FILE* file_ = nullptr;
  bool committed_ = false;
};

/// True when both paths name the same existing file (so writing one would destroy the other).
bool same_file(const std::string& a, const std::string& b);

/// Shortest decimal text that reads back as the same double (std::to_chars), appended.
void append_number(std::string& out, double value);
void append_number(std::string& out, std::size_t value);

/// Text in memory that can be large (rows of samples), backed by huge pages.
using TextBuffer = std::basic_string<char, std::char_traits<char>, LargeAllocator<char>>;

/// A value quoted for an error message: at most 40 characters, non-printables as '?'.
std::string quote_value(std::string_view text);

}  // namespace splinepace::io
