#pragma once
// A text output that is either written whole or not at all. The bytes go to PATH.partial; commit() flushes and
// checks the stream (a full disk, a quota or an I/O error shows there, often only at the flush) and renames it onto
// PATH. Destroyed without commit() — an exception on the way, a failed write — the partial file is removed, so a
// reader never meets a truncated CSV or YAML that looks complete. Every failure is a std::runtime_error naming the
// file and the system's reason (the command line maps it to exit 1).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>

namespace stc {

class AtomicFile {
 public:
  explicit AtomicFile(std::string path) : path_(std::move(path)), partial_(path_ + ".partial") {
    std::error_code ec;
    if (std::filesystem::is_directory(path_, ec))
      throw std::runtime_error("cannot write '" + path_ + "': it is a directory");
    out_.open(partial_, std::ios::out | std::ios::trunc | std::ios::binary);
    if (!out_) fail("cannot create it");
  }
  ~AtomicFile() {
    if (committed_) return;
    out_.close();
    std::error_code ec;
    std::filesystem::remove(partial_, ec);  // nothing half-written stays behind
  }
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;

  std::ostream& stream() { return out_; }
  const std::string& path() const { return path_; }

  /// Flushes, checks every write and renames the file into place.
  void commit() {
    out_.flush();
    if (!out_) fail("a write failed");
    out_.close();
    if (out_.fail()) fail("closing it failed");
    std::error_code ec;
    std::filesystem::rename(partial_, path_, ec);
    if (ec) {
      errno = ec.value();
      fail("cannot move it into place");
    }
    committed_ = true;
  }

 private:
  [[noreturn]] void fail(const std::string& what) {
    const int e = errno;
    throw std::runtime_error("cannot write '" + path_ + "': " + what + (e ? std::string(" (") + std::strerror(e) + ")" : ""));
  }
  std::string path_, partial_;
  std::ofstream out_;
  bool committed_ = false;
};

}  // namespace stc
