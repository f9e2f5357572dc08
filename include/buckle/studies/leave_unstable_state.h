// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/level/level.h>
#include <buckle/search/solution_search.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/conditional_ostream.h>

namespace buckle
{
  /**
   * For a voltage series ('Voltage/Leave unstable states'): if @p x (an
   * equilibrium on @p level) is unstable (the lowest eigenpairs of the
   * analysis @p stability_parameters asks for, always on here), deflated
   * Newton (the sweep of @p search_parameters, without its time limit) from
   * it plus and minus its most unstable mode; @p x becomes the
   * lowest-energy state found below its own energy (true), or stays (false).
   * The Newton tolerances are those of subsection 'Newton'.
   */
  bool
  leave_unstable_state(Level                            &level,
                       BlockVector                      &x,
                       const Stability::Parameters      &stability_parameters,
                       const SolutionSearch::Parameters &search_parameters,
                       double                            absolute_tolerance,
                       double                            relative_tolerance,
                       const dealii::ConditionalOStream &pcout);
} // namespace buckle
