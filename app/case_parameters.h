#pragma once
// The parameters of one run: a deal.II ParameterHandler filled from the
// command's declarations, the case file and the --set overrides, with every
// failure turned into an InputError that names the source, the parameter, the
// value and the allowed range.

#include "app/command.h"

#include <deal.II/base/parameter_handler.h>
#include <filesystem>
#include <map>
#include <string>

namespace beltsim::app {

/// Declares an entry whose documentation starts with its unit, e.g. "[m]",
/// so that --help and the written .prm show the unit beside the value.
void declare_quantity(dealii::ParameterHandler& prm, const std::string& name,
                      const std::string& default_value,
                      const dealii::Patterns::PatternBase& pattern, const std::string& unit,
                      const std::string& documentation);

/// Reads an entry given in degrees and returns it in radians.
double get_angle(const dealii::ParameterHandler& prm, const std::string& name);

class CaseParameters
{
public:
  explicit CaseParameters(const Command& command);

  dealii::ParameterHandler& handler() { return prm_; }

  /// Reads a .prm file.  `include` lines are resolved relative to the file.
  void read_file(const std::filesystem::path& file);

  /// Applies one --set "section/sub/key=value" with the file's validation.
  void apply_override(const std::string& assignment);

  /// Whether `path` ("section/key") is a declared entry.
  bool declares(const std::string &path) const { return entries_.count(path) > 0; }

  /// The parameters as actually used, in .prm syntax with documentation.
  std::string as_prm() const;

  /// Help listing generated from the declarations: path, default, unit, range.
  std::string help() const;

private:
  /// Throws InputError unless `path` is declared and `value` matches it.
  void validate(const std::string& where, const std::string& path, const std::string& value) const;

  struct EntryInfo
  {
    std::string default_value;
    std::string documentation;
    std::string pattern;
  };

  dealii::ParameterHandler prm_;
  std::map<std::string, EntryInfo> entries_; // key: "section/sub/key"
};

} // namespace beltsim::app
