// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric/axisymmetric_branch.h>
#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/core/electrode_loads.h>
#include <buckle/scenes/circular_scene.h>

#include <cmath>

namespace buckle
{
  using namespace dealii;

  AxisymmetricBranch::AxisymmetricBranch(AxisymmetricSystem             &system,
                                         const CircularScene            &scene,
                                         const LoadParameter            *parameter,
                                         const FourierStability         &stability,
                                         const NewtonSolver::Parameters &newton)
    : LoadParameterBranch(system,
                          parameter,
                          newton,
                          [&system]() { return system.external_force_vector(); })
    , meridian(system)
    , scene(scene)
    , analysis(stability)
  {}

  double
  AxisymmetricBranch::inner(const BlockVector &a, const BlockVector &b) const
  {
    return (a.block(0) * b.block(0)) / a.block(0).size();
  }

  Stability::Result
  AxisymmetricBranch::stability(const BlockVector &x)
  {
    return analysis.analyse(x).domain;
  }

  BranchFollower::Measures
  AxisymmetricBranch::measure(const BlockVector &x)
  {
    BranchFollower::Measures m;
    m.energy             = meridian.energy(x, load_factor()).total();
    m.central_deflection = meridian.point_value(x, 0, 0.5 * ElectrodeLoads::thickness, 1);
    m.thickness          = meridian.thickness(x);
    std::vector<Point<3>> path;
    double                length;
    if (scene.ripple_path(1, path, length))
      m.ripples = 0; // an axisymmetric state has none
    return m;
  }

  double
  AxisymmetricBranch::wavelength(const double wavenumber) const
  {
    std::vector<Point<3>> path;
    double                length;
    if (!(wavenumber > 0) || !scene.ripple_path(1, path, length))
      return 0;
    const Point<3> start = scene.prestretch().mounted(path.front()); // the mounted circle
    return 2 * M_PI * std::hypot(start[0], start[1]) / wavenumber;
  }

} // namespace buckle
