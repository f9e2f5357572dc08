// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/material.h>
#include <buckle/fe/problem.h>
#include <buckle/solvers/displacement_level_operator.h>
#include <buckle/solvers/matrix_free_operator.h>

#include <deal.II/base/mg_level_object.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/multigrid/mg_base.h>
#include <deal.II/multigrid/mg_constrained_dofs.h>
#include <deal.II/multigrid/mg_matrix.h>
#include <deal.II/multigrid/mg_smoother.h>
#include <deal.II/multigrid/mg_tools.h>
#include <deal.II/multigrid/mg_transfer_matrix_free.h>
#include <deal.II/multigrid/multigrid.h>

#include <cstddef>
#include <memory>

namespace buckle
{
  /**
   * One geometric multigrid V-cycle for the displacement block A of the
   * Jacobian (the (u, u) block, at the state set_state() was given), on the
   * levels of the problem's globally refined mesh: matrix-free level
   * operators (DisplacementLevelOperator) with the state interpolated to
   * each level, Chebyshev smoothing around column block Jacobi (the DoFs through
   * the thickness together) or point Jacobi, and a direct solve
   * of the assembled operator on the coarse mesh. The level hierarchy lives on
   * the DoFHandlers of a MatrixFreeJacobian (so the triangulation must keep
   * the multigrid hierarchy, as Problem's does), whose numbering vmult()
   * converts through. The Dirichlet conditions and the mirror planes
   * (coordinate-aligned only) are the level constraints. It neither solves
   * A nor knows the pressure block.
   */
  class DisplacementMultigrid
  {
  public:
    /** What the Chebyshev polynomial is built around. */
    enum class Relaxation
    {
      /** The level operator's diagonal. */
      point_jacobi,
      /** Its blocks of the DoFs through the thickness (ColumnBlockJacobi). */
      column_jacobi
    };

    struct Parameters
    {
      Relaxation relaxation = Relaxation::column_jacobi;
      /** The Chebyshev polynomial's degree (0: no smoothing, the coarse correction only). */
      unsigned int smoother_degree = 4;
      /** The range [lambda_max / smoothing_range, lambda_max] the smoother damps. */
      double smoothing_range = 15.;
      /** CG iterations estimating lambda_max on each level. */
      unsigned int eigenvalue_iterations = 12;
    };

    using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;

    /** @p jacobian must live as long as this object and be reinit() on the same mesh. */
    DisplacementMultigrid(const Problem            &problem,
                          const MooneyRivlin       &material,
                          const MatrixFreeJacobian &jacobian,
                          const Parameters         &parameters);

    ~DisplacementMultigrid();

    /**
     * Whether it can run on @p problem's current mesh: polynomial degree 2,
     * at least one level above the coarse mesh, coordinate-aligned mirror
     * planes, the Trilinos back end. Collective.
     */
    static bool
    supports(const Problem &problem);

    /**
     * The level DoFs, constraints and MatrixFree objects on the current mesh
     * (after the jacobian's reinit()). Throws ExcMessage for mirror planes
     * that are not coordinate planes.
     */
    void
    reinit();

    /**
     * Linearise the levels at @p ghosted_state (a problem vector with its
     * locally relevant entries): interpolation to each level, tangents,
     * diagonals, smoothers, the coarse matrix and its factorisation.
     */
    void
    set_state(const BlockVector &ghosted_state);

    /** dst = one V-cycle applied to src (owned u-block vectors of the problem). */
    void
    vmult(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const;

    /** The number of levels (the coarse mesh is level 0). */
    unsigned int
    n_levels() const;

    /** Bytes of the levels' quadrature-point data. */
    std::size_t
    quadrature_data_memory() const;

    /** Bytes of the column smoother's inverted blocks (0 for point Jacobi). */
    std::size_t
    smoother_memory() const;

  private:
    using LevelOperator = DisplacementLevelOperator;
    using PointSmoother = dealii::PreconditionChebyshev<LevelOperator, VectorType>;
    using ColumnSmoother =
      dealii::PreconditionChebyshev<LevelOperator, VectorType, ColumnBlockJacobi>;

    void
    make_level_constraints();

    void
    setup_smoothers();

    /** Chebyshev around @p preconditioners (one a level) on every level. */
    template <typename SmootherType, typename PreconditionerType>
    void
    setup_chebyshev(
      const dealii::MGLevelObject<std::shared_ptr<PreconditionerType>> &preconditioners);

    class CoarseSolver;

    const Problem            &problem;
    const MooneyRivlin       &material;
    const MatrixFreeJacobian &jacobian;
    Parameters                parameters;

    dealii::MGConstrainedDoFs                                 constrained_u;
    dealii::MGConstrainedDoFs                                 constrained_p;
    dealii::MGLevelObject<dealii::AffineConstraints<double>>  level_constraints;
    dealii::MGLevelObject<LevelOperator>                      operators;
    dealii::MGLevelObject<VectorType>                         state_u;
    dealii::MGLevelObject<VectorType>                         state_p;
    dealii::MGTransferMatrixFree<3, double>                   transfer_u;
    dealii::MGTransferMatrixFree<3, double>                   transfer_p;
    std::unique_ptr<dealii::MGSmootherBase<VectorType>>       smoother;
    dealii::MGLevelObject<std::shared_ptr<ColumnBlockJacobi>> column_blocks;
    std::unique_ptr<dealii::mg::Matrix<VectorType>>           level_matrices;
    std::unique_ptr<CoarseSolver>                             coarse;
    std::unique_ptr<dealii::Multigrid<VectorType>>            multigrid;
    std::unique_ptr<dealii::PreconditionMG<3, VectorType, dealii::MGTransferMatrixFree<3, double>>>
      preconditioner;

    mutable VectorType src_here;
    mutable VectorType dst_here;
  };
} // namespace buckle
