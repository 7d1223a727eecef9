#pragma once
// Reads numeric datasets and their "unit" attributes (the convention of
// Hdf5File) from an HDF5 file: input tables such as a belt pressure field.

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace beltsim::output {

class Hdf5Reader
{
public:
  struct Dataset
  {
    std::vector<double> values;     // row-major, converted to double
    std::vector<std::size_t> shape; // extent of each dimension
    std::string unit;               // the "unit" attribute, empty if it has none
  };

  /// Throws std::runtime_error if the file is missing or not HDF5.
  explicit Hdf5Reader(const std::filesystem::path& file);
  ~Hdf5Reader();
  Hdf5Reader(const Hdf5Reader&) = delete;
  Hdf5Reader& operator=(const Hdf5Reader&) = delete;

  /// Whether a dataset or group exists at `path` ("/a/b/name").
  bool contains(const std::string& path) const;
  /// Throws std::runtime_error if there is no numeric dataset at `path`.
  Dataset read(const std::string& path) const;

private:
  std::filesystem::path file_name_;
  long long file_ = -1; // hid_t, kept out of this header
};

} // namespace beltsim::output
