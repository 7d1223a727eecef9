#include "recordings/csv_recording_reader.h"
#include "recordings/recording_error.h"

#include <cmath>
#include <gtest/gtest.h>
#include <limits>
#include <sstream>

namespace beltsim::recordings {
namespace {

std::string error_of(const std::string& text)
{
  try {
    parse_csv_recording(text, "pads.csv");
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "no error";
}

// pads.csv exactly as app/rig_command.cc writes it: all six pads, max_digits10.
TEST(CsvRecordingReader, ReadsBeltsimPadsCsvBackExactly)
{
  const std::vector<std::string> keys = {"left_bottom", "left_top", "right_bottom",
                                         "right_top",   "bottom",   "top"};
  std::ostringstream csv;
  csv.precision(std::numeric_limits<double>::max_digits10);
  csv << "time_s";
  for (const std::string& k : keys)
    csv << "," << k << "_Pa";
  csv << "\n";
  std::vector<double> time;
  std::vector<std::vector<double>> pressure(keys.size());
  for (int i = 0; i < 50; ++i) {
    time.push_back(1e-3 * (i + 1));
    csv << time.back();
    for (std::size_t p = 0; p < keys.size(); ++p) {
      pressure[p].push_back(1000.0 / 3.0 * (p + 1) + 97.1 * std::sin(0.7 * i));
      csv << "," << pressure[p].back();
    }
    csv << "\n";
  }
  const std::vector<PadRecording> pads = parse_csv_recording(csv.str(), "pads.csv");
  ASSERT_EQ(pads.size(), keys.size());
  EXPECT_EQ(pads[0].pad, "left bottom");
  EXPECT_EQ(pads[5].pad, "top");
  for (std::size_t p = 0; p < pads.size(); ++p) {
    EXPECT_EQ(pads[p].source, "pads.csv");
    EXPECT_EQ(pads[p].time, time);
    EXPECT_EQ(pads[p].pressure, pressure[p]);
    EXPECT_FALSE(pads[p].sensor);
  }
}

TEST(CsvRecordingReader, SpreadsheetHeadersCrlfTrailingCommasAndBlankLines)
{
  const std::vector<PadRecording> pads =
      parse_csv_recording("Time [ms],left bottom [kPa],right top (psi),\r\n"
                          "\r\n"
                          "0,1.5,1,\r\n"
                          "10,2.5,2\r\n",
                          "rec.csv");
  ASSERT_EQ(pads.size(), 2u);
  EXPECT_EQ(pads[1].pad, "right top");
  EXPECT_EQ(pads[0].time, (std::vector<double>{0.0, 0.01}));
  EXPECT_EQ(pads[0].pressure, (std::vector<double>{1500.0, 2500.0}));
  EXPECT_DOUBLE_EQ(pads[1].pressure[1], 2.0 * 6894.757293168361);
}

TEST(CsvRecordingReader, MalformedFilesNameFileLineAndWhatWasExpected)
{
  // {input, the error it must give}
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"", "pads.csv: expected a header row 'time_s,<pad>_Pa,...', found the end "
           "of file"},
      {"time_s\n0\n",
       "pads.csv:1: expected a time column and at least one pad column in the header"},
      {"t_s,top_Pa\n", "pads.csv:1: expected 'time' as the first column, found 't_s'"},
      {"time_s,top\n",
       "pads.csv:1: expected a unit in the header of column 2 ('top'), as in 'time_s' or "
       "'left bottom [kPa]'"},
      {"time_s,top_N\n",
       "pads.csv:1: expected a known unit in column 2: unknown pressure unit 'N' (expected "
       "Pa, kPa, MPa, bar or psi)"},
      {"time_h,top_Pa\n",
       "pads.csv:1: expected a known unit in column 1: unknown time unit 'h' (expected s or "
       "ms)"},
      {"time_s,middle_Pa\n",
       "pads.csv:1: expected a rig pad name in column 2: unknown pad 'middle' (expected 'left "
       "bottom', 'left top', 'right bottom', 'right top', 'bottom', 'top')"},
      {"time_s,top_Pa,top [kPa]\n",
       "pads.csv:1: expected each pad once, found 'top' again in column 3"},
      {"time_s,top_Pa\n0,1\n\n0.1\n",
       "pads.csv:4: expected 2 comma-separated values as in the header, found 1"},
      {"time_s,top_Pa\n0,1\n0.1,abc\n", "pads.csv:3: expected a number in column 2, found 'abc'"},
      {"time_s,top_Pa\n0,1\n0,2\n",
       "pads.csv:3: expected a time above the previous row's, found 0"},
      {"time_s,top_Pa\n\n", "pads.csv:2: expected at least one row of samples"},
  };
  for (const auto& [text, error] : cases)
    EXPECT_EQ(error_of(text), error);
}

TEST(CsvRecordingReader, MissingFileIsARecordingError)
{
  EXPECT_THROW(read_csv_recording("/nonexistent/pads.csv"), RecordingError);
}

} // namespace
} // namespace beltsim::recordings
