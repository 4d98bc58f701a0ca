// Two fixed-point solves of one scene agree bit for bit: the claim every cross-check between the
// host's in-process solve, the emulator, the QEMU images and a damaged link rests on.
#pragma once

#include <gtest/gtest.h>

#include "fixed/fixed_solve.h"

namespace radbake::test_support {

inline void expect_identical_solves(const FixedSolveResult& a, const FixedSolveResult& b) {
  EXPECT_EQ(a.radiosity_lsb, b.radiosity_lsb);
  EXPECT_EQ(a.report.shots, b.report.shots);
  EXPECT_EQ(a.report.emitted_power, b.report.emitted_power);
  EXPECT_EQ(a.report.unshot_power, b.report.unshot_power);
  EXPECT_EQ(a.report.residue_q16, b.report.residue_q16);
  EXPECT_EQ(a.report.saturations, b.report.saturations);
  EXPECT_EQ(a.report.stop, b.report.stop);
}

}  // namespace radbake::test_support
