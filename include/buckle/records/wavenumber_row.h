// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <string>

namespace buckle
{
  /**
   * One wavenumber k of a wavenumber selection: what the sector pi/k found
   * on the branch born at its first bifurcation of the axisymmetric branch,
   * at the run's load. Energies are those of the full disc.
   */
  struct WavenumberRow
  {
    unsigned int k          = 0;
    double       wavelength = 0; // the ripple path's circumference over k (D0)
    // The first located bifurcation of the axisymmetric branch on the
    // sector: its tau_n and the critical mode's wavenumber (k, or a multiple
    // whose onset comes first).
    double       onset                  = 0;
    double       bifurcation_wavenumber = 0;
    double       energy_axisymmetric    = 0; // the sector's axisymmetric state
    double       energy                 = 0; // the rippled state at the load
    double       gain                   = 0; // energy - energy_axisymmetric
    double       ripple_amplitude       = 0;
    int          index                  = -1; // on the sector (-1: not analysed)
    unsigned int crossings              = 0;  // times the branch passes the load
    // crossed; no bifurcation below the load; the branch ends before the
    // load; the mesh cannot carry k; failed: ...
    std::string status;
    std::string branch_notes; // subcritical, folds, secondary bifurcations, where it ended
    double      dofs      = 0;
    double      wall_time = 0;
    bool        selected  = false; // the lowest gain of the crossed rows, if below 0
  };
} // namespace buckle
