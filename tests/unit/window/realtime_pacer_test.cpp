#include "hopsim/window/realtime_pacer.hpp"

#include <gtest/gtest.h>

namespace hopsim {
namespace {

TEST(RealtimePacer, StatesAreDueAtTheirTimeOverTheFactor) {
  RealtimePacer pacer(2);
  pacer.anchor(1.0, 10.0);
  EXPECT_DOUBLE_EQ(pacer.due_at(1.0), 10.0);
  EXPECT_DOUBLE_EQ(pacer.due_at(3.0), 11.0);
  pacer.set_factor(0.5, 3.0, 20.0);
  EXPECT_DOUBLE_EQ(pacer.due_at(4.0), 22.0);
}

TEST(RealtimePacer, KeepingUpIsNotLagging) {
  RealtimePacer pacer(1);
  pacer.anchor(0, 0.05);
  for (int i = 1; i <= 2000; ++i) EXPECT_FALSE(pacer.note_state(i * 0.001, i * 0.001 + 0.05));
  EXPECT_NEAR(pacer.achieved_factor(), 1.0, 1e-9);
  EXPECT_FALSE(pacer.falling_behind());
}

TEST(RealtimePacer, ALagRestartsTheScheduleAndSlownessIsMeasured) {
  RealtimePacer pacer(1);
  pacer.anchor(0, 0);
  // Half as fast as asked: each 1 ms step takes 2 ms of wall time.
  bool lagged = false;
  for (int i = 1; i <= 1000; ++i) lagged = pacer.note_state(i * 0.001, i * 0.002) || lagged;
  EXPECT_TRUE(lagged);
  EXPECT_NEAR(pacer.achieved_factor(), 0.5, 1e-9);
  EXPECT_TRUE(pacer.falling_behind());
  // After a lag the schedule runs from the lagging state, not from the start.
  EXPECT_LE(pacer.due_at(1.0), 2.0);
  EXPECT_GT(pacer.due_at(1.0), 2.0 - RealtimePacer::kMaxLag - 1e-9);
}

}  // namespace
}  // namespace hopsim
