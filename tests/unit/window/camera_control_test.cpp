#include "hopsim/window/camera_control.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace hopsim {
namespace {

Camera view_at(const Vec3& xyz, const Vec3& hpr) { return {xyz, hpr}; }

void expect_view(const Camera& got, const Vec3& xyz, const Vec3& hpr) {
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(got.xyz[i], xyz[i], 1e-12) << "xyz[" << i << "]";
    EXPECT_NEAR(got.hpr[i], hpr[i], 1e-12) << "hpr[" << i << "]";
  }
}

TEST(WrapDegrees, KeepsAnglesInMinus180To180WithPlus180Included) {
  EXPECT_EQ(wrap_degrees(0), 0);
  EXPECT_EQ(wrap_degrees(180), 180);
  EXPECT_EQ(wrap_degrees(-180), 180);
  EXPECT_EQ(wrap_degrees(181), -179);
  EXPECT_EQ(wrap_degrees(-181), 179);
  EXPECT_EQ(wrap_degrees(540), 180);
  EXPECT_EQ(wrap_degrees(-539.5), -179.5);
  EXPECT_EQ(wrap_degrees(725), 5);
  EXPECT_EQ(wrap_degrees(-90.5), -90.5);
}

TEST(DragView, LeftTurnsHalfADegreePerPixel) {
  const Camera start = view_at({1, 2, 3}, {10, -5, 0});
  expect_view(drag_view(start, kLeftButton, 8, -6), {1, 2, 3}, {14, -8, 0});
}

TEST(DragView, LeftWrapsHeadingAndPitch) {
  const Camera start = view_at({0, 0, 1}, {170, 175, 0});
  expect_view(drag_view(start, kLeftButton, 40, 20), {0, 0, 1}, {-170, -175, 0});
  expect_view(drag_view(view_at({0, 0, 1}, {-170, 0, 0}), kLeftButton, -20, 0), {0, 0, 1}, {180, 0, 0});
}

TEST(DragView, RightMovesSidewaysAndForwardAlongTheHeading) {
  // Heading 0 looks along +x: forward is +x, sideways (positive dx) is +y.
  expect_view(drag_view(view_at({1, 2, 3}, {0, -10, 0}), kRightButton, 50, 30), {1.3, 2.5, 3}, {0, -10, 0});
  // Heading 90 looks along +y: forward is +y, sideways is -x.
  expect_view(drag_view(view_at({1, 2, 3}, {90, 0, 0}), kRightButton, 50, 30), {0.5, 2.3, 3}, {90, 0, 0});
}

TEST(DragView, MiddleMovesSidewaysAndUp) {
  expect_view(drag_view(view_at({1, 2, 3}, {0, 0, 0}), kMiddleButton, 50, 30), {1, 2.5, 3.3}, {0, 0, 0});
  expect_view(drag_view(view_at({1, 2, 3}, {90, 0, 0}), kMiddleButton, -20, -10), {1.2, 2, 2.9}, {90, 0, 0});
}

TEST(DragView, LeftAndRightTogetherMoveAsTheMiddleButton) {
  const Camera start = view_at({0.5, -3, 0.8}, {101, -6.5, 0});
  const Camera both = drag_view(start, kLeftButton | kRightButton, 13, -7);
  const Camera middle = drag_view(start, kMiddleButton, 13, -7);
  expect_view(both, middle.xyz, middle.hpr);
  EXPECT_NEAR(both.xyz[2], 0.8 - 0.07, 1e-12);
}

TEST(DragView, OtherButtonSetsMoveSidewaysOnly) {
  // drawstuff: neither forward nor up unless right alone, middle alone or left+right.
  expect_view(drag_view(view_at({0, 0, 1}, {0, 0, 0}), kLeftButton | kMiddleButton, 10, 40), {0, 0.1, 1},
              {0, 0, 0});
}

TEST(DragView, NoButtonMovesNothing) {
  const Camera start = view_at({1, 2, 3}, {4, 5, 6});
  expect_view(drag_view(start, 0, 100, 100), start.xyz, start.hpr);
}

TEST(PointerDrag, MotionMovesByTheDistanceSinceTheLastEvent) {
  PointerDrag drag = press_button({}, kLeftButton, 100, 50);
  PointerMotion motion = move_pointer(drag, view_at({0, 0, 1}, {0, 0, 0}), 110, 54);
  expect_view(motion.view, {0, 0, 1}, {5, 2, 0});
  EXPECT_EQ(motion.drag.last_x, 110);
  EXPECT_EQ(motion.drag.last_y, 54);
  motion = move_pointer(motion.drag, motion.view, 112, 54);
  expect_view(motion.view, {0, 0, 1}, {6, 2, 0});
}

TEST(PointerDrag, ReleaseKeepsTheOtherButtonsAndStoresYAsY) {
  // Left and right held, then right released at (300, 40): the left drag that
  // follows measures dy from y = 40. drawstuff stored x (300) there instead,
  // which would turn the pitch by (41 - 300) / 2 degrees here.
  PointerDrag drag = press_button({}, kLeftButton, 10, 20);
  drag = press_button(drag, kRightButton, 10, 20);
  EXPECT_EQ(drag.buttons, kLeftButton | kRightButton);
  drag = release_button(drag, kRightButton, 300, 40);
  EXPECT_EQ(drag.buttons, kLeftButton);
  EXPECT_EQ(drag.last_x, 300);
  EXPECT_EQ(drag.last_y, 40);
  const PointerMotion motion = move_pointer(drag, view_at({0, 0, 1}, {0, 0, 0}), 302, 41);
  expect_view(motion.view, {0, 0, 1}, {1, 0.5, 0});
}

TEST(PointerDrag, MotionAfterTheLastReleaseMovesNothing) {
  PointerDrag drag = press_button({}, kMiddleButton, 0, 0);
  drag = release_button(drag, kMiddleButton, 5, 5);
  EXPECT_EQ(drag.buttons, 0u);
  const PointerMotion motion = move_pointer(drag, view_at({1, 1, 1}, {0, 0, 0}), 50, 60);
  expect_view(motion.view, {1, 1, 1}, {0, 0, 0});
}

}  // namespace
}  // namespace hopsim
