// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/axisymmetric/fourier_stability.h>
#include <buckle/branches/load_parameter_branch.h>

namespace buckle
{
  class AxisymmetricSystem;
  class CircularScene;

  /**
   * The axisymmetric model as a problem for the BranchFollower: the
   * axisymmetric branch followed in a load parameter, its stability by
   * Fourier modes, so that the follower locates where the first
   * non-axisymmetric mode turns unstable (the onset of ripples) and names
   * its wavenumber. Its states carry no 3D mode, so no branch can be
   * switched onto from it. The load parameter and dF/dlambda:
   * LoadParameterBranch.
   */
  class AxisymmetricBranch : public LoadParameterBranch
  {
  public:
    /** @p parameter: the load parameter followed, or nullptr for the load factor. */
    AxisymmetricBranch(AxisymmetricSystem             &system,
                       const CircularScene            &scene,
                       const LoadParameter            *parameter,
                       const FourierStability         &stability,
                       const NewtonSolver::Parameters &newton);

    double
    inner(const BlockVector &a, const BlockVector &b) const override;
    /** The simulated domain's index and eigenvalues, with their wavenumbers. */
    Stability::Result
    stability(const BlockVector &x) override;
    BranchFollower::Measures
    measure(const BlockVector &x) override;
    /** The circumference of the scene's ripple circle over @p wavenumber. */
    double
    wavelength(double wavenumber) const override;

  private:
    AxisymmetricSystem     &meridian;
    const CircularScene    &scene;
    const FourierStability &analysis;
  };
} // namespace buckle
