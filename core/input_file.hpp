#pragma once
// Reading one input file whole, checked before a byte is parsed: it must exist, be a regular file (a directory
// or a device is refused by name, not handed to a parser) and be no larger than its format's limit, so that a
// wrong or runaway file is refused at once instead of after the parser has spent minutes and gigabytes on it.
// Every text reader (YAML formats, CSV) goes through here; the limits are stated in docs/formats/.
#include <cstddef>
#include <fstream>
#include <iterator>
#include <string>
#include <system_error>
#include <filesystem>

#include "core/error.hpp"

namespace stc {

/// The size limits of the text formats, bytes. The largest shipped file of each is far below (the plant
/// calibration, the largest YAML, is 15 kB; the identification CSVs of a 60 s run at 1 kHz are about 4 MB).
inline constexpr std::size_t kYamlMaxBytes = std::size_t{1} << 20;  // 1 MiB
inline constexpr std::size_t kCsvMaxBytes = std::size_t{64} << 20;  // 64 MiB

/// Checks that `path` names a regular file of at most `max_bytes`; an InputError naming `param` and the path
/// otherwise. Returns the size.
inline std::size_t check_input_file(const std::string& path, const std::string& param, std::size_t max_bytes) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (path.empty()) throw InputError(param, "an empty path; expected a file");
  if (ec || !fs::exists(st)) throw InputError(param, "cannot open '" + path + "': no such file; expected an existing file");
  if (fs::is_directory(st)) throw InputError(param, "'" + path + "' is a directory; expected a file");
  if (!fs::is_regular_file(st)) throw InputError(param, "'" + path + "' is not a regular file; expected a file");
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) throw InputError(param, "cannot read the size of '" + path + "': " + ec.message());
  if (size > max_bytes)
    throw InputError(param, "'" + path + "' is " + std::to_string(size) + " bytes; expected at most " +
                                std::to_string(max_bytes) + " bytes (the format's limit)");
  return static_cast<std::size_t>(size);
}

/// The whole text of a checked input file (check_input_file, then read; a read that fails is an InputError too).
inline std::string read_input_file(const std::string& path, const std::string& param, std::size_t max_bytes) {
  const std::size_t size = check_input_file(path, param, max_bytes);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(param, "cannot open '" + path + "'");
  std::string text;
  text.reserve(size);
  text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(param, "cannot read '" + path + "'");
  if (text.size() > max_bytes)  // a file that grew while it was read
    throw InputError(param, "'" + path + "' grew while read; expected at most " + std::to_string(max_bytes) + " bytes");
  return text;
}

}  // namespace stc
