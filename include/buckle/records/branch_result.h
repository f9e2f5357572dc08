// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>

#include <string>
#include <utility>
#include <vector>

namespace buckle
{
  /** The measures of a point the branch table lists. */
  struct BranchMeasures
  {
    double energy             = 0;
    double central_deflection = 0;
    double ripples            = -1; // -1: the scene does not count them
    double ripple_amplitude   = 0;
    double thickness          = 0; // the deformed thickness at the centre (D0)
  };

  /** One point of a branch, as the branch table lists it. */
  struct BranchPoint
  {
    unsigned int   branch;
    unsigned int   number;
    double         parameter;
    BranchMeasures measures;
    int            index;
    double         smallest_eigenvalue;
    std::string    type; // start, regular, fold, bifurcation, end
  };

  /** A located fold or bifurcation of a branch. */
  struct BranchSpecialPoint
  {
    std::string  type; // fold or bifurcation
    unsigned int branch;
    double       parameter;
    int          index_before, index_after;
    double       wavenumber = 0, wavelength = 0; // of the critical mode
    // A bifurcation lies between these parameters (the index changes
    // between them); a fold's are both its parameter.
    std::pair<double, double> parameter_bracket = {0, 0};
    // The parameter of 'state' (an end of the bracket; a fold's own).
    double state_parameter = 0;
    // False for an index change that was not located (no branch would be
    // switched onto there): its parameter is the middle of its bracket.
    bool        located = true;
    BlockVector state, mode;
  };

  /** A state of a switched branch at the target parameter (BranchFollower::run()). */
  struct BranchCrossing
  {
    unsigned int branch;
    BlockVector  state;
    double       energy;
  };

  /** What following branches found: the points, the special points, the crossings. */
  struct BranchResult
  {
    std::vector<BranchPoint>        points;
    std::vector<BranchSpecialPoint> special_points;
    std::vector<BranchCrossing>     crossings;
    unsigned int                    n_branches = 0;
  };
} // namespace buckle
