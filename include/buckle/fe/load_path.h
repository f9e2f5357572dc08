// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/newton_solver.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>
#include <vector>

namespace buckle
{
  /** One attempted load step of the path. */
  struct LoadStep
  {
    unsigned int step;
    double       load;
    bool         converged;
    unsigned int newton_iterations;
    double       residual;
  };

  /**
   * Continuation in the load factor from the flat state to full load: load
   * factors grow geometrically from a tiny first load; the growth factor
   * grows after an easy step and is square-rooted after a failed one (the last
   * converged state is restored); each step starts from a predictor built on
   * the last two converged states. A sheet 1:667 thin needs this: plain
   * Newton from the flat state converges only for loads ~1e-7 of full.
   */
  class LoadPath
  {
  public:
    struct Parameters
    {
      Parameters();

      double       first_load;
      double       initial_growth;
      double       maximum_growth;
      double       minimum_growth;
      unsigned int easy_iterations;
      unsigned int max_steps;
      std::string  predictor;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check() const;
    };

    LoadPath(const Parameters                 &parameters,
             const NewtonSolver               &newton,
             const dealii::ConditionalOStream &log);

    /**
     * Follow the path from @p x (the reference state; overwritten with the
     * solution at full load) whose unloaded state is @p reference. Calls
     * @p on_step after every attempted step. Throws ConvergenceFailure if the
     * growth factor falls below the minimum; @p x then holds the last converged
     * state and @p last_load its load factor.
     */
    NewtonResult
    run(NonlinearSystem                             &system,
        const BlockVector                           &reference,
        BlockVector                                 &x,
        double                                      &last_load,
        const std::function<void(const LoadStep &)> &on_step) const;

  private:
    const Parameters                 &parameters;
    const NewtonSolver               &newton;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
