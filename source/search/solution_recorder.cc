// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/scene.h>
#include <buckle/search/solution_recorder.h>

#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    // Samples along the ripple path: enough for several points per element.
    constexpr unsigned int ripple_samples = 720;
  } // namespace

  SolutionRecorder::SolutionRecorder(const Scene              &scene,
                                     OutputWriter             &writer,
                                     const Stability          &stability,
                                     TimerOutput              &timer,
                                     const ConditionalOStream &log)
    : scene(scene)
    , writer(writer)
    , stability(stability)
    , timer(timer)
    , log(log)
  {}

  SolutionRecord
  SolutionRecorder::measure(Level             &level,
                            const BlockVector &x,
                            SolutionRecord     r,
                            Stability::Result &stable) const
  {
    const Problem    &problem = level.problem;
    const BlockVector g       = problem.make_ghosted(x);
    r.energy                  = level.system.assembler().energy(g, 1.0);
    r.central_deflection      = SolutionMeasures::point_value(problem, g, scene.central_point(), 2);
    r.max_deflection          = SolutionMeasures::max_deflection(problem, x);
    std::vector<Point<3>> ripple_points;
    double                ripple_length;
    if (scene.ripple_path(ripple_samples, ripple_points, ripple_length))
      {
        r.ripples =
          SolutionMeasures::ripple_count(problem, g, ripple_points, ripple_length, r.wavelength);
        r.ripple_amplitude = SolutionMeasures::ripple_amplitude(problem, g, ripple_points);
      }
    // Every state Newton reaches keeps the constraints of its start: a start
    // that broke them (a mode or a perturbation not made admissible) gives a
    // converged state of the wrong problem, so it is refused here.
    const double violation = SolutionMeasures::constraint_violation(problem, x);
    AssertThrow(violation <= 1e-8 * std::max(1.0, x.block(0).linfty_norm()),
                ExcMessage("internal error: a solution breaks the constraints (clamp, mirror "
                           "faces) by " +
                           std::to_string(violation) + " (largest change of an unknown)"));
    stable = stability.analyse(level, x);
    if (stable.computed)
      {
        r.index                = stable.index;
        r.eigenvalues          = stable.eigenvalues;
        r.eigenvalue_residuals = stable.residuals;
      }
    return r;
  }

  SolutionRecord
  SolutionRecorder::record(Level &level, const BlockVector &x, SolutionRecord r)
  {
    TimerOutput::Scope scope(timer, "postprocessing and output");
    const Problem     &problem = level.problem;
    const BlockVector  g       = problem.make_ghosted(x);
    r.id                       = solutions.size();
    Stability::Result stable;
    r = measure(level, x, r, stable);
    std::ostringstream number;
    number << std::setw(4) << std::setfill('0') << r.id;
    writer.write_solution(problem, g, "solution", r.id);
    if (stable.computed && stability.writes_modes())
      for (unsigned int k = 0; k < stable.modes.size(); ++k)
        writer.write_solution(
          problem, problem.make_ghosted(stable.modes[k]), "mode-" + number.str(), k, false);
    const auto profile = SolutionMeasures::midline_profile(problem, g);
    if (profile.empty())
      log << "  warning: no displacement node lies on the midline (z = D0/2); "
             "profile-"
          << number.str() << ".csv is empty" << std::endl;
    writer.write_profile("profile-" + number.str() + ".csv", profile);
    solutions.push_back(r);
    unsigned int best = 0;
    for (unsigned int i = 0; i < solutions.size(); ++i)
      {
        solutions[i].minimum_energy = false;
        if (solutions[i].energy.total() < solutions[best].energy.total())
          best = i;
      }
    solutions[best].minimum_energy = true;
    writer.write_solution_table(solutions);
    return solutions.back();
  }
} // namespace buckle
