// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <string>

namespace buckle
{
  /**
   * The disc's two thresholds at one prestretch (SPEC section 10), from the
   * axisymmetric model's branches: the primary V_c (the bulge) and the
   * secondary V_w with its wavenumber m_w (the first m > 0 Fourier mode to
   * go unstable along the buckled branch). Voltages by the law of SPEC 7
   * with the state's own thickness; 0 where a threshold was not found.
   */
  struct ThresholdRow
  {
    double lambda = 1; // the prestretch
    // The primary threshold: "voltage maximum" (where V(tau_n) has a
    // maximum along the first branch, before its first bifurcation: the
    // electromechanical snap under voltage control, |w(0)| rising without
    // bound against V), else "bifurcation" (m = 0 of the flat state, no
    // gravity) or "steepest rise" (of |w(0)| against V, with gravity), or
    // "none".
    std::string primary = "none";
    double      tau_c   = 0;
    double      V_c     = 0;
    double      D_c     = 0; // the thickness at the centre there
    double      w_c     = 0; // the central deflection there
    double      tau_w   = 0;
    double      V_w     = 0;
    double      D_w     = 0;
    double      m_w     = 0; // 0: no wrinkles within the voltage range
    std::string status;      // what the branches did (and why a threshold is missing)
    double      wall_time = 0;
  };
} // namespace buckle
