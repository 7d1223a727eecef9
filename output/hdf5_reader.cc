#include "output/hdf5_reader.h"

#include <hdf5.h>
#include <stdexcept>

namespace beltsim::output {
namespace {

// HDF5 prints its error stack on every failed call; a missing file or dataset
// is reported by our exception instead.
class QuietHdf5Errors
{
public:
  QuietHdf5Errors()
  {
    H5Eget_auto2(H5E_DEFAULT, &function_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  ~QuietHdf5Errors() { H5Eset_auto2(H5E_DEFAULT, function_, data_); }

private:
  H5E_auto2_t function_ = nullptr;
  void* data_ = nullptr;
};

// Fixed-length (Hdf5File) or variable-length (h5py's default) string attribute.
std::string string_attribute(hid_t object, const char* name)
{
  if (H5Aexists(object, name) <= 0)
    return "";
  const hid_t attribute = H5Aopen(object, name, H5P_DEFAULT);
  const hid_t type = H5Aget_type(attribute);
  std::string value;
  if (H5Tget_class(type) == H5T_STRING) {
    if (H5Tis_variable_str(type) > 0) {
      char* text = nullptr;
      const hid_t memory = H5Tget_native_type(type, H5T_DIR_ASCEND);
      if (H5Aread(attribute, memory, &text) >= 0 && text) {
        value = text;
        H5free_memory(text);
      }
      H5Tclose(memory);
    } else {
      std::string buffer(H5Tget_size(type), '\0');
      if (H5Aread(attribute, type, buffer.data()) >= 0)
        value = buffer.substr(0, buffer.find('\0'));
    }
  }
  H5Tclose(type);
  H5Aclose(attribute);
  return value;
}

} // namespace

Hdf5Reader::Hdf5Reader(const std::filesystem::path& file) : file_name_(file)
{
  const QuietHdf5Errors quiet;
  if (!std::filesystem::is_regular_file(file) || H5Fis_hdf5(file.c_str()) <= 0)
    throw std::runtime_error("no HDF5 file " + file.string());
  file_ = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file_ < 0)
    throw std::runtime_error("cannot open HDF5 file " + file.string());
}

Hdf5Reader::~Hdf5Reader()
{
  if (file_ >= 0)
    H5Fclose(file_);
}

bool Hdf5Reader::contains(const std::string& path) const
{
  const QuietHdf5Errors quiet;
  // Every group on the way must exist before H5Lexists may be asked about the next.
  for (std::size_t slash = path.find('/', 1);; slash = path.find('/', slash + 1)) {
    const std::string part = path.substr(0, slash);
    if (H5Lexists(file_, part.c_str(), H5P_DEFAULT) <= 0)
      return false;
    if (slash == std::string::npos)
      return true;
  }
}

Hdf5Reader::Dataset Hdf5Reader::read(const std::string& path) const
{
  const QuietHdf5Errors quiet;
  const std::string where = file_name_.string() + ":" + path;
  if (!contains(path))
    throw std::runtime_error("no dataset " + where);
  const hid_t dataset = H5Dopen2(file_, path.c_str(), H5P_DEFAULT);
  if (dataset < 0)
    throw std::runtime_error("no dataset " + where);
  const hid_t type = H5Dget_type(dataset);
  const H5T_class_t type_class = H5Tget_class(type);
  H5Tclose(type);
  Dataset out;
  if (type_class == H5T_FLOAT || type_class == H5T_INTEGER) {
    const hid_t space = H5Dget_space(dataset);
    const int rank = H5Sget_simple_extent_ndims(space);
    std::vector<hsize_t> dims(rank > 0 ? rank : 0);
    H5Sget_simple_extent_dims(space, dims.data(), nullptr);
    H5Sclose(space);
    std::size_t n = 1;
    for (hsize_t d : dims) {
      out.shape.push_back(d);
      n *= d;
    }
    out.values.resize(n);
    if (H5Dread(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, out.values.data()) < 0) {
      H5Dclose(dataset);
      throw std::runtime_error("cannot read dataset " + where);
    }
    out.unit = string_attribute(dataset, "unit");
  }
  H5Dclose(dataset);
  if (type_class != H5T_FLOAT && type_class != H5T_INTEGER)
    throw std::runtime_error("dataset " + where + " is not numeric");
  return out;
}

} // namespace beltsim::output
