// H5Reader over the HDF5 C++ API (hal/h5_reader.hpp): a dataset's path checked link by link before it is opened, the
// values read as native doubles (HDF5 converts integer datasets), and every miss an InputError naming file and object.
#include "hal/h5_reader.hpp"

#include <H5Cpp.h>

#include <algorithm>
#include <limits>

#include "core/error.hpp"

namespace stc::hal {

struct H5Reader::Impl {
  std::string path;
  H5::H5File file;
  bool writer_open = false;  // opened only as a SWMR reader: the writer never closed the file
  hsize_t row_limit = 0;     // with writer_open: the shortest first dimension of any dataset
  explicit Impl(const std::string& p) : path(p) { open(); }

  /// A file whose writer was killed keeps HDF5's "open for write" mark, and a plain read-only open refuses it;
  /// the SWMR reader's open does not, and sees every row the writer had flushed.
  void open() {
    try {
      file.openFile(path, H5F_ACC_RDONLY);
      return;
    } catch (const H5::Exception&) {
    }
    // A SWMR reader retries a metadata read whose checksum fails, sleeping longer each time, because a live
    // writer may be half-way through that block; HDF5's default of 100 tries makes a damaged file (a dead
    // writer) take hours. One try: a bad checksum here is damage, and it is an error at once.
    H5::FileAccPropList access;
    H5Pset_metadata_read_attempts(access.getId(), 1);
    file.openFile(path, H5F_ACC_RDONLY | H5F_ACC_SWMR_READ, access);
    writer_open = true;
    row_limit = shortest_dataset_rows();
  }

  /// The datasets of a killed run log may differ by the rows of the chunk being written when it died; reading
  /// each one to the shortest keeps the samples aligned.
  hsize_t shortest_dataset_rows() const {
    hsize_t rows = std::numeric_limits<hsize_t>::max();
    auto visit = [](hid_t obj, const char* name, const H5O_info_t* info, void* data) -> herr_t {
      if (info->type != H5O_TYPE_DATASET) return 0;
      const hid_t ds = H5Dopen2(obj, name, H5P_DEFAULT);
      if (ds < 0) return 0;
      const hid_t space = H5Dget_space(ds);
      hsize_t dims[H5S_MAX_RANK] = {0};
      if (space >= 0 && H5Sget_simple_extent_ndims(space) >= 1 && H5Sget_simple_extent_dims(space, dims, nullptr) >= 0)
        *static_cast<hsize_t*>(data) = std::min(*static_cast<hsize_t*>(data), dims[0]);
      if (space >= 0) H5Sclose(space);
      H5Dclose(ds);
      return 0;
    };
    H5Ovisit2(file.getId(), H5_INDEX_NAME, H5_ITER_NATIVE, visit, &rows, H5O_INFO_BASIC);
    return rows == std::numeric_limits<hsize_t>::max() ? 0 : rows;
  }

  [[noreturn]] void missing(const std::string& what, const std::string& name) const {
    throw InputError("file", "no " + what + " '" + name + "' in '" + path + "'");
  }

  /// Runs an HDF5 read: a failure inside HDF5 (a damaged file, a wrong type) is an InputError naming the file and
  /// the object, never an H5::Exception escaping to the caller (it is not a std::exception).
  template <class F>
  auto guarded(const std::string& what, F&& f) const -> decltype(f()) {
    try {
      return f();
    } catch (const H5::Exception& e) {
      throw InputError("file", "'" + path + "': cannot read " + what + " (HDF5: " + e.getDetailMsg() +
                                   "); the file is damaged or not a run log");
    }
  }
};

H5Reader::H5Reader(const std::string& path) {
  H5::Exception::dontPrint();
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const H5::Exception&) {
    throw InputError("file", "cannot open '" + path + "' as an HDF5 run log (missing, unreadable or not HDF5)");
  }
}

H5Reader::~H5Reader() = default;

const std::string& H5Reader::path() const { return impl_->path; }

bool H5Reader::writer_was_open() const { return impl_->writer_open; }

bool H5Reader::has(const std::string& name) const {
  return impl_->guarded("'" + name + "'", [&] { return has_unguarded(name); });
}

bool H5Reader::has_unguarded(const std::string& name) const {
  // Walk the path one link at a time: H5Lexists on "a/b" fails when "a" itself is absent.
  hid_t loc = impl_->file.getId();
  std::size_t start = 0;
  while (true) {
    const std::size_t slash = name.find('/', start);
    const std::string prefix = name.substr(0, slash);
    if (H5Lexists(loc, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (slash == std::string::npos) break;
    start = slash + 1;
  }
  return H5Oexists_by_name(loc, name.c_str(), H5P_DEFAULT) > 0 &&
         impl_->file.childObjType(name) == H5O_TYPE_DATASET;
}

H5Table H5Reader::read(const std::string& name) const {
  if (!has(name)) impl_->missing("dataset", name);
  return impl_->guarded("dataset '" + name + "'", [&] { return read_unguarded(name); });
}

H5Table H5Reader::read_unguarded(const std::string& name) const {
  H5::DataSet ds = impl_->file.openDataSet(name);
  H5::DataSpace space = ds.getSpace();
  const int rank = space.getSimpleExtentNdims();
  if (rank < 1 || rank > 2)
    throw InputError("file", "dataset '" + name + "' in '" + impl_->path + "' is not 1-D or 2-D");
  hsize_t dims[2] = {0, 1};
  space.getSimpleExtentDims(dims);
  H5Table t;
  t.columns = rank == 2 ? dims[1] : 1;
  t.rows = impl_->writer_open ? std::min(dims[0], impl_->row_limit) : dims[0];
  t.values.resize(t.rows * t.columns);
  if (t.values.empty()) return t;
  if (t.rows < dims[0]) {  // the leading rows only
    const hsize_t start[2] = {0, 0}, count[2] = {t.rows, t.columns};
    space.selectHyperslab(H5S_SELECT_SET, count, start);
    H5::DataSpace mem(rank, count);
    ds.read(t.values.data(), H5::PredType::NATIVE_DOUBLE, mem, space);
  } else {
    ds.read(t.values.data(), H5::PredType::NATIVE_DOUBLE);  // HDF5 converts integers
  }
  return t;
}

std::vector<double> H5Reader::read_vector(const std::string& name) const {
  H5Table t = read(name);
  if (t.columns != 1)
    throw InputError("file", "dataset '" + name + "' in '" + impl_->path + "' has " + std::to_string(t.columns) +
                                 " columns, expected one");
  return std::move(t.values);
}

std::vector<double> H5Reader::read_column(const std::string& name, std::size_t column) const {
  const H5Table t = read(name);
  if (column >= t.columns)
    throw InputError("file", "dataset '" + name + "' in '" + impl_->path + "' has no column " +
                                 std::to_string(column) + " (it has " + std::to_string(t.columns) + ")");
  std::vector<double> out(t.rows);
  for (std::size_t r = 0; r < t.rows; ++r) out[r] = t.at(r, column);
  return out;
}

bool H5Reader::has_attribute(const std::string& name) const {
  return impl_->guarded("attribute '" + name + "'", [&] { return impl_->file.openGroup("/").attrExists(name); });
}

std::string H5Reader::attribute_string(const std::string& name) const {
  if (!has_attribute(name)) impl_->missing("attribute", name);
  return impl_->guarded("attribute '" + name + "'", [&] {
    H5::Attribute a = impl_->file.openGroup("/").openAttribute(name);
    std::string value;
    a.read(a.getStrType(), value);
    return value;
  });
}

double H5Reader::attribute_number(const std::string& name) const {
  if (!has_attribute(name)) impl_->missing("attribute", name);
  return impl_->guarded("attribute '" + name + "'", [&] {
    H5::Attribute a = impl_->file.openGroup("/").openAttribute(name);
    double v = 0;
    a.read(H5::PredType::NATIVE_DOUBLE, &v);
    return v;
  });
}

}  // namespace stc::hal
