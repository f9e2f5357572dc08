// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>

#include <string>
#include <vector>

namespace buckle
{
  class AxisymmetricSystem;
  class MooneyRivlin;

  /**
   * The stability of an axisymmetric state by azimuthal Fourier modes (SPEC
   * 8): for each wavenumber m = 0 ... M the second variation of Pi for the
   * perturbations (a cos m theta, c cos m theta, b sin m theta) of
   * (u_r, u_z, u_theta), with the pressure q cos m theta, on the meridian
   * mesh (Q2 a, c, b and Q1 q), the incompressibility kept. The state's
   * symmetry makes the modes independent: each is a 2D saddle-point
   * problem, analysed like the 3D one (its index from the inertia, its
   * softest eigenvalues of K v = lambda M v, M the displacement mass). The
   * index of the state on the full circle counts every m > 0 twice (the cos
   * and the sin family); on the scene's simulated domain only what that
   * domain admits (half disc: the family above, once; quarter: its even m).
   */
  class FourierStability
  {
  public:
    struct Parameters
    {
      Parameters();

      unsigned int max_wavenumber;

      /** 'Maximum wavenumber', in subsection Stability. */
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
    };

    using Mode = FourierMode;

    struct Result
    {
      std::vector<Mode> modes;                  // the admitted m of 0 ... M
      int               full_circle_index = -1; // -1 on a quarter (its odd m not analysed)
      // The simulated domain's analysis: its index, and the admitted modes'
      // eigenvalues (each as often as the domain counts it), ascending, with
      // their wavenumbers; the eigenvectors of m = 0 (axisymmetric: a state
      // of the axisymmetric system, for branch switching), the others empty.
      Stability::Result domain;
    };

    /**
     * For @p system's mesh as it is now (call again after its setup());
     * @p domain the scene's ('quarter', 'half', 'full' or 'sector', of
     * @p symmetry_order k: it admits the modes m in kZ).
     */
    FourierStability(const AxisymmetricSystem         &system,
                     const MooneyRivlin               &material,
                     const Stability::Parameters      &stability,
                     const Parameters                 &parameters,
                     const std::string                &domain,
                     const dealii::ConditionalOStream &log,
                     unsigned int                      symmetry_order = 2);

    /** Analyse every mode at the equilibrium @p x; logs one line. */
    Result
    analyse(const BlockVector &x) const;

    /** How often the simulated domain counts wavenumber @p m (0: not admitted). */
    unsigned int
    weight(unsigned int m) const;

  private:
    /** The axisymmetric state at one quadrature point. */
    struct BaseState
    {
      dealii::Tensor<4, 3> A;  // dP/dF at fixed p
      dealii::Tensor<2, 3> JH; // J F^{-T}
      double               R, JxW;
    };

    /** At every quadrature point of every cell of @p x's mesh, cell by cell. */
    std::vector<BaseState>
    base_state(const BlockVector &x) const;

    /**
     * The second variation (the saddle-point matrix, constraints applied)
     * and the displacement mass of wavenumber @p m at the state @p base, and
     * the mode's constraints (the clamp and the axis's regularity).
     */
    void
    assemble_mode(unsigned int                       m,
                  const std::vector<BaseState>      &base,
                  dealii::SparseMatrix<double>      &hessian,
                  dealii::SparseMatrix<double>      &mass,
                  dealii::AffineConstraints<double> &constraints,
                  dealii::SparsityPattern           &sparsity) const;

    /** The m = 0 eigenvector @p v (Fourier DoFs) as a state of the axisymmetric system. */
    BlockVector
    axisymmetric_mode(const std::vector<double> &v) const;

    const AxisymmetricSystem         &system;
    const MooneyRivlin               &material;
    const Stability::Parameters      &stability;
    const Parameters                 &parameters;
    const std::string                 domain;
    const unsigned int                symmetry_order;
    const dealii::ConditionalOStream &log;
    dealii::FESystem<2>               fe;
    dealii::DoFHandler<2>             dof_handler;
  };
} // namespace buckle
