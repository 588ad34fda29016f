#pragma once
// A small HDF5 writer for run logs (docs/design.md: run logs are HDF5): whole datasets of doubles or 32-bit
// integers, 1-D or rows × columns, in groups, and string/number attributes. Object modification times are
// not recorded, so the same run gives a byte-identical file (the determinism promise). Every failure is a
// std::runtime_error naming the file and the object.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace stc::hal {

class H5Writer {
 public:
  /// Creates (truncates) `path`; throws std::runtime_error naming the file on failure.
  explicit H5Writer(const std::string& path);
  ~H5Writer();
  H5Writer(const H5Writer&) = delete;
  H5Writer& operator=(const H5Writer&) = delete;

  /// "a/b/name": the groups are created as needed. `columns` 0 writes a 1-D dataset.
  void write(const std::string& name, const std::vector<double>& data, std::size_t columns = 0);
  void write(const std::string& name, const std::vector<std::int32_t>& data, std::size_t columns = 0);
  void attribute(const std::string& name, const std::string& value);  ///< on the root group
  void attribute(const std::string& name, double value);
  /// Flushes and closes the file, reporting a failure (a full disk often shows only here); the destructor closes
  /// it too but cannot report.
  void close();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stc::hal
