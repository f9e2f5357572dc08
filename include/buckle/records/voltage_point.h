// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

namespace buckle
{
  /** One voltage's equilibrium of a voltage series (the paper's law). */
  struct VoltagePoint
  {
    double       voltage           = 0;
    double       tau_n             = 0;
    double       tau_t             = 0;
    double       thickness         = 0; // D at the centre
    unsigned int iterations        = 0; // of the fixed point
    unsigned int newton_iterations = 0; // all of its Newton solves
    unsigned int switches          = 0; // times it left an unstable state
  };
} // namespace buckle
