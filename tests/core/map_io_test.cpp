#include "src/core/map_io.hpp"

#include <gtest/gtest.h>

#include <string>

#include "src/core/input_error.hpp"
#include "src/core/map_generator.hpp"

namespace hw {
namespace {

/// The "FILE:LINE:COL" prefix of the InputError thrown by f, or "" if none is thrown.
template <class F>
std::string where(F f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.file() + ":" + std::to_string(e.line()) + ":" + std::to_string(e.col());
  }
  return "";
}

const char* kMovingAi =
    "type octile\n"
    "height 3\n"
    "width 5\n"
    "map\n"
    ".@..T\n"
    "..O..\n"
    "W...G\n";

}  // namespace

TEST(MapIo, MovingAiObstaclesAndFreeCells) {
  const MapData m = parse_movingai_map(kMovingAi, "a.map");
  ASSERT_EQ(m.width, 5);
  ASSERT_EQ(m.height, 3);
  // Row j is line j of the body; '@', 'T', 'O', 'W' block, '.', 'G' do not.
  const std::vector<std::uint8_t> want = {0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 0, 0};
  EXPECT_EQ(m.blocked, want);
  EXPECT_TRUE(m.endpoints.empty());
}

TEST(MapIo, MovingAiAcceptsCrlfAndTrailingBlankLines) {
  std::string text = kMovingAi;
  std::string crlf;
  for (char c : text) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const MapData m = parse_movingai_map(crlf + "\n\n", "a.map");
  EXPECT_EQ(m.width, 5);
  EXPECT_EQ(m.blocked[1], 1);
}

TEST(MapIo, MovingAiErrorsNameLineAndColumn) {
  // Bad character in body row 1 (file line 6), column 3.
  EXPECT_EQ(where([] { parse_movingai_map("type octile\nheight 2\nwidth 4\nmap\n....\n..x.\n", "b.map"); }),
            "b.map:6:3");
  // Short row: line 5, column after its last cell.
  EXPECT_EQ(where([] { parse_movingai_map("type octile\nheight 2\nwidth 4\nmap\n...\n....\n", "b.map"); }),
            "b.map:5:4");
  // Missing rows: reported at the end of the file.
  EXPECT_EQ(where([] { parse_movingai_map("type octile\nheight 3\nwidth 2\nmap\n..\n", "b.map"); }), "b.map:6:1");
  // Bad header value and unknown header key.
  EXPECT_EQ(where([] { parse_movingai_map("type octile\nheight zero\nwidth 2\nmap\n..\n", "b.map"); }), "b.map:2:1");
  EXPECT_EQ(where([] { parse_movingai_map("type octile\n  depth 2\n", "b.map"); }), "b.map:2:3");
  EXPECT_EQ(where([] { parse_movingai_map("type hex\nheight 1\nwidth 1\nmap\n.\n", "b.map"); }), "b.map:1:1");
  // Extra text after the rows.
  EXPECT_EQ(where([] { parse_movingai_map("type octile\nheight 1\nwidth 2\nmap\n..\n..\n", "b.map"); }),
            "b.map:6:1");
  EXPECT_NE(where([] { parse_movingai_map("type octile\nheight 1\nwidth 2\n", "b.map"); }), "");
}

TEST(MapIo, KivaFormatEndpointsHomesShelves) {
  const MapData m = parse_kiva_map("2,4\n3\n1\n100\n.e@r\nee..\n", "k.map");
  ASSERT_EQ(m.width, 4);
  ASSERT_EQ(m.height, 2);
  EXPECT_EQ(m.blocked, (std::vector<std::uint8_t>{0, 0, 1, 0, 0, 0, 0, 0}));
  EXPECT_EQ(m.endpoints, (std::vector<int>{1, 4, 5}));
  EXPECT_EQ(m.homes, (std::vector<int>{3}));
  EXPECT_EQ(map_to_text(m), ".e@r\nee..\n");
}

TEST(MapIo, KivaErrorsNameLineAndColumn) {
  EXPECT_EQ(where([] { parse_kiva_map("2;4\n0\n0\n0\n....\n....\n", "k.map"); }), "k.map:1:1");
  EXPECT_EQ(where([] { parse_kiva_map("2,4\n0\nmany\n0\n....\n....\n", "k.map"); }), "k.map:3:1");
  EXPECT_EQ(where([] { parse_kiva_map("2,4\n0\n0\n0\n....\n..T.\n", "k.map"); }), "k.map:6:3");
  EXPECT_EQ(where([] { parse_kiva_map("2,4\n0\n0\n", "k.map"); }), "k.map:4:1");
  EXPECT_EQ(where([] { parse_kiva_map("2,0\n0\n0\n0\n", "k.map"); }), "k.map:1:3");
}

TEST(MapIo, LoadPicksFormatAndReportsMissingFiles) {
  const std::string dir = std::string(HIGHWAYS_SOURCE_DIR) + "/scenarios/warehouse/";
  const MapData kiva = load_map_file(dir + "kiva_33x46.map");
  EXPECT_EQ(kiva.width, 46);
  EXPECT_EQ(kiva.height, 33);
  // The shipped Kiva file is the generated classic layout, cell for cell.
  EXPECT_EQ(map_to_text(kiva), map_to_text(generate_warehouse(WarehouseParams{})));
  const MapData mai = load_map_file(dir + "small_movingai.map");
  EXPECT_EQ(mai.width, 12);
  EXPECT_EQ(mai.height, 8);
  EXPECT_THROW(load_map_file(dir + "no_such.map"), InputError);
}

}  // namespace hw
