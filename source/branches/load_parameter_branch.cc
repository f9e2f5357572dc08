// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/branches/load_parameter_branch.h>

#include <algorithm>
#include <cmath>

namespace buckle
{
  LoadParameterBranch::LoadParameterBranch(NonlinearSystem                    &system,
                                           const LoadParameter                *parameter,
                                           const NewtonSolver::Parameters     &newton,
                                           const std::function<BlockVector()> &external_force)
    : equations(system)
    , parameter(parameter)
    , newton(newton)
    , current(parameter ? parameter->given_value() : 1.0)
  {
    // F = F_int(u) - F_ext(lambda), F_ext affine in lambda (for the load
    // factor, F = F_int - lambda F_ext).
    if (parameter)
      {
        parameter->set(current + 1.0, equations);
        derivative = external_force();
        parameter->set(current, equations);
        derivative -= external_force();
      }
    else
      derivative = external_force();
    derivative *= -1.0;
  }

  NonlinearSystem::Evaluation
  LoadParameterBranch::evaluate(const BlockVector &u, const bool with_jacobian)
  {
    return equations.evaluate(u, load_factor(), with_jacobian);
  }

  void
  LoadParameterBranch::set_parameter(const double lambda)
  {
    if (lambda == current)
      return;
    if (parameter)
      parameter->set(lambda, equations);
    current = lambda;
  }

  void
  LoadParameterBranch::parameter_derivative(const BlockVector &, BlockVector &dF)
  {
    dF = derivative;
  }

  double
  LoadParameterBranch::tolerance() const
  {
    return std::max(newton.absolute_tolerance,
                    newton.relative_tolerance *
                      equations.load_scale(parameter ? 1.0 : std::abs(current)));
  }
} // namespace buckle
