// The solve a link test compares against: one tolerance and shot limit for the solve on the
// target and for the firmware core in this process (with the lookahead the target's streaming
// solve uses), so the two are bit-identical when the link delivers every byte
// (tests/target: the window's and the damaged link's tests).
#pragma once

#include "fixed/fixed_solve.h"
#include "target/remote_solve.h"

namespace radbake::test_support {

inline constexpr double kLinkTestTolerance = 1e-6;

inline RemoteSolveOptions link_test_limits() {
  RemoteSolveOptions o;
  o.tolerance = kLinkTestTolerance;
  o.max_shots = 100000;
  return o;
}

inline FixedSolveResult solve_in_process(const QuantisedScene& q) {
  FixedSolveOptions o;
  o.tolerance = kLinkTestTolerance;
  o.max_shots = 100000;
  o.lookahead = true;
  return solve_fixed(q, o);
}

}  // namespace radbake::test_support
