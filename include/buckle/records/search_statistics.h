// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <string>
#include <vector>

namespace buckle
{
  /** One deflated Newton solve of a sweep, as summary.json lists it. */
  struct DeflatedSolve
  {
    double       shift;
    unsigned int iterations;
    double       residual;
    std::string  outcome; // converged, residual cap, failed
    double       seconds;
    bool         replayed;              // from the checkpoint's journal
    unsigned int earlier_jacobians = 0; // steps with an earlier Jacobian (modified Newton)
  };

  /** What a deflation sweep did: each deflated solve, and whether the time limit stopped it. */
  struct SweepStatistics
  {
    using Solve = DeflatedSolve;
    std::vector<DeflatedSolve> solves;
    bool                       time_limited = false;
  };

  /** What a search did besides the solutions it recorded. */
  struct SearchStatistics
  {
    SweepStatistics sweep;
    unsigned int    same         = 0; // converged to a known solution
    unsigned int    equivalent   = 0; // converged to a known solution's image
    unsigned int    not_finished = 0; // new on the search mesh, failed on the final one
  };
} // namespace buckle
