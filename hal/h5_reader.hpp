#pragma once
// Reads back what H5Writer wrote (a run log): whole datasets of doubles (1-D or rows × columns) and root
// attributes. Every failure names the file and the object, so `stc measure RUN.h5` / `stc identify` can
// report "no dataset 'truth/x_le_in' in run.h5" as an input error.
#include <memory>
#include <string>
#include <vector>

namespace stc::hal {

/// A dataset read whole: `rows` × `columns` values, row-major (`columns` 1 for a 1-D dataset).
struct H5Table {
  std::vector<double> values;
  std::size_t rows = 0;
  std::size_t columns = 1;
  double at(std::size_t row, std::size_t column) const { return values[row * columns + column]; }
};

class H5Reader {
 public:
  /// Opens `path` read-only (as a SWMR reader when its writer never closed it); throws stc::InputError("file",
  /// ...) when it is missing or not HDF5.
  explicit H5Reader(const std::string& path);
  ~H5Reader();
  H5Reader(const H5Reader&) = delete;
  H5Reader& operator=(const H5Reader&) = delete;

  const std::string& path() const;
  /// True when the file still carries HDF5's "open for write" mark (its writer was killed or lost power before
  /// closing it): it was opened as a SWMR reader, and every dataset reads to the shortest one's rows.
  bool writer_was_open() const;
  bool has(const std::string& name) const;  ///< "a/b/name": a dataset exists there
  /// The dataset converted to double (integer datasets too); throws InputError naming it if absent.
  H5Table read(const std::string& name) const;
  /// A 1-D dataset (or a single column of a 2-D one) as a vector.
  std::vector<double> read_vector(const std::string& name) const;
  std::vector<double> read_column(const std::string& name, std::size_t column) const;
  bool has_attribute(const std::string& name) const;
  std::string attribute_string(const std::string& name) const;
  double attribute_number(const std::string& name) const;

 private:
  bool has_unguarded(const std::string& name) const;
  H5Table read_unguarded(const std::string& name) const;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace stc::hal
