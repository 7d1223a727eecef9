#pragma once
// A write-only HDF5 file for time series, profiles and fields.  Datasets carry
// their unit as a "unit" attribute.  The file is written under a temporary
// name and only renamed into place by commit(), so a run that stops early
// never leaves a half-written HDF5 file behind.

#include <cstddef>
#include <filesystem>
#include <span>
#include <string>

namespace beltsim::output {

class Hdf5File
{
public:
  explicit Hdf5File(std::filesystem::path target);
  ~Hdf5File(); ///< Discards the temporary file unless commit() was called.
  Hdf5File(const Hdf5File&) = delete;
  Hdf5File& operator=(const Hdf5File&) = delete;

  /// 1-D dataset at `path` ("a/b/name"; groups are created as needed).
  void write(const std::string& path, std::span<const double> values, const std::string& unit);

  /// Row-major 2-D dataset of rows × columns.
  void write(const std::string& path, std::span<const double> values, std::size_t rows,
             std::size_t columns, const std::string& unit);

  /// String attribute on the dataset or group at `path` ("/" for the file).
  void set_attribute(const std::string& path, const std::string& name, const std::string& value);

  /// Closes the file and renames it onto its target.
  void commit();

private:
  void ensure_groups(const std::string& path);

  std::filesystem::path target_;
  std::filesystem::path temporary_;
  long long file_ = -1; // hid_t, kept out of this header
};

} // namespace beltsim::output
