// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/branches/load_parameter_branch.h>
#include <buckle/level/level.h>
#include <buckle/stability/stability.h>

namespace buckle
{
  class Scene;

  /**
   * The finite element equations of one Level as a problem for the
   * BranchFollower (the load parameter and dF/dlambda: LoadParameterBranch):
   * the arclength's inner product (mean square displacement), the stability
   * of a state, its measures, and a mode's azimuthal wavenumber.
   */
  class ElasticityBranch : public LoadParameterBranch
  {
  public:
    /** @p parameter: the load parameter followed, or nullptr for the load factor. */
    ElasticityBranch(Level                          &level,
                     const Scene                    &scene,
                     const LoadParameter            *parameter,
                     const Stability                &stability,
                     const NewtonSolver::Parameters &newton);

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

  private:
    Level           &level;
    const Scene     &scene;
    const Stability &analysis;
  };
} // namespace buckle
