// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/search/deflation_sweep.h>
#include <buckle/studies/leave_unstable_state.h>

#include <iomanip>
#include <limits>

namespace buckle
{
  using namespace dealii;

  bool
  leave_unstable_state(Level                            &level,
                       BlockVector                      &x,
                       const Stability::Parameters      &stability_parameters,
                       const SolutionSearch::Parameters &search_parameters,
                       const double                      absolute_tolerance,
                       const double                      relative_tolerance,
                       const ConditionalOStream         &pcout)
  {
    Stability::Parameters analysis_parameters = stability_parameters;
    analysis_parameters.enabled               = true;
    analysis_parameters.lowest                = true;
    analysis_parameters.n_eigenvalues         = std::max(2u, stability_parameters.n_eigenvalues);
    const Stability::Result analysis = Stability(analysis_parameters, pcout).analyse(level, x);
    if (analysis.index <= 0 || analysis.negative_eigenvalues == 0)
      return false;
    DeflationSweep::Parameters unlimited = search_parameters.sweep;
    unlimited.time_limit                 = 0;
    const DeflationSweep deflated(unlimited, absolute_tolerance, relative_tolerance, pcout);
    const auto           energy = [&](const BlockVector &y) {
      return level.system.assembler().energy(level.problem.make_ghosted(y), 1.0).total();
    };
    double      best  = energy(x);
    bool        found = false;
    BlockVector chosen;
    for (const int sign : {1, -1})
      {
        DeflationSweep::Found result{search_parameters.sweep.initial_shift, 0, 0};
        BlockVector           y;
        double                amplitude = search_parameters.unstable_mode_amplitude;
        const bool            converged = deflated.solve_along_mode(level.system,
                                                         level.problem,
                                                         {x},
                                                         search_parameters.sweep.initial_shift,
                                                         x,
                                                         analysis.modes[0],
                                                         sign,
                                                         amplitude,
                                                         y,
                                                         result);
        const double          E = converged ? energy(y) : std::numeric_limits<double>::quiet_NaN();
        pcout << "    unstable (index " << analysis.index << ", eigenvalue " << std::setprecision(4)
              << analysis.eigenvalues[0] << "): deflated Newton along " << (sign > 0 ? "+" : "-")
              << " its mode, " << result.iterations << " iterations, "
              << (converged ? "converged" : "not converged");
        if (converged)
          pcout << ", Pi " << std::setprecision(10) << E << " (the unstable state's " << energy(x)
                << ")";
        pcout << std::endl;
        if (converged && E < best)
          best = E, chosen = y, found = true;
      }
    if (found)
      x = chosen;
    return found;
  }

} // namespace buckle
