// Bit-for-bit equality of what the solver uses from a contact (the contact and parallel tests, which
// compare contacts found by different pipelines).
#pragma once

#include "ballast/contact/narrow_phase.hpp"

#include <gtest/gtest.h>

namespace ballast::test {

inline void expectSameContact(const contact::ContactGeometry& x, const contact::ContactGeometry& y, bool slots = false) {
  EXPECT_EQ(x.a, y.a);
  EXPECT_EQ(x.b, y.b);
  EXPECT_EQ(x.isWall, y.isWall);
  EXPECT_EQ(x.isNew, y.isNew);
  EXPECT_EQ(x.age, y.age);
  if (slots) {
    EXPECT_EQ(x.shearSlot, y.shearSlot);
  }
  EXPECT_EQ(x.volume, y.volume);
  EXPECT_EQ(x.point, y.point);
  EXPECT_EQ(x.normal, y.normal);
  EXPECT_EQ(x.area, y.area);
}

}  // namespace ballast::test
