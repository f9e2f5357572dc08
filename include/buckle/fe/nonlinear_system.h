// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/problem.h>

namespace buckle
{
  /**
   * What Newton's method sees of the discrete equations: evaluate the
   * residual (and Jacobian) at a state and load factor, and solve with the
   * last Jacobian. The deflation sweep wraps this interface; it must not know
   * about meshes or finite elements.
   */
  class NonlinearSystem
  {
  public:
    struct Evaluation
    {
      double residual_norm = 0;
      double min_J         = 1;
      /** False if the state is unphysical (det F <= 0) or not finite. */
      bool admissible = true;
    };

    virtual ~NonlinearSystem() = default;

    /** Evaluate at @p x, keeping the residual (and Jacobian) for solve(). */
    virtual Evaluation
    evaluate(const BlockVector &x, double load, bool with_jacobian) = 0;

    /** Solve J dx = -R for the last evaluation; returns linear iterations. */
    virtual unsigned int
    solve_for_update(BlockVector &dx) = 0;

    /**
     * True if solve_with_earlier_jacobian() can be called: the system keeps
     * the factorisation of the last Jacobian it evaluated, also after
     * evaluations of the residual only (a direct solver; an iterative one
     * would also need the matrix and its fall-back re-evaluates the state).
     * The same answer on every rank.
     */
    virtual bool
    can_solve_with_earlier_jacobian() const
    {
      return false;
    }

    /**
     * Solve J_0 dx = -R for R of the last evaluation, with or without the
     * Jacobian, and J_0 the last Jacobian evaluated (its factorisation
     * reused): a step of the modified Newton method. Returns linear
     * iterations.
     */
    virtual unsigned int
    solve_with_earlier_jacobian(BlockVector & /*dx*/)
    {
      AssertThrow(false, dealii::ExcMessage("this system keeps no Jacobian"));
      return 0;
    }

    /**
     * Solve J x = @p rhs with the Jacobian of the last evaluation (reusing
     * its factorisation or preconditioner); returns linear iterations.
     */
    virtual unsigned int
    solve_linear(const BlockVector &rhs, BlockVector &x) = 0;

    /**
     * Wall time spent so far in building preconditioners or factorisations
     * for solve_linear() (the AMG set-up, the numeric factorisation), for the
     * time split of a Newton step; 0 if the system does not know.
     */
    virtual double
    linear_setup_seconds() const
    {
      return 0;
    }

    /**
     * The relative tolerance of the iterative linear solver as configured
     * (the loosest a Newton step may ask for); 0 if the system solves exactly
     * (a direct solver), and then set_linear_tolerance() does nothing.
     */
    virtual double
    linear_tolerance() const
    {
      return 0;
    }

    /**
     * The relative tolerance of the next linear solves (Newton's forcing
     * term), until set again.
     */
    virtual void
    set_linear_tolerance(double /*relative*/)
    {}

    /** Norm of the external force at load factor @p load. */
    virtual double
    load_scale(double load) const = 0;

    /**
     * Reassemble the external force after the scene's loads changed (a load
     * parameter being followed). A system whose force does not come from a
     * scene has nothing to do.
     */
    virtual void
    update_external_force()
    {}
  };
} // namespace buckle
