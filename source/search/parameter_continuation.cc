// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/search/parameter_continuation.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  ParameterContinuation::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  ParameterContinuation::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Continuation");
    section.add("Enabled",
                enabled,
                "false",
                Patterns::Bool(),
                "After the first solution (and the deflation sweep, if enabled), "
                "look for further branches by continuation in a load parameter.");
    section.add("Parameter",
                parameter,
                "kappa",
                Patterns::Selection("kappa|gravity"),
                "The parameter stepped: the fringing strength kappa (tau_n and s0 "
                "fixed, tau_t follows), as in the paper, or the gravity rho_g.");
    section.add("Step",
                step,
                "0.05",
                Patterns::Double(0.0),
                "Change of the parameter per continuation step.");
    section.add(
      "Minimum", minimum, "0", Patterns::Double(0.0), "Lower end of the parameter's range.");
    section.add(
      "Maximum", maximum, "1.5", Patterns::Double(0.0), "Upper end of the parameter's range.");
    section.add("Jump ratio",
                jump_ratio,
                "4",
                Patterns::Double(1.0),
                "The shape has changed when the distance between consecutive steps "
                "exceeds this times the previous step's distance ...");
    section.add("Jump floor",
                jump_floor,
                "0.5",
                Patterns::Double(0.0),
                "... and this (in the deflation norm: with 'Normalise norm', a "
                "root-mean-square displacement in D0).");
    section.add(
      "Start from",
      [this](const std::string &v) { from_all = v == "all solutions"; },
      "all solutions",
      Patterns::Selection("first solution|all solutions"),
      "Continue from the first solution only, or from every solution known "
      "when the continuation starts.");
  }

  void
  ParameterContinuation::Parameters::check() const
  {
    ParameterTools::require(step > 0, "Continuation", "Step", "must be positive");
    ParameterTools::require(minimum < maximum, "Continuation", "Maximum", "must exceed 'Minimum'");
  }

  ParameterContinuation::ParameterContinuation(const Parameters         &parameters,
                                               const NewtonSolver       &newton,
                                               const ConditionalOStream &log)
    : parameters(parameters)
    , newton(newton)
    , log(log)
  {}

  bool
  ParameterContinuation::trace(NonlinearSystem &system,
                               BlockVector     &x,
                               const double     value0,
                               const int        direction,
                               const Callbacks &callbacks,
                               std::string     &how,
                               unsigned int    &iterations) const
  {
    const double h        = direction * parameters.step;
    double       value    = value0;
    double       previous = -1; // distance of the last step
    bool         changed  = false;
    BlockVector  trial    = x;
    iterations            = 0;
    std::ostringstream path;
    path << std::setprecision(3);
    unsigned int steps = 0;
    while (!changed)
      {
        // From value0 in whole steps (no drift of the sum).
        double next = value0 + (++steps) * h;
        if (std::abs(next) < 1e-12)
          next = 0;
        if (next < parameters.minimum - 1e-12 || next > parameters.maximum + 1e-12)
          {
            log << "    " << parameters.parameter << " " << value
                << ": end of the range, no change of shape" << std::endl;
            return false;
          }
        callbacks.set_parameter(next);
        trial                = x;
        const NewtonResult r = newton.solve(system, trial, 1.0);
        iterations += r.iterations;
        if (!r.converged)
          {
            log << "    " << parameters.parameter << " " << next << ": Newton failed (" << r.reason
                << "), stop" << std::endl;
            return false;
          }
        const double d = callbacks.distance(trial, x);
        changed = previous > 0 && d > parameters.jump_ratio * previous && d > parameters.jump_floor;
        log << "    " << parameters.parameter << " " << std::setprecision(4) << next << ": "
            << r.iterations << " Newton iterations, distance to the last step "
            << std::setprecision(3) << d << (changed ? "  <- the shape changed" : "") << std::endl;
        previous = d;
        value    = next;
        x        = trial;
      }
    path << parameters.parameter << " continuation " << value0 << " -> " << value << " -> "
         << value0;

    // Back to value0 along the branch the jump landed on.
    while (steps > 0)
      {
        value = value0 + (--steps) * h;
        callbacks.set_parameter(value);
        const NewtonResult r = newton.solve(system, x, 1.0);
        iterations += r.iterations;
        log << "    back at " << parameters.parameter << " " << std::setprecision(4) << value
            << ": " << r.iterations << " Newton iterations"
            << (r.converged ? "" : ", failed (" + r.reason + ")") << std::endl;
        if (!r.converged)
          return false;
      }
    how = path.str();
    return true;
  }

  bool
  ParameterContinuation::follow(NonlinearSystem &system,
                                BlockVector     &x,
                                const double     from,
                                const double     to,
                                const Callbacks &callbacks,
                                unsigned int    &iterations) const
  {
    const unsigned int n =
      std::max(1u,
               static_cast<unsigned int>(std::ceil(std::abs(to - from) / parameters.step - 1e-9)));
    double      previous = -1;
    BlockVector trial    = x;
    iterations           = 0;
    for (unsigned int k = 1; k <= n; ++k)
      {
        const double value = (k == n) ? to : from + (to - from) * k / n;
        callbacks.set_parameter(value);
        trial                = x;
        const NewtonResult r = newton.solve(system, trial, 1.0);
        iterations += r.iterations;
        if (!r.converged)
          {
            log << "      " << parameters.parameter << " " << std::setprecision(4) << value
                << ": Newton failed (" << r.reason << ")" << std::endl;
            return false;
          }
        const double d = callbacks.distance(trial, x);
        const bool   changed =
          previous > 0 && d > parameters.jump_ratio * previous && d > parameters.jump_floor;
        log << "      " << parameters.parameter << " " << std::setprecision(4) << value << ": "
            << r.iterations << " Newton iterations, distance to the last step "
            << std::setprecision(3) << d << (changed ? "  <- the shape changed" : "") << std::endl;
        previous = d;
        x        = trial;
      }
    return true;
  }

  void
  ParameterContinuation::run(NonlinearSystem                &system,
                             const std::vector<BlockVector> &starts,
                             const double                    value0,
                             const Callbacks                &callbacks) const
  {
    const unsigned int n =
      parameters.from_all ? starts.size() : std::min<std::size_t>(1, starts.size());
    for (unsigned int i = 0; i < n; ++i)
      for (const int direction : {+1, -1})
        {
          log << "  continuation from solution " << i << ", " << parameters.parameter << " "
              << (direction > 0 ? "up" : "down") << " from " << value0 << ":" << std::endl;
          BlockVector  x = starts[i];
          std::string  how;
          unsigned int iterations = 0;
          const bool   found      = trace(system, x, value0, direction, callbacks, how, iterations);
          callbacks.set_parameter(value0);
          if (found)
            callbacks.found(x, how, iterations, i);
        }
  }
} // namespace buckle
