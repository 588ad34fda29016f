// H5Writer over the HDF5 C++ API (hal/h5_writer.hpp): the groups along a dataset's path created as needed, every
// dataset made with object time tracking off, so that the same run writes the same bytes, and every HDF5 failure (an
// H5::Exception, which is not a std::exception) turned into a std::runtime_error naming the file and the object.
#include "hal/h5_writer.hpp"

#include "hal/h5_failure.hpp"

#include <H5Cpp.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace stc::hal {

struct H5Writer::Impl {
  std::string path;
  H5::H5File file;
  explicit Impl(const std::string& p) : path(p), file(p, H5F_ACC_TRUNC) {}

  template <class F>
  void guarded(const std::string& what, F&& f) {
    try {
      f();
    } catch (const H5::Exception& e) {
      note_hdf5_write_failure();
      throw std::runtime_error("cannot write " + what + " to '" + path + "' (HDF5: " + e.getDetailMsg() +
                               "; is the disk full?)");
    }
  }

  H5::Group group_for(const std::string& name, std::string& leaf) {
    H5::Group g = file.openGroup("/");
    std::size_t start = 0;
    for (std::size_t slash = name.find('/'); slash != std::string::npos; slash = name.find('/', start)) {
      const std::string part = name.substr(start, slash - start);
      g = g.nameExists(part) ? g.openGroup(part) : g.createGroup(part);
      start = slash + 1;
    }
    leaf = name.substr(start);
    return g;
  }

  template <class T>
  void write(const std::string& name, const std::vector<T>& data, std::size_t columns, const H5::PredType& type) {
    std::string leaf;
    H5::Group g = group_for(name, leaf);
    hsize_t dims[2] = {columns ? data.size() / columns : data.size(), columns};
    H5::DataSpace space(columns ? 2 : 1, dims);
    H5::DSetCreatPropList props;
    H5Pset_obj_track_times(props.getId(), false);  // no timestamps: the same run, the same bytes
    H5::DataSet ds = g.createDataSet(leaf, type, space, props);
    if (!data.empty()) ds.write(data.data(), type);
  }
};

H5Writer::H5Writer(const std::string& path) {
  H5::Exception::dontPrint();
  try {
    impl_ = std::make_unique<Impl>(path);
  } catch (const H5::Exception& e) {
    const int err = errno;
    throw std::runtime_error("cannot create the HDF5 file '" + path + "': " + e.getDetailMsg() +
                             (err ? std::string(" (") + std::strerror(err) + ")" : ""));
  }
}

H5Writer::~H5Writer() = default;

void H5Writer::write(const std::string& name, const std::vector<double>& data, std::size_t columns) {
  impl_->guarded("dataset '" + name + "'", [&] { impl_->write(name, data, columns, H5::PredType::NATIVE_DOUBLE); });
}
void H5Writer::write(const std::string& name, const std::vector<std::int32_t>& data, std::size_t columns) {
  impl_->guarded("dataset '" + name + "'", [&] { impl_->write(name, data, columns, H5::PredType::NATIVE_INT32); });
}

void H5Writer::attribute(const std::string& name, const std::string& value) {
  impl_->guarded("attribute '" + name + "'", [&] {
    H5::Group root = impl_->file.openGroup("/");
    H5::StrType type(H5::PredType::C_S1, value.empty() ? 1 : value.size());
    H5::Attribute a = root.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
    a.write(type, value.empty() ? std::string(" ") : value);
  });
}

void H5Writer::attribute(const std::string& name, double value) {
  impl_->guarded("attribute '" + name + "'", [&] {
    H5::Group root = impl_->file.openGroup("/");
    H5::Attribute a = root.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR));
    a.write(H5::PredType::NATIVE_DOUBLE, &value);
  });
}

void H5Writer::close() {
  impl_->guarded("the file's last blocks", [&] { impl_->file.close(); });
}

}  // namespace stc::hal
