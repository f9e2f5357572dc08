// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/branch_follower.h>
#include <buckle/level.h>
#include <buckle/load_parameter.h>
#include <buckle/stability.h>

namespace buckle
{
  class Scene;

  /**
   * The finite element equations of one Level as a problem for the
   * BranchFollower: the load parameter (through LoadParameter, so the
   * scene's loads change), dF/dlambda (the loads are dead and linear in each
   * parameter, so it is one difference of external forces, computed once),
   * the arclength's inner product (mean square displacement), the stability
   * of a state, its measures, and a mode's azimuthal wavenumber.
   */
  class ElasticityBranch : public BranchFollower::Problem
  {
  public:
    /** @p parameter: the load parameter followed, or nullptr for the load factor. */
    ElasticityBranch(Level                          &level,
                     const Scene                    &scene,
                     const LoadParameter            *parameter,
                     const Stability                &stability,
                     const NewtonSolver::Parameters &newton);

    NonlinearSystem &
    system() override
    {
      return level.system;
    }
    void
    set_parameter(double lambda) override;
    NonlinearSystem::Evaluation
    evaluate(const BlockVector &u, bool with_jacobian) override;
    void
    parameter_derivative(const BlockVector &x, BlockVector &dF) override;
    double
    inner(const BlockVector &a, const BlockVector &b) const override;
    Stability::Result
    stability(const BlockVector &x) override;
    BranchFollower::Measures
    measure(const BlockVector &x) override;
    /**
     * For a scene that counts ripples along a circle (the annulus): the
     * mode's u_z along it, counted over the full circle, and the paper's
     * wavelength (circumference over wavenumber).
     */
    std::pair<double, double>
    wavenumber(const BlockVector &mode) override;
    double
    tolerance() const override;

  private:
    Level                          &level;
    const Scene                    &scene;
    const LoadParameter            *parameter;
    const Stability                &analysis;
    const NewtonSolver::Parameters &newton;
    double                          current;    // the parameter's value (or the load factor)
    BlockVector                     derivative; // dF/dlambda
  };
} // namespace buckle
