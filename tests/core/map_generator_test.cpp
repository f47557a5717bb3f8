#include "src/core/map_generator.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace hw {

TEST(MapGenerator, ClassicKivaLayoutExactly) {
  // The 33 x 46 pattern as the issue states it, built here independently of the generator.
  std::vector<std::string> want;
  const std::string side = ".rr.rr.";
  for (int j = 0; j < 33; ++j) {
    if (j % 4 == 0) {
      want.push_back(std::string(46, '.'));
      continue;
    }
    const char c = j % 4 == 2 ? '@' : 'e';
    const std::string block(10, c);
    want.push_back(side + block + "." + block + "." + block + side);
  }
  std::string text;
  for (const auto& row : want) text += row + "\n";
  const MapData m = generate_warehouse(WarehouseParams{});
  EXPECT_EQ(m.width, 46);
  EXPECT_EQ(m.height, 33);
  EXPECT_EQ(map_to_text(m), text);
  EXPECT_EQ(m.endpoints.size(), 480u);
  EXPECT_EQ(m.homes.size(), 192u);
  long shelves = 0;
  for (auto b : m.blocked) shelves += b;
  EXPECT_EQ(shelves, 240);
}

TEST(MapGenerator, ParametersScaleTheLayout) {
  WarehouseParams p;
  p.shelf_rows = 2;
  p.blocks = 2;
  p.block_length = 3;
  p.home_pairs = 1;
  const MapData m = generate_warehouse(p);
  EXPECT_EQ(map_to_text(m),
            "...............\n"
            ".rr.eee.eee.rr.\n"
            ".rr.@@@.@@@.rr.\n"
            ".rr.eee.eee.rr.\n"
            "...............\n"
            ".rr.eee.eee.rr.\n"
            ".rr.@@@.@@@.rr.\n"
            ".rr.eee.eee.rr.\n"
            "...............\n");
  EXPECT_EQ(m.width, warehouse_width(p));
  EXPECT_EQ(m.width, 15);
  EXPECT_EQ(m.height, 9);
  EXPECT_EQ(m.endpoints.size(), 2u * 2u * 2u * 3u);
  EXPECT_EQ(m.homes.size(), 2u * 3u * 4u);
}

}  // namespace hw
