// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric_branch.h>
#include <buckle/axisymmetric_system.h>
#include <buckle/electrode_loads.h>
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
    : meridian(system)
    , scene(scene)
    , parameter(parameter)
    , analysis(stability)
    , newton(newton)
    , current(parameter ? parameter->given_value() : 1.0)
  {
    // F = F_int(u) - F_ext(lambda), F_ext affine in lambda.
    if (parameter)
      {
        parameter->set(current + 1.0, meridian);
        derivative = meridian.external_force_vector();
        parameter->set(current, meridian);
        derivative -= meridian.external_force_vector();
      }
    else
      derivative = meridian.external_force_vector();
    derivative *= -1.0;
  }

  NonlinearSystem &
  AxisymmetricBranch::system()
  {
    return meridian;
  }

  NonlinearSystem::Evaluation
  AxisymmetricBranch::evaluate(const BlockVector &u, const bool with_jacobian)
  {
    return meridian.evaluate(u, parameter ? 1.0 : current, with_jacobian);
  }

  void
  AxisymmetricBranch::set_parameter(const double lambda)
  {
    if (lambda == current)
      return;
    if (parameter)
      parameter->set(lambda, meridian);
    current = lambda;
  }

  void
  AxisymmetricBranch::parameter_derivative(const BlockVector &, BlockVector &dF)
  {
    dF = derivative;
  }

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
    m.energy             = meridian.energy(x, parameter ? 1.0 : current).total();
    m.central_deflection = meridian.point_value(x, 0, 0.5 * ElectrodeLoads::thickness, 1);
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
    return 2 * M_PI * std::hypot(path.front()[0], path.front()[1]) / wavenumber;
  }

  double
  AxisymmetricBranch::tolerance() const
  {
    return std::max(newton.absolute_tolerance,
                    newton.relative_tolerance *
                      meridian.load_scale(parameter ? 1.0 : std::abs(current)));
  }
} // namespace buckle
