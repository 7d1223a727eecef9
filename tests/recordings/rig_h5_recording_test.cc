#include "output/hdf5_file.h"
#include "recordings/recording_error.h"
#include "recordings/rig_h5_recording.h"

#include <filesystem>
#include <fstream>
#include <gtest/gtest.h>

namespace beltsim::recordings {
namespace {

class RigH5Recording : public ::testing::Test
{
protected:
  void SetUp() override
  {
    dir_ = std::filesystem::temp_directory_path() /
           ("beltsim_rig_h5_" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string error_of(const std::filesystem::path& file)
  {
    try {
      read_rig_h5(file);
    } catch (const RecordingError& e) {
      return e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

// The pad datasets as app/rig_command.cc writes them (plus a phase trace that
// the reader must ignore).
TEST_F(RigH5Recording, ReadsBeltsimRigH5BackExactly)
{
  const std::vector<double> time = {0.001, 0.002, 0.003};
  const std::vector<double> left = {101.25, 99.5, 1.0 / 3.0}, top = {5.0, 6.0, 7.0};
  {
    output::Hdf5File h5(dir_ / "rig.h5");
    h5.write("/pads/left_bottom/time", time, "s");
    h5.write("/pads/left_bottom/pressure", left, "Pa");
    h5.write("/pads/left_bottom/phase", std::vector<double>{0.0, 0.5}, "cycle");
    h5.write("/pads/top/time", time, "s");
    h5.write("/pads/top/pressure", top, "Pa");
    h5.commit();
  }
  const std::vector<PadRecording> pads = read_rig_h5(dir_ / "rig.h5");
  ASSERT_EQ(pads.size(), 2u);
  EXPECT_EQ(pads[0].pad, "left bottom");
  EXPECT_EQ(pads[0].time, time);
  EXPECT_EQ(pads[0].pressure, left);
  EXPECT_EQ(pads[1].pad, "top");
  EXPECT_EQ(pads[1].pressure, top);
  EXPECT_EQ(pads[1].source, (dir_ / "rig.h5").string());
}

TEST_F(RigH5Recording, MissingOrInconsistentDatasetsAreNamed)
{
  const std::string f = (dir_ / "rig.h5").string();
  {
    output::Hdf5File h5(f);
    h5.write("/pads/top/time", std::vector<double>{0.0, 1.0}, "s");
    h5.write("/pads/top/pressure", std::vector<double>{1.0}, "kPa");
    h5.commit();
  }
  EXPECT_EQ(error_of(f),
            f + ": expected as many values in /pads/top/pressure as in /pads/top/time");
  {
    output::Hdf5File h5(f);
    h5.write("/pads/top/time", std::vector<double>{0.0, 1.0}, "s");
    h5.commit();
  }
  EXPECT_EQ(error_of(f), f + ": expected a numeric dataset /pads/top/pressure");
  {
    output::Hdf5File h5(f);
    h5.write("/pads/top/time", std::vector<double>{0.0, 1.0}, "hours");
    h5.commit();
  }
  EXPECT_EQ(error_of(f), f + ": expected a known 'unit' attribute on /pads/top/time: unknown time "
                             "unit 'hours' (expected s or ms)");
  {
    output::Hdf5File h5(f);
    h5.write("/profile/open", std::vector<double>{1.0}, "Pa");
    h5.commit();
  }
  EXPECT_EQ(error_of(f),
            f + ": expected at least one pad group /pads/<pad> (e.g. /pads/left_bottom)");
  std::ofstream(dir_ / "text.h5") << "not HDF5\n";
  EXPECT_EQ(error_of(dir_ / "text.h5"), (dir_ / "text.h5").string() + ": expected an HDF5 file");
}

} // namespace
} // namespace beltsim::recordings
