#include "splinepace/io/text.hpp"

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <iterator>
#include <sstream>
#include <fstream>
#include <system_error>

#include <sys/stat.h>
#include <unistd.h>

#include "splinepace/detail/charconv.hpp"
#include "splinepace/error.hpp"

namespace splinepace::io {
namespace {

[[noreturn]] void fail(const std::string& name, const std::string& what) {
  throw Error(ErrorCode::io_error, name + ": " + what);
}

}  // namespace

std::string display_name(const std::string& path) { return path == "-" ? "<stdin>" : path; }

std::string read_text(const std::string& path) {
  if (path == "-") {
    std::ostringstream ss;
    ss << std::cin.rdbuf();
    return ss.str();
  }
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) fail(path, "cannot open: no such file");
  if (std::filesystem::is_directory(status)) fail(path, "is a directory, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail(path, std::string("cannot open: ") + std::strerror(errno));
  std::string text;
  if (std::filesystem::is_regular_file(status)) {  // one read of the whole file
    std::error_code size_ec;
    const auto size = std::filesystem::file_size(path, size_ec);
    if (!size_ec) {
      text.resize(static_cast<std::size_t>(size));
      in.read(text.data(), static_cast<std::streamsize>(size));
      text.resize(static_cast<std::size_t>(in.gcount()));  // a file that shrank meanwhile
    }
  }
  // Whatever is left (a pipe or device, or a file that grew), by the stream.
  text.append(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) fail(path, "read error");
  return text;
}

OutputFile::OutputFile(const std::string& path) : path_(path) {
  if (path == "-") {
    file_ = stdout;
    return;
  }
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) fail(path, "is a directory; cannot write the output there");
  const std::filesystem::path target(path);
  const std::filesystem::path dir = target.has_parent_path() ? target.parent_path() : std::filesystem::path(".");
  std::string name = ".";
  name += target.filename().string();
  name += ".tmp.XXXXXX";
  std::string pattern = (dir / name).string();
  const int fd = ::mkstemp(pattern.data());
  if (fd < 0) fail(path, std::string("cannot create the output file: ") + std::strerror(errno));
  file_ = ::fdopen(fd, "wb");
  if (!file_) {
    ::close(fd);
    ::unlink(pattern.c_str());
    fail(path, "cannot create the output file");
  }
  temp_ = pattern;
}

OutputFile::~OutputFile() {
  if (file_ && file_ != stdout) std::fclose(file_);
  if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::write(std::string_view data) {
  if (data.empty()) return;
  if (std::fwrite(data.data(), 1, data.size(), file_) != data.size())
    fail(display_name(path_), std::string("write error: ") + std::strerror(errno));
}

bool OutputFile::seekable() const { return file_ != stdout; }

void OutputFile::write_at(std::size_t offset, std::string_view data) {
  if (!seekable()) fail("<stdout>", "cannot go back to rewrite the start of the output on stdout");
  const bool ok = std::fflush(file_) == 0 && std::fseek(file_, static_cast<long>(offset), SEEK_SET) == 0 &&
                  std::fwrite(data.data(), 1, data.size(), file_) == data.size() && std::fflush(file_) == 0 &&
                  std::fseek(file_, 0, SEEK_END) == 0;
  if (!ok) fail(display_name(path_), std::string("write error: ") + std::strerror(errno));
}

void OutputFile::commit() {
  if (file_ == stdout) {
    if (std::fflush(stdout) != 0) fail("<stdout>", "write error");
    committed_ = true;
    return;
  }
  const bool ok = std::fflush(file_) == 0 && !std::ferror(file_);
  const bool closed = std::fclose(file_) == 0;
  file_ = nullptr;
  if (!ok || !closed) fail(path_, std::string("write error: ") + std::strerror(errno));
  // mkstemp creates 0600; give the result the usual permissions of a new file.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  std::error_code ec;
  std::filesystem::permissions(temp_, static_cast<std::filesystem::perms>(0666 & ~mask), ec);
  if (std::rename(temp_.c_str(), path_.c_str()) != 0)
    fail(path_, std::string("cannot write the output file: ") + std::strerror(errno));
  committed_ = true;
}

bool same_file(const std::string& a, const std::string& b) {
  if (a == "-" || b == "-") return false;
  std::error_code ec;
  return std::filesystem::exists(a, ec) && std::filesystem::exists(b, ec) && std::filesystem::equivalent(a, b, ec);
}

void append_number(std::string& out, double value) {
  char buf[32];
  const auto r = detail::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

void append_number(std::string& out, std::size_t value) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, value);
  out.append(buf, static_cast<std::size_t>(r.ptr - buf));
}

std::string quote_value(std::string_view text) {
  std::string out = "'";
  const std::size_t limit = 40;
  for (std::size_t i = 0; i < text.size() && i < limit; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    out += (c >= 0x20 && c < 0x7f) ? static_cast<char>(c) : '?';
  }
  if (text.size() > limit) out += "...";
  out += "'";
  return out;
}

}  // namespace splinepace::io
