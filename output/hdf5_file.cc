#include "output/hdf5_file.h"

#include "output/atomic_file.h"

#include <hdf5.h>
#include <stdexcept>
#include <vector>

namespace beltsim::output {
namespace {

void check(herr_t status, const std::string& what)
{
  if (status < 0)
    throw std::runtime_error("HDF5: " + what);
}

void write_string_attribute(hid_t object, const std::string& name, const std::string& value)
{
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, value.size() + 1);
  const hid_t space = H5Screate(H5S_SCALAR);
  if (H5Aexists(object, name.c_str()) > 0)
    H5Adelete(object, name.c_str());
  const hid_t attribute = H5Acreate2(object, name.c_str(), type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = H5Awrite(attribute, type, value.c_str());
  H5Aclose(attribute);
  H5Sclose(space);
  H5Tclose(type);
  check(status, "cannot write attribute " + name);
}

} // namespace

Hdf5File::Hdf5File(std::filesystem::path target)
    : target_(std::move(target)), temporary_(temporary_path_for(target_))
{
  file_ = H5Fcreate(temporary_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file_ < 0)
    throw std::runtime_error("HDF5: cannot create " + temporary_.string());
}

Hdf5File::~Hdf5File()
{
  if (file_ >= 0) {
    H5Fclose(file_);
    std::error_code ignored;
    std::filesystem::remove(temporary_, ignored);
  }
}

void Hdf5File::ensure_groups(const std::string& path)
{
  for (std::size_t slash = path.find('/', 1); slash != std::string::npos;
       slash = path.find('/', slash + 1)) {
    const std::string group = path.substr(0, slash);
    if (H5Lexists(file_, group.c_str(), H5P_DEFAULT) <= 0) {
      const hid_t id = H5Gcreate2(file_, group.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
      if (id < 0)
        throw std::runtime_error("HDF5: cannot create group " + group);
      H5Gclose(id);
    }
  }
}

void Hdf5File::write(const std::string& path, std::span<const double> values,
                     const std::string& unit)
{
  write(path, values, values.size(), 1, unit);
}

void Hdf5File::write(const std::string& path, std::span<const double> values, std::size_t rows,
                     std::size_t columns, const std::string& unit)
{
  if (rows * columns != values.size())
    throw std::invalid_argument("HDF5: " + path + " has " + std::to_string(values.size()) +
                                " values, not rows × columns");
  ensure_groups(path);
  const hsize_t dims[2] = {rows, columns};
  const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  const hid_t dataset = H5Dcreate2(file_, path.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT,
                                   H5P_DEFAULT, H5P_DEFAULT);
  if (dataset < 0) {
    H5Sclose(space);
    throw std::runtime_error("HDF5: cannot create dataset " + path);
  }
  const herr_t status =
      H5Dwrite(dataset, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  write_string_attribute(dataset, "unit", unit);
  H5Dclose(dataset);
  H5Sclose(space);
  check(status, "cannot write dataset " + path);
}

void Hdf5File::set_attribute(const std::string& path, const std::string& name,
                             const std::string& value)
{
  const hid_t object = H5Oopen(file_, path.c_str(), H5P_DEFAULT);
  if (object < 0)
    throw std::runtime_error("HDF5: no object " + path);
  write_string_attribute(object, name, value);
  H5Oclose(object);
}

void Hdf5File::commit()
{
  check(H5Fclose(file_), "cannot close " + temporary_.string());
  file_ = -1;
  commit_temporary(temporary_, target_);
}

} // namespace beltsim::output
