#pragma once

#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_block_sparse_matrix.h>
#include <deal.II/lac/trilinos_parallel_block_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <memory>
#include <vector>

namespace buckle
{
  class Scene;

  /** The linear algebra back end. */
  namespace LA = dealii::TrilinosWrappers;
  using BlockVector = LA::MPI::BlockVector;

  /**
   * The discrete problem on one mesh: the Taylor-Hood space (Qk displacement,
   * Q(k-1) pressure, block 0 and block 1), its parallel partitioning, the
   * Dirichlet constraints of the scene, and the matrices the linear solvers
   * need. Does not assemble or solve; it owns the storage both use.
   */
  class Problem
  {
  public:
    struct Parameters
    {
      unsigned int degree             = 2;
      unsigned int global_refinements = 1;
      bool         nested_iteration   = true;

      static void
      declare_parameters(dealii::ParameterHandler &prm);
      void
      parse_parameters(dealii::ParameterHandler &prm);
    };

    Problem(MPI_Comm comm, const Scene &scene, unsigned int degree);

    /** Build the scene's coarse mesh, refined @p refinements times. */
    void
    make_mesh(unsigned int refinements);

    /** Distribute DoFs and build constraints, sparsity patterns and matrices. */
    void
    setup_system();

    /** Refine globally once and interpolate @p state onto the new mesh. */
    void
    refine_and_transfer(BlockVector &state);

    /** u = 0 and the stress-free pressure @p p0. */
    BlockVector
    reference_state(double p0) const;

    /** An owned vector (block 0 u, block 1 p), zero. */
    BlockVector
    make_vector() const;

    /** A ghosted copy of @p owned, for evaluation on locally relevant cells. */
    BlockVector
    make_ghosted(const BlockVector &owned) const;

    dealii::types::global_dof_index
    n_dofs() const
    {
      return dof_handler.n_dofs();
    }

    MPI_Comm                                      comm;
    const Scene &                                 scene;
    dealii::parallel::distributed::Triangulation<3> triangulation;
    dealii::FESystem<3>                           fe;
    dealii::MappingQ<3>                           mapping;
    dealii::DoFHandler<3>                         dof_handler;

    std::vector<dealii::types::global_dof_index> dofs_per_block;
    std::vector<dealii::IndexSet>                owned_partitioning;
    std::vector<dealii::IndexSet>                relevant_partitioning;
    dealii::IndexSet                             owned_dofs;
    dealii::IndexSet                             relevant_dofs;
    dealii::AffineConstraints<double>            constraints;

    /**
     * Which matrices setup_system() builds: the monolithic Jacobian (direct
     * solvers) and/or the block Jacobian with the pressure mass matrix (block
     * preconditioner).
     */
    bool                       use_monolithic_matrix = true;
    bool                       use_block_matrix      = false;
    LA::SparseMatrix           monolithic_jacobian;
    LA::BlockSparseMatrix      block_jacobian;
    LA::BlockSparseMatrix      pressure_mass;

    /** Index of the u block and the p block. */
    static constexpr unsigned int u_block = 0;
    static constexpr unsigned int p_block = 1;
  };
} // namespace buckle
