// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/fe/assembler.h>
#include <buckle/fe/nonlinear_system.h>
#include <buckle/fe/solution_measures.h>

#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/grid/tria.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/sparse_direct.h>
#include <deal.II/lac/sparse_matrix.h>
#include <deal.II/lac/sparsity_pattern.h>
#include <deal.II/lac/vector.h>

#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  class CircularScene;
  class MooneyRivlin;

  /**
   * The axisymmetric model of a circular scene (SPEC 8): Taylor-Hood
   * (Qk (u_r, u_z), Q(k-1) p) on the meridian mesh (R, Z), the deformation
   * gradient in the (r, z, theta) basis with the hoop stretch 1 + u_r/R, the
   * volume weight 2 pi R, u_r = 0 on the axis and u = 0 at the clamp; the
   * scene's loads at the points (R, 0, Z). Its energy is that of the full
   * disc. The problem is small, so every rank holds all of it (vectors on
   * MPI_COMM_SELF) and solves it with a sparse direct factorisation
   * (UMFPACK); it is Newton's NonlinearSystem like the 3D one. It must not
   * depend on the 3D Problem.
   */
  class AxisymmetricSystem : public NonlinearSystem
  {
  public:
    AxisymmetricSystem(const CircularScene &scene,
                       const MooneyRivlin  &material,
                       unsigned int         degree,
                       dealii::TimerOutput &timer);

    /** Build the meridian mesh refined @p refinements times, the DoFs and the external force. */
    void
    setup(unsigned int refinements);

    Evaluation
    evaluate(const BlockVector &x, double load, bool with_jacobian) override;

    unsigned int
    solve_for_update(BlockVector &dx) override;

    unsigned int
    solve_linear(const BlockVector &rhs, BlockVector &x) override;

    double
    load_scale(double load) const override;

    void
    update_external_force() override;

    /** The external force at load factor 1, as a state vector. */
    BlockVector
    external_force_vector() const;

    /** u = 0 and the stress-free pressure @p p0. */
    BlockVector
    reference_state(double p0) const;

    /** The parts of Pi (of the full disc) at @p x and load factor @p load. */
    EnergyParts
    energy(const BlockVector &x, double load) const;

    /** Component @p component (0 u_r, 1 u_z, 2 p) at the meridian point (R, Z). */
    double
    point_value(const BlockVector &x, double R, double Z, unsigned int component) const;

    /** The deformed distance between the top and bottom faces on the axis. */
    double
    thickness(const BlockVector &x) const;

    /** The nodal u_z of largest magnitude, with its sign. */
    double
    max_deflection(const BlockVector &x) const;

    /**
     * The mid-surface Z = D0/2 at every node of the mesh's radial faces
     * (and, for degree 2, the midpoints between them): the mounted radius
     * r = lambda_p R and the deformed point (r + u_r, 0, D0/2 + u_z).
     */
    std::vector<ProfilePoint>
    midline_profile(const BlockVector &x) const;

    /**
     * The state @p x revolved about the axis, as a function of the 3D point:
     * (u_x, u_y, u_z, p) = (u_r cos theta, u_r sin theta, u_z, p) at
     * (R cos theta, R sin theta, Z); points off the meridian rectangle by
     * round-off are moved onto it. It holds a copy of @p x (and refers to
     * this system's mesh).
     */
    std::unique_ptr<dealii::Function<3>>
    revolved(const BlockVector &x) const;

    /** The meridian solution (u_r, u_z, p, region) as VTU text. */
    std::string
    vtu(const BlockVector &x) const;

    dealii::types::global_dof_index
    n_dofs() const
    {
      return dof_handler.n_dofs();
    }

    unsigned int
    n_cells() const
    {
      return triangulation.n_active_cells();
    }

    /** The displacement's polynomial degree. */
    unsigned int
    degree() const
    {
      return fe.degree;
    }

    const dealii::Triangulation<2> &
    mesh() const
    {
      return triangulation;
    }

    /** The DoFs of (u_r, u_z, p), numbered u first, then p. */
    const dealii::DoFHandler<2> &
    dofs() const
    {
      return dof_handler;
    }

    /** The Jacobian of the last evaluate() with one (constraints applied). */
    const dealii::SparseMatrix<double> &
    jacobian_matrix() const
    {
      return jacobian;
    }

    /** @p x as one vector in the numbering of dofs(). */
    dealii::Vector<double>
    serial(const BlockVector &x) const;

    /** The inverse of serial(): @p v into @p x (reinitialised if its layout differs). */
    void
    from_serial(const dealii::Vector<double> &v, BlockVector &x) const;

    /**
     * F in the (r, z, theta) x (R, Z, Theta) basis of the displacement
     * (u_r, u_z) @p u from the prestretched state with meridian gradient
     * @p grad_u at the reference radius @p R: diag(lambda_p, lambda_p^-2,
     * lambda_p) plus the gradient of u, its hoop part u_r / R.
     */
    dealii::Tensor<2, 3>
    deformation_gradient(const dealii::Tensor<1, 2> &u,
                         const dealii::Tensor<2, 2> &grad_u,
                         double                      R) const;

  private:
    /** Residual (and with @p jacobian the Jacobian) of the internal forces at @p x. */
    double
    assemble(const dealii::Vector<double> &x, bool jacobian);

    void
    assemble_external_force();

    const CircularScene &scene;
    const MooneyRivlin  &material;
    dealii::TimerOutput &timer;

    dealii::Triangulation<2>          triangulation;
    dealii::FESystem<2>               fe;
    dealii::DoFHandler<2>             dof_handler;
    dealii::AffineConstraints<double> constraints;
    std::vector<dealii::IndexSet>     partitioning; // u, p: all on this rank
    dealii::SparsityPattern           sparsity;
    dealii::SparseMatrix<double>      jacobian;
    dealii::SparseDirectUMFPACK       factorisation;
    dealii::Vector<double>            residual;
    dealii::Vector<double>            external_force;
    double                            external_force_norm = 0;
    bool                              jacobian_ready      = false;
    bool                              factorised          = false;
  };
} // namespace buckle
