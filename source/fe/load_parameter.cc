// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/fe/load_parameter.h>
#include <buckle/fe/newton_solver.h>

#include <algorithm>

namespace buckle
{
  using namespace dealii;

  LoadParameter::LoadParameter(const std::string &name, Scene &scene, const ElectrodeLoads &given)
    : parameter_name(name)
    , scene(scene)
    , given(given)
  {
    if (name != "kappa" && name != "rho_g" && name != "tau_n")
      throw InputError("unknown load parameter '" + name + "' (tau_n, kappa or rho_g)");
  }

  double
  LoadParameter::given_value() const
  {
    return parameter_name == "kappa" ? given.kappa :
           parameter_name == "tau_n" ? given.tau_n :
                                       given.rho_g;
  }

  ElectrodeLoads
  LoadParameter::loads_at(const double value) const
  {
    ElectrodeLoads loads = given;
    if (parameter_name == "kappa" && value != given.kappa)
      loads.set_fringing_strength(value);
    else if (parameter_name == "rho_g" && value != given.rho_g)
      loads.rho_g = value;
    else if (parameter_name == "tau_n" && value != given.tau_n)
      {
        // tau_t follows at fixed kappa and s0.
        loads.tau_n = value;
        loads.tau_t = loads.fringe_width > 0 ?
                        loads.kappa * ElectrodeLoads::thickness * value / loads.fringe_width :
                        0.0;
      }
    return loads;
  }

  void
  LoadParameter::set(const double value, NonlinearSystem &system) const
  {
    scene.set_electrode_loads(loads_at(value));
    system.update_external_force();
  }

  namespace
  {
    /** The loads a fraction @p t of the way from @p a to @p b. */
    ElectrodeLoads
    between(const ElectrodeLoads &a, const ElectrodeLoads &b, const double t)
    {
      ElectrodeLoads loads = b;
      if (t < 1)
        {
          loads.rho_g = a.rho_g + t * (b.rho_g - a.rho_g);
          loads.tau_n = a.tau_n + t * (b.tau_n - a.tau_n);
          loads.tau_t = a.tau_t + t * (b.tau_t - a.tau_t);
          loads.kappa = a.kappa + t * (b.kappa - a.kappa);
        }
      return loads;
    }
  } // namespace

  bool
  solve_along_loads(NonlinearSystem          &system,
                    Scene                    &scene,
                    const NewtonSolver       &newton,
                    const ConditionalOStream &log,
                    BlockVector              &x,
                    ElectrodeLoads           &from,
                    const ElectrodeLoads     &to,
                    unsigned int             &iterations,
                    unsigned int             &solves)
  {
    const ElectrodeLoads start = from;
    double               at = 0, step = 1;
    while (at < 1)
      {
        const double         next  = std::min(1.0, at + step);
        const ElectrodeLoads loads = between(start, to, next);
        scene.set_electrode_loads(loads);
        system.update_external_force();
        BlockVector        y(x);
        const NewtonResult result = newton.solve(system, y, 1.0);
        iterations += result.iterations;
        ++solves;
        if (result.converged)
          {
            x = y, at = next, from = loads;
            step *= 1.5;
            continue;
          }
        step *= 0.5;
        log << "    Newton failed at " << loads.summary() << " (" << result.reason << ")"
            << (step < 1.0 / 64 ? "; giving up" : "; trying half the step") << std::endl;
        if (step < 1.0 / 64)
          {
            scene.set_electrode_loads(from);
            system.update_external_force();
            return false;
          }
      }
    return true;
  }
} // namespace buckle
