// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/fe/nonlinear_system.h>
#include <buckle/fe/problem.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * The paper's second way to new branches: from a solution at the given
   * value of a load parameter (the fringing strength kappa, as in the paper,
   * or the gravity rho_g), step the parameter up (or down) until the shape
   * changes (the distance between consecutive steps jumps: the branch ended
   * at a fold or lost stability and Newton fell onto another), then step back
   * to the given value along the branch it landed on. The state reached there
   * is handed to the caller, which decides whether it is new.
   */
  class ParameterContinuation
  {
  public:
    struct Parameters
    {
      Parameters();

      bool        enabled;
      std::string parameter;
      double      step;
      double      minimum;
      double      maximum;
      double      jump_ratio;
      double      jump_floor;
      bool        from_all = true;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check() const;
    };

    /** What the caller supplies: how kappa changes, distances, what to do with a result. */
    struct Callbacks
    {
      std::function<void(double)>                                     set_parameter;
      std::function<double(const BlockVector &, const BlockVector &)> distance;
      /**
       * A state converged at the starting value, how it was reached, the
       * Newton iterations it took, and which start it came from.
       */
      std::function<void(const BlockVector &, const std::string &, unsigned int, unsigned int)>
        found;
    };

    ParameterContinuation(const Parameters                 &parameters,
                          const NewtonSolver               &newton,
                          const dealii::ConditionalOStream &log);

    /** Continue from each of @p starts (solutions at @p value0, the parameter's value) up and down.
     */
    void
    run(NonlinearSystem                &system,
        const std::vector<BlockVector> &starts,
        double                          value0,
        const Callbacks                &callbacks) const;

    /**
     * Follow the branch through @p x (a solution at @p from) to @p to in
     * equal steps no longer than 'Step', Newton at each; logs every step with
     * its distance to the last one and whether the shape jumped. Returns
     * false (the reason logged) if Newton fails on the way; @p iterations
     * counts Newton's iterations either way.
     */
    bool
    follow(NonlinearSystem &system,
           BlockVector     &x,
           double           from,
           double           to,
           const Callbacks &callbacks,
           unsigned int    &iterations) const;

  private:
    /**
     * Step from @p x at @p value0 in direction @p direction until the shape
     * changes; return true with the state traced back to value0 in @p x.
     */
    bool
    trace(NonlinearSystem &system,
          BlockVector     &x,
          double           value0,
          int              direction,
          const Callbacks &callbacks,
          std::string     &how,
          unsigned int    &iterations) const;

    const Parameters                 &parameters;
    const NewtonSolver               &newton;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
