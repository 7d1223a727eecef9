#include "app/case_parameters.h"

#include "app/input_error.h"

#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <sstream>
#include <vector>

namespace beltsim::app {
namespace {

std::string trim(const std::string& s)
{
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos)
    return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// deal.II's messages span several indented lines; one line reads better.
std::string one_line(const dealii::ExceptionBase& error)
{
  std::ostringstream info;
  error.print_info(info);
  std::istringstream words(info.str());
  std::string word, line;
  while (words >> word)
    line += (line.empty() ? "" : " ") + word;
  return line;
}

std::string join(const std::vector<std::string>& parts, const std::string& key)
{
  std::string path;
  for (const auto& part : parts)
    path += part + "/";
  return path + key;
}

// Parameters that were renamed or removed, with what replaces them: an old case file or --set
// then fails with the new name instead of a bare "unknown parameter".
const std::map<std::string, std::string> renamed_parameters = {
    {"belt/centre width", "was renamed 'trough/centre width'"},
    {"belt/wing width", "was renamed 'trough/wing length'"},
    {"belt/trough angle", "was renamed 'trough/wing angle'"},
    {"rig/base width", "was renamed 'trough/centre width'"},
    {"rig/side length", "was renamed 'trough/wing length'"},
    {"material/surcharge angle", "was renamed 'trough/surcharge angle'"},
    {"trough/half width",
     "was removed: the wedge's half width is half the belt width, 'trough/centre width' / 2 + "
     "'trough/wing length'"},
};

// Flattens the JSON listing of the declarations into "a/b/key" entries.
template <typename Visit>
void for_each_entry(const nlohmann::json& tree, const std::string& prefix, Visit&& visit)
{
  for (const auto& [key, value] : tree.items()) {
    if (value.contains("default_value"))
      visit(prefix + key, value);
    else
      for_each_entry(value, prefix + key + "/", visit);
  }
}

} // namespace

void declare_quantity(dealii::ParameterHandler& prm, const std::string& name,
                      const std::string& default_value,
                      const dealii::Patterns::PatternBase& pattern, const std::string& unit,
                      const std::string& documentation)
{
  prm.declare_entry(name, default_value, pattern, "[" + unit + "] " + documentation);
}

double get_angle(const dealii::ParameterHandler& prm, const std::string& name)
{
  return prm.get_double(name) * std::numbers::pi / 180.0;
}

CaseParameters::CaseParameters(const Command& command)
{
  command.declare_parameters(prm_);
  std::ostringstream listing;
  prm_.print_parameters(listing, dealii::ParameterHandler::JSON);
  for_each_entry(nlohmann::json::parse(listing.str()), "",
                 [this](const std::string& path, const nlohmann::json& entry) {
                   entries_[path] = {entry["default_value"].get<std::string>(),
                                     entry["documentation"].get<std::string>(),
                                     entry["pattern_description"].get<std::string>()};
                 });
}

void CaseParameters::read_file(const std::filesystem::path& file)
{
  // First pass: check every `set` line against the declarations ourselves, so
  // the message carries the full "section/key" path; resolve `include` lines
  // relative to the including file (deal.II resolves them from the cwd).
  std::ifstream in(file);
  if (!in)
    throw InputError("cannot open case file " + file.string());
  std::ostringstream resolved;
  std::vector<std::string> sections;
  std::string raw;
  for (int line_number = 1; std::getline(in, raw); ++line_number) {
    const std::string where = file.string() + ":" + std::to_string(line_number);
    const std::string line = trim(raw.substr(0, raw.find('#')));
    if (line.rfind("include ", 0) == 0 || line.rfind("INCLUDE ", 0) == 0) {
      auto included = std::filesystem::path(trim(line.substr(8)));
      if (included.is_relative())
        included = file.parent_path() / included;
      if (!sections.empty())
        throw InputError(where + ": include is only allowed at the top level");
      read_file(included);
      resolved << '\n'; // keep line numbers
      continue;
    }
    resolved << raw << '\n';
    if (line.rfind("subsection ", 0) == 0) {
      sections.push_back(trim(line.substr(11)));
    } else if (line == "end") {
      if (sections.empty())
        throw InputError(where + ": 'end' without a matching 'subsection'");
      sections.pop_back();
    } else if (line.rfind("set ", 0) == 0) {
      const auto equals = line.find('=');
      if (equals == std::string::npos)
        throw InputError(where + ": expected 'set name = value'");
      const std::string path = join(sections, trim(line.substr(4, equals - 4)));
      const std::string value = trim(line.substr(equals + 1));
      validate(where, path, value);
    }
  }
  if (!sections.empty())
    throw InputError(file.string() + ": subsection '" + sections.back() + "' has no 'end'");

  try {
    std::istringstream text(resolved.str());
    prm_.parse_input(text, file.string(), "", true);
  } catch (const dealii::ExceptionBase& error) {
    throw InputError(one_line(error));
  }
}

void CaseParameters::validate(const std::string& where, const std::string& path,
                              const std::string& value) const
{
  const auto entry = entries_.find(path);
  if (entry == entries_.end()) {
    if (const auto old = renamed_parameters.find(path); old != renamed_parameters.end())
      throw InputError(where + ": parameter '" + path + "' " + old->second);
    throw InputError(where + ": unknown parameter '" + path +
                     "' (beltsim <command> --help lists them)");
  }
  const auto& info = entry->second;
  if (!dealii::Patterns::pattern_factory(info.pattern)->match(value)) {
    const std::string unit = info.documentation.substr(0, info.documentation.find(']') + 1);
    throw InputError(where + ": parameter '" + path + "' " + unit + " has value '" + value +
                     "', allowed " + info.pattern);
  }
}

void CaseParameters::apply_override(const std::string& assignment)
{
  const std::string where = "--set \"" + assignment + "\"";
  const auto equals = assignment.find('=');
  if (equals == std::string::npos)
    throw InputError(where + ": expected \"section/key=value\"");
  const std::string path = trim(assignment.substr(0, equals));
  const std::string value = trim(assignment.substr(equals + 1));
  validate(where, path, value);

  std::vector<std::string> sections;
  std::string key = path;
  for (auto slash = key.find('/'); slash != std::string::npos; slash = key.find('/')) {
    sections.push_back(key.substr(0, slash));
    key = key.substr(slash + 1);
  }
  for (const auto& section : sections)
    prm_.enter_subsection(section);
  prm_.set(key, value);
  for (std::size_t i = 0; i < sections.size(); ++i)
    prm_.leave_subsection();
}

std::string CaseParameters::as_prm() const
{
  std::ostringstream out;
  prm_.print_parameters(out, dealii::ParameterHandler::PRM);
  return out.str();
}

std::string CaseParameters::help() const
{
  std::ostringstream out;
  for (const auto& [path, info] : entries_)
    out << "  " << path << " = " << info.default_value << "\n      " << info.documentation
        << "\n      allowed: " << info.pattern << "\n";
  return out.str();
}

} // namespace beltsim::app
