// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/electrode_loads.h>
#include <buckle/core/linear_algebra.h>

#include <deal.II/base/conditional_ostream.h>

#include <string>

namespace buckle
{
  class NewtonSolver;
  class NonlinearSystem;
  class Scene;

  /**
   * The one knob a continuation turns: the normal traction tau_n (tau_t
   * follows at fixed kappa and s0), the fringing strength kappa (tau_t
   * follows at fixed tau_n and s0) or the gravity rho_g. It changes the
   * scene's loads through Scene::set_electrode_loads(), always starting from
   * the loads of subsection 'Loads' (so the given value restores them
   * exactly), and has the system solving on them reassemble its external
   * force. It does not solve.
   */
  class LoadParameter
  {
  public:
    /** @p name: "tau_n", "kappa" or "rho_g"; @p given: the loads of subsection 'Loads'. */
    LoadParameter(const std::string &name, Scene &scene, const ElectrodeLoads &given);

    const std::string &
    name() const
    {
      return parameter_name;
    }

    /** The value in subsection 'Loads'. */
    double
    given_value() const;

    /** The loads with this parameter at @p value, the others as given. */
    ElectrodeLoads
    loads_at(double value) const;

    /** Apply @p value, the other loads as given, and update @p system's external force. */
    void
    set(double value, NonlinearSystem &system) const;

  private:
    std::string          parameter_name;
    Scene               &scene;
    const ElectrodeLoads given;
  };

  /**
   * Newton from @p x, an equilibrium of @p system at the loads @p from, to the
   * loads @p to along the straight line between them (each load linear along
   * it), in steps that grow by half after a success and halve after a
   * failure. On return @p from holds the loads reached, @p x their
   * equilibrium, and the scene and the system carry them; @p iterations
   * counts Newton's iterations and @p solves its solves. False (the failures
   * logged) if a step would fall below 1/64 of the line.
   */
  bool
  solve_along_loads(NonlinearSystem                  &system,
                    Scene                            &scene,
                    const NewtonSolver               &newton,
                    const dealii::ConditionalOStream &log,
                    BlockVector                      &x,
                    ElectrodeLoads                   &from,
                    const ElectrodeLoads             &to,
                    unsigned int                     &iterations,
                    unsigned int                     &solves);
} // namespace buckle
