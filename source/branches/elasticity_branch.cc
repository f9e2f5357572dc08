// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/branches/elasticity_branch.h>
#include <buckle/core/scene.h>
#include <buckle/fe/solution_measures.h>

#include <cmath>

namespace buckle
{
  using namespace dealii;

  ElasticityBranch::ElasticityBranch(Level                          &level,
                                     const Scene                    &scene,
                                     const LoadParameter            *parameter,
                                     const Stability                &stability,
                                     const NewtonSolver::Parameters &newton)
    : LoadParameterBranch(level.system,
                          parameter,
                          newton,
                          [&level]() { return level.system.external_force(); })
    , level(level)
    , scene(scene)
    , analysis(stability)
  {}

  double
  ElasticityBranch::inner(const BlockVector &a, const BlockVector &b) const
  {
    return (a.block(buckle::Problem::u_block) * b.block(buckle::Problem::u_block)) /
           level.problem.dofs_per_block[buckle::Problem::u_block];
  }

  Stability::Result
  ElasticityBranch::stability(const BlockVector &x)
  {
    return analysis.analyse(level, x);
  }

  BranchFollower::Measures
  ElasticityBranch::measure(const BlockVector &x)
  {
    const BlockVector        g = level.problem.make_ghosted(x);
    BranchFollower::Measures m;
    m.energy = level.system.assembler().energy(g, 1.0).total();
    m.central_deflection =
      SolutionMeasures::point_value(level.problem, g, scene.central_point(), 2);
    m.thickness = SolutionMeasures::thickness(level.problem, g);
    std::vector<Point<3>> path;
    double                length, wavelength;
    if (scene.ripple_path(720, path, length))
      {
        m.ripples = SolutionMeasures::ripple_count(level.problem, g, path, length, wavelength);
        m.ripple_amplitude = SolutionMeasures::ripple_amplitude(level.problem, g, path);
      }
    return m;
  }

  std::pair<double, double>
  ElasticityBranch::wavenumber(const BlockVector &mode)
  {
    std::vector<Point<3>> path;
    double                length, wavelength;
    if (mode.size() == 0 || !scene.ripple_path(720, path, length))
      return {0, 0};
    // Scaled so that its largest u_z is ten thicknesses (the ripple counter
    // ignores variations below a hundredth of one).
    BlockVector  scaled = mode;
    const double peak   = scaled.block(buckle::Problem::u_block).linfty_norm();
    if (!(peak > 0))
      return {0, 0};
    scaled *= 10.0 / peak;
    const double ripples = SolutionMeasures::ripple_count(
      level.problem, level.problem.make_ghosted(scaled), path, length, wavelength);
    // A circular path: the sector it spans, from its radius (on the mounted sheet, as its length).
    const Point<3> start  = scene.prestretch().mounted(path.front());
    const double   radius = std::hypot(start[0], start[1]);
    if (!(ripples > 0) || !(radius > 0))
      return {0, 0};
    const double m = ripples * 2 * M_PI * radius / length;
    return {m, 2 * M_PI * radius / m};
  }

} // namespace buckle
