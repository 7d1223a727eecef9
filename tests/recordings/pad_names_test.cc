#include "recordings/pad_names.h"

#include <gtest/gtest.h>
#include <stdexcept>

namespace beltsim::recordings {
namespace {

TEST(PadNames, CanonicalFormsOfRigPads)
{
  EXPECT_EQ(canonical_pad_name("left bottom"), "left bottom");
  EXPECT_EQ(canonical_pad_name("left_bottom"), "left bottom");
  EXPECT_EQ(canonical_pad_name("Right Top"), "right top");
  EXPECT_EQ(canonical_pad_name("bottom"), "bottom");
  EXPECT_FALSE(canonical_pad_name("middle"));
  EXPECT_FALSE(canonical_pad_name("left"));
  EXPECT_FALSE(canonical_pad_name(""));
}

TEST(PadNames, RequireNamesTheValidPads)
{
  EXPECT_EQ(require_pad_name("top"), "top");
  try {
    require_pad_name("centre");
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "unknown pad 'centre' (expected 'left bottom', 'left top', "
                           "'right bottom', 'right top', 'bottom', 'top')");
  }
}

TEST(PadNames, BottomAndTopStandForBothSides)
{
  EXPECT_EQ(pad_sides("bottom"), (std::vector<std::string>{"left bottom", "right bottom"}));
  EXPECT_EQ(pad_sides("top"), (std::vector<std::string>{"left top", "right top"}));
  EXPECT_EQ(pad_sides("right top"), (std::vector<std::string>{"right top"}));
  EXPECT_EQ(pad_file_key("left bottom"), "left_bottom");
}

} // namespace
} // namespace beltsim::recordings
