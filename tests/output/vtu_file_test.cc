#include "output/pvd_collection.h"
#include "output/vtu_file.h"
#include "vtu_reader.h"

#include <gtest/gtest.h>

namespace beltsim::output {

namespace {

std::string encode(const std::string& s)
{
  return base64({reinterpret_cast<const unsigned char*>(s.data()), s.size()});
}

std::filesystem::path fresh(const std::string& name)
{
  const auto dir = std::filesystem::temp_directory_path() / ("beltsim_" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

} // namespace

TEST(Base64, MatchesRfc4648TestVectors)
{
  EXPECT_EQ(encode(""), "");
  EXPECT_EQ(encode("f"), "Zg==");
  EXPECT_EQ(encode("fo"), "Zm8=");
  EXPECT_EQ(encode("foo"), "Zm9v");
  EXPECT_EQ(encode("foob"), "Zm9vYg==");
  EXPECT_EQ(encode("fooba"), "Zm9vYmE=");
  EXPECT_EQ(encode("foobar"), "Zm9vYmFy");
}

TEST(VtuFile, ArraysReadBackExactly)
{
  const auto file = fresh("vtu") / "tri.vtu";
  VtuGrid g;
  g.cell_type = VtkCell::triangle;
  g.points = {0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0.1};
  g.connectivity = {0, 1, 2, 1, 3, 2};
  g.point_data = {{"velocity [m/s]", 3, {1, 2, 3, 4, 5, 6, 7, 8, 9, 1e-300, -0.1, 1.0 / 3.0}}};
  g.cell_data = {{"pressure [Pa]", 1, {101325.0, -2.5}}};
  write_vtu(file, g);

  const std::string vtu = test::read_text(file);
  EXPECT_NE(vtu.find("NumberOfPoints=\"4\" NumberOfCells=\"2\""), std::string::npos);
  EXPECT_EQ(test::data_array<double>(vtu, "position [m]"), g.points);
  EXPECT_EQ(test::data_array<double>(vtu, "velocity [m/s]"), g.point_data[0].values);
  EXPECT_EQ(test::data_array<double>(vtu, "pressure [Pa]"), g.cell_data[0].values);
  EXPECT_EQ(test::data_array<std::int64_t>(vtu, "connectivity"), g.connectivity);
  EXPECT_EQ(test::data_array<std::int64_t>(vtu, "offsets"), (std::vector<std::int64_t>{3, 6}));
  EXPECT_EQ(test::data_array<std::uint8_t>(vtu, "types"), (std::vector<std::uint8_t>{5, 5}));
}

TEST(VtuFile, RefusesInconsistentArraysAndWritesNothing)
{
  const auto dir = fresh("vtu_bad");
  VtuGrid g;
  g.points = {0, 0, 0, 1, 0, 0};
  g.connectivity = {0, 1};
  g.point_data = {{"radius [m]", 1, {0.1}}}; // two points, one value
  EXPECT_THROW(write_vtu(dir / "bad.vtu", g), std::invalid_argument);
  g.point_data.clear();
  g.connectivity = {0, 2}; // no point 2
  EXPECT_THROW(write_vtu(dir / "bad.vtu", g), std::invalid_argument);
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(PvdCollection, ListsEveryAddedFileInOrder)
{
  const auto dir = fresh("pvd");
  PvdCollection pvd(dir / "run.pvd");
  pvd.add(0.0, "a_0.vtu");
  pvd.add(0.125, "a_1.vtu");
  const std::string text = test::read_text(dir / "run.pvd");
  const auto first = text.find("timestep=\"0\" part=\"0\" file=\"a_0.vtu\"");
  const auto second = text.find("timestep=\"0.125\" part=\"0\" file=\"a_1.vtu\"");
  ASSERT_NE(first, std::string::npos);
  ASSERT_NE(second, std::string::npos);
  EXPECT_LT(first, second);
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir), {}), 1); // no temporaries
}

TEST(PvtuFile, DeclaresThePiecesArraysAndListsThePieces)
{
  // VTK's PUnstructuredGrid: the arrays by name, type and components, no values, then the
  // pieces in rank order.
  const auto file = fresh("pvtu") / "p.pvtu";
  VtuGrid layout;
  layout.point_data = {{"radius [m]", 1, {}}, {"velocity [m/s]", 3, {}}};
  write_pvtu(file, layout, {"p_0.vtu", "p_1.vtu"});
  const std::string text = test::read_text(file);
  EXPECT_NE(text.find("<VTKFile type=\"PUnstructuredGrid\""), std::string::npos) << text;
  EXPECT_NE(text.find("<PDataArray type=\"Float64\" Name=\"velocity [m/s]\" "
                      "NumberOfComponents=\"3\"/>"),
            std::string::npos)
      << text;
  EXPECT_NE(text.find("<PPoints>\n      <PDataArray type=\"Float64\" Name=\"position [m]\" "
                      "NumberOfComponents=\"3\"/>"),
            std::string::npos)
      << text;
  const auto first = text.find("<Piece Source=\"p_0.vtu\"/>"),
             second = text.find("<Piece Source=\"p_1.vtu\"/>");
  ASSERT_NE(second, std::string::npos) << text;
  EXPECT_LT(first, second);
}

} // namespace beltsim::output
