#include "recordings/recording_error.h"
#include "recordings/tekscan_reader.h"

#include <algorithm>
#include <cmath>
#include <gtest/gtest.h>
#include <string>

namespace beltsim::recordings {
namespace {

const std::string data_dir = BELTSIM_SOURCE_DIR "/tests/recordings/data/";

// A 2 × 3 pad, two frames; line numbers in the comments.
const std::string small_text = "DATA_TYPE MOVIE\n"              // 1
                               "ROWS 2\n"                       // 2
                               "COLS 3\n"                       // 3
                               "ROW_SPACING 1.27 millimeters\n" // 4
                               "COL_SPACING 0.127 cm\n"         // 5
                               "SENSEL_AREA 1.6129 mm2\n"       // 6
                               "SECONDS_PER_FRAME 0.01\n"       // 7
                               "UNITS kPa\n"                    // 8
                               "ASCII_DATA @@\n"                // 9
                               "\n"                             // 10
                               "Frame 1\n"                      // 11
                               "1,2,3\n"                        // 12
                               "4,B,6\n"                        // 13
                               "\n"                             // 14
                               "Frame 2,\n"                     // 15
                               "1,1,1,\n"                       // 16
                               "1,1,1\n"                        // 17
                               "@@\n";                          // 18

std::string replace(std::string text, const std::string& from, const std::string& to)
{
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

std::string small_file(const std::string& units = "kPa")
{
  return replace(small_text, "UNITS kPa", "UNITS " + units);
}

std::string error_of(const std::string& text)
{
  try {
    parse_tekscan(text, "left.csv", "left bottom");
  } catch (const RecordingError& e) {
    return e.what();
  }
  return "no error";
}

TEST(TekscanReader, ReadsFramesAsMeansOverLiveSensels)
{
  const PadRecording r = parse_tekscan(small_file(), "left.csv", "left_bottom");
  EXPECT_EQ(r.pad, "left bottom");
  EXPECT_EQ(r.source, "left.csv");
  ASSERT_EQ(r.time.size(), 2u);
  EXPECT_DOUBLE_EQ(r.time[0], 0.0);
  EXPECT_DOUBLE_EQ(r.time[1], 0.01);
  EXPECT_DOUBLE_EQ(r.pressure[0], 3200.0); // (1 + 2 + 3 + 4 + 6) / 5 kPa: B is not a zero
  EXPECT_DOUBLE_EQ(r.pressure[1], 1000.0);
  ASSERT_TRUE(r.sensor);
  EXPECT_EQ(r.sensor->rows, 2u);
  EXPECT_EQ(r.sensor->cols, 3u);
  EXPECT_DOUBLE_EQ(*r.sensor->row_spacing, 1.27e-3);
  EXPECT_DOUBLE_EQ(*r.sensor->col_spacing, 1.27e-3);
  EXPECT_DOUBLE_EQ(*r.sensor->sensel_area, 1.6129e-6);
  EXPECT_EQ(r.sensor->blank_sensels, 1u);
  EXPECT_FALSE(r.sensor->noise_threshold);
  EXPECT_FALSE(r.sensor->saturation_pressure);
}

TEST(TekscanReader, CrlfKeyOrderAndCp1252GiveTheSameRecording)
{
  std::string crlf;
  for (const char c : small_file())
    crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  // Keys moved and opaque cp1252 text ("Messung_äü", an en dash, "mm²").
  std::string moved = replace(small_file(), "UNITS kPa\n", "");
  moved = replace(moved, "DATA_TYPE MOVIE\n",
                  "UNITS kPa\nFILENAME Messung_\xe4\xfc.fsx\nSENSOR_TYPE 5051 \x96 left\n");
  moved = replace(moved, "1.6129 mm2", "1.6129 mm\xb2");
  for (const std::string& text : {crlf, moved}) {
    const PadRecording r = parse_tekscan(text, "left.csv", "left bottom");
    EXPECT_EQ(r.pressure, parse_tekscan(small_file(), "left.csv", "left bottom").pressure);
    EXPECT_DOUBLE_EQ(*r.sensor->sensel_area, 1.6129e-6);
  }
}

TEST(TekscanReader, ConvertsPressureUnits)
{
  EXPECT_DOUBLE_EQ(parse_tekscan(small_file("MPa"), "f", "top").pressure[1], 1e6);
  EXPECT_DOUBLE_EQ(parse_tekscan(small_file("psi"), "f", "top").pressure[1], 6894.757293168361);
  EXPECT_DOUBLE_EQ(parse_tekscan(small_file("Pa"), "f", "top").pressure[1], 1.0);
}

TEST(TekscanReader, TimeFollowsFrameNumbersFromTheFirstFrame)
{
  // Numbering from START_FRAME 101, and frame 102 dropped: the gap stays in time.
  std::string text = replace(small_file(), "Frame 1\n", "Frame 101\n");
  text = replace(text, "Frame 2,\n", "Frame 103,\n");
  const PadRecording r = parse_tekscan(text, "f", "top");
  EXPECT_EQ(r.sensor->first_frame, 101);
  EXPECT_DOUBLE_EQ(r.time[1], 0.02);
}

TEST(TekscanReader, MalformedFilesNameFileLineAndWhatWasExpected)
{
  const std::string f = small_file();
  // {input, the error it must give}
  const std::vector<std::pair<std::string, std::string>> cases = {
      {replace(f, "4,B,6", "4,B"),
       "left.csv:13: expected 3 comma-separated values in row 2 of frame 1, found 2"},
      {replace(f, "1,2,3", "1,x,3"),
       "left.csv:12: expected a number or B in column 2 of row 1 of frame 1, found 'x'"},
      {replace(f, "ROWS 2\n", ""), "left.csv: expected the header key ROWS"},
      {replace(f, "COLS 3\n", ""), "left.csv: expected the header key COLS"},
      {replace(f, "UNITS kPa\n", ""), "left.csv: expected the header key UNITS"},
      {replace(f, "SECONDS_PER_FRAME 0.01\n", ""),
       "left.csv: expected the header key SECONDS_PER_FRAME"},
      {replace(f, "SECONDS_PER_FRAME 0.01", "SECONDS_PER_FRAME 0"),
       "left.csv:7: expected SECONDS_PER_FRAME > 0"},
      {replace(f, "ROWS 2", "ROWS two"),
       "left.csv:2: expected an integer in [1, 4096] after ROWS, found 'two'"},
      {replace(f, "UNITS kPa", "UNITS N/cm"),
       "left.csv:8: expected a pressure unit after UNITS: unknown pressure unit 'N/cm' "
       "(expected Pa, kPa, MPa, bar or psi)"},
      {replace(f, "0.127 cm", "0.127"),
       "left.csv:5: expected a value and a unit after COL_SPACING, found '0.127'"},
      {replace(f, "0.127 cm", "0.127 furlong"),
       "left.csv:5: expected a known unit after COL_SPACING: unknown length unit 'furlong' "
       "(expected m, cm, mm, millimeters or in)"},
      {replace(f, "ASCII_DATA @@\n", ""),
       "left.csv:17: expected an 'ASCII_DATA @@' line after the header, found the end of "
       "file"},
      {replace(f, "Frame 2,", "Frame 1,"),
       "left.csv:15: expected a frame number above 1, found 1 (frames must be in "
       "increasing order)"},
      {replace(f, "Frame 2,", "Frame two"),
       "left.csv:15: expected 'Frame N' with an integer N, found 'Frame two'"},
      {replace(f, "\nFrame 1\n", "\n"),
       "left.csv:11: expected 'Frame N' before sensel rows, found '1,2,3'"},
      {replace(f, "1,1,1\n@@", "1,1,1\n1,1,1\n@@"),
       "left.csv:18: expected 'Frame N' or '@@' after 2 rows of frame 2, found another row"},
      {replace(f, "4,B,6\n", ""),
       "left.csv:14: expected 2 rows in frame 1 (from line 11), found 1 and a new frame"},
      {replace(f, "1,2,3\n4,B,6", "B,B,B\nB,B,B"),
       "left.csv:11: expected at least one live sensel in frame 1, found only blank ones"},
      {f.substr(0, f.find("1,1,1,")),
       "left.csv:15: expected 2 rows in frame 2 (from line 15), found 0 and the end of file"},
      {f.substr(0, f.find("Frame 1")),
       "left.csv:10: expected at least one 'Frame N' block after ASCII_DATA"},
  };
  for (const auto& [text, error] : cases)
    EXPECT_EQ(error_of(text), error);
}

TEST(TekscanReader, BothSampleHeaderStylesParseToSi)
{
  for (const char* name : {"iscan-7.50-left_bottom.csv", "iscan-7.60-left_bottom.csv"}) {
    SCOPED_TRACE(name);
    const PadRecording r = read_tekscan(data_dir + name, "left bottom");
    ASSERT_EQ(r.time.size(), 25u);
    ASSERT_TRUE(r.sensor);
    EXPECT_EQ(r.sensor->rows, 44u);
    EXPECT_EQ(r.sensor->cols, 44u);
    // 0.127 cm and 1.27 mm, 0.016129 cm2 and 1.6129 mm2: equal up to the last bit.
    EXPECT_NEAR(*r.sensor->row_spacing, 1.27e-3, 1e-18);
    EXPECT_NEAR(*r.sensor->col_spacing, 1.27e-3, 1e-18);
    EXPECT_NEAR(*r.sensor->sensel_area, 1.6129e-6, 1e-21);
    EXPECT_DOUBLE_EQ(*r.sensor->noise_threshold, 2.0);
    EXPECT_DOUBLE_EQ(*r.sensor->saturation_pressure, 20e3);
    EXPECT_EQ(r.sensor->first_frame, 1);
    EXPECT_DOUBLE_EQ(r.time[24], 0.24);
  }
}

// Frame means computed independently (Python, the same summation order), so
// only rounding separates them: 1e-9 relative is far above it and far below
// the 0.08 kPa sensel resolution.
TEST(TekscanReader, SampleFrameMeansMatchAnIndependentComputation)
{
  const PadRecording old = read_tekscan(data_dir + "iscan-7.50-left_bottom.csv", "left bottom");
  const PadRecording now = read_tekscan(data_dir + "iscan-7.60-left_bottom.csv", "left bottom");
  EXPECT_EQ(old.sensor->blank_sensels, 0u);
  EXPECT_EQ(now.sensor->blank_sensels, 75u);
  const auto near = [](double a, double b) { EXPECT_NEAR(a, b, 1e-9 * b); };
  near(old.pressure[0], 2378.9566115702669);
  near(old.pressure[12], 726.37086776859201);
  near(old.pressure[24], 690.34297520660925);
  near(now.pressure[0], 2069.9229177444286);
  near(now.pressure[12], 818.20279358510857);
  near(now.pressure[24], 710.46508018622239);
}

// The samples' README: one file comes from a beltsim rig run, the other from
// the LIGGGHTS reference run.  They do not hold the same data, so their series
// are not expected to agree; this pins that finding (13 % apart in frame 1).
TEST(TekscanReader, SamplesHoldDifferentRuns)
{
  const PadRecording old = read_tekscan(data_dir + "iscan-7.50-left_bottom.csv", "left bottom");
  const PadRecording now = read_tekscan(data_dir + "iscan-7.60-left_bottom.csv", "left bottom");
  EXPECT_EQ(old.time, now.time);
  EXPECT_GT(std::abs(old.pressure[0] - now.pressure[0]), 0.1 * now.pressure[0]);
}

TEST(TekscanReader, MissingFileIsARecordingError)
{
  EXPECT_THROW(read_tekscan(data_dir + "no-such-file.csv", "top"), RecordingError);
}

} // namespace
} // namespace beltsim::recordings
