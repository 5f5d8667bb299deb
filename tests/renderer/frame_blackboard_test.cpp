// The frame blackboard: one value per type, replaced by a later put, and a read
// of a type nothing published is an error that says so.
#include "engine/renderer/frame_blackboard.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace skyglass::renderer {
namespace {

struct Radiance {
  int version = 0;
};
struct Depth {
  int id = 0;
};

TEST(FrameBlackboard, ReadsWhatWasPublishedByType) {
  FrameBlackboard board;
  board.put(Radiance{1});
  board.put(Depth{7});
  EXPECT_EQ(board.get<Radiance>().version, 1);
  EXPECT_EQ(board.get<Depth>().id, 7);
}

TEST(FrameBlackboard, ALaterPutReplacesTheValue) {
  FrameBlackboard board;
  board.put(Radiance{1});
  board.put(Radiance{2});  // e.g. the radiance after transparency
  EXPECT_EQ(board.get<Radiance>().version, 2);
}

TEST(FrameBlackboard, AReadBeforeAnyPutIsAnErrorThatSaysSo) {
  FrameBlackboard board;
  board.put(Depth{7});
  EXPECT_EQ(board.find<Radiance>(), nullptr);
  try {
    (void)board.get<Radiance>();
    FAIL() << "read of an unpublished type succeeded";
  } catch (const std::logic_error& e) {
    EXPECT_NE(std::string(e.what()).find("nothing published"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace skyglass::renderer
