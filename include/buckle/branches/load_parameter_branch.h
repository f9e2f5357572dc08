// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/branches/branch_follower.h>
#include <buckle/fe/load_parameter.h>
#include <buckle/fe/newton_solver.h>

#include <functional>

namespace buckle
{
  /**
   * What the branch problems of the BranchFollower share, whatever the
   * model: a NonlinearSystem whose loads one LoadParameter turns (or the load
   * factor), dF/dlambda (the loads are dead and linear in each parameter, so
   * it is one difference of external forces, computed once) and the
   * corrector's residual tolerance. A subclass adds the inner product, the
   * stability and the measures of its model.
   */
  class LoadParameterBranch : public BranchFollower::Problem
  {
  public:
    /**
     * @p parameter: the load parameter followed, or nullptr for the load
     * factor; @p external_force: the system's external force at load factor
     * 1 with the loads as they are.
     */
    LoadParameterBranch(NonlinearSystem                    &system,
                        const LoadParameter                *parameter,
                        const NewtonSolver::Parameters     &newton,
                        const std::function<BlockVector()> &external_force);

    NonlinearSystem &
    system() override
    {
      return equations;
    }
    void
    set_parameter(double lambda) override;
    NonlinearSystem::Evaluation
    evaluate(const BlockVector &u, bool with_jacobian) override;
    void
    parameter_derivative(const BlockVector &x, BlockVector &dF) override;
    double
    tolerance() const override;

  protected:
    /** The load factor the system is evaluated at (1 with a load parameter). */
    double
    load_factor() const
    {
      return parameter ? 1.0 : current;
    }

  private:
    NonlinearSystem                &equations;
    const LoadParameter            *parameter;
    const NewtonSolver::Parameters &newton;
    double                          current;    // the parameter's value (or the load factor)
    BlockVector                     derivative; // dF/dlambda
  };
} // namespace buckle
