// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/parameter_tools.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/distributed/tria.h>
#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q.h>
#include <deal.II/lac/affine_constraints.h>

#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  class Scene;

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
      Parameters();

      unsigned int degree;
      unsigned int global_refinements;
      bool         nested_iteration;
      bool         start_from_axisymmetric;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);

      /**
       * Throw InputError, before anything is allocated, if the final mesh
       * (@p coarse_cells, from the scene's plan, refined global_refinements
       * times) cannot be run: more DoFs than 32-bit indices count, or more
       * memory than the job has. Both estimates are lower bounds, so only
       * hopeless runs are rejected: DoFs >= cells (3 k^3 + (k-1)^3) (the
       * Taylor-Hood nodes per cell of a large hexahedral mesh), and
       * bytes_per_dof per DoF, against the physical memory of the nodes the
       * ranks run on (each rank counts its node's memory over the ranks
       * there). The message names 'Global refinements', or the scene's
       * @p scene_subsection if the coarse mesh alone is too large.
       */
      void
      check_size(double coarse_cells, const std::string &scene_subsection, MPI_Comm comm) const;

      /**
       * The memory a DoF needs at least: the Trilinos Jacobian alone (about
       * 210 nonzeros per row of a Q2-Q1 hexahedral mesh at 8 bytes of value
       * and 4 of column index, plus its sparsity graph). Measured runs need
       * 10-18 kB per DoF (doc/findings/disc-solvers.md, prm/disc.prm).
       */
      static constexpr double bytes_per_dof = 3000;
    };

    Problem(MPI_Comm comm, const Scene &scene, unsigned int degree);

    /** Build the scene's coarse mesh, refined @p refinements times. */
    void
    make_mesh(unsigned int refinements);

    /** setup_dofs() and setup_matrices(). */
    void
    setup_system();

    /** Distribute DoFs (numbered block by block) and build the constraints. */
    void
    setup_dofs();

    /**
     * Build the sparsity patterns and matrices that use_monolithic_matrix
     * and use_block_matrix ask for (after setup_dofs()); drops the others.
     */
    void
    setup_matrices();

    /**
     * Give @p matrix the block (u, p) sparsity of the component couplings in
     * @p coupling (4 x 4) on the current mesh, constraints condensed. With
     * @p keep_constrained_entries the entries of constrained DoFs stay in the
     * pattern (as zeros), so that every node couples with all three
     * displacement components of each neighbour: ML's aggregation of nodes
     * (PDE equations = 3) needs the ghost columns of the displacement block
     * in whole, aligned nodes. Without it a node on a symmetry plane (one
     * component constrained) shifts every later ghost column by one.
     */
    void
    reinit_block_matrix(LA::MPI::BlockSparseMatrix                         &matrix,
                        const dealii::Table<2, dealii::DoFTools::Coupling> &coupling,
                        bool keep_constrained_entries = false) const;

    /**
     * Refine globally once and interpolate @p state onto the new mesh (DoFs
     * and constraints; call setup_matrices() afterwards).
     */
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

    MPI_Comm                                        comm;
    const Scene                                    &scene;
    dealii::parallel::distributed::Triangulation<3> triangulation;
    dealii::FESystem<3>                             fe;
    dealii::MappingQ<3>                             mapping;
    dealii::DoFHandler<3>                           dof_handler;

    std::vector<dealii::types::global_dof_index> dofs_per_block;
    std::vector<dealii::IndexSet>                owned_partitioning;
    std::vector<dealii::IndexSet>                relevant_partitioning;
    dealii::IndexSet                             owned_dofs;
    dealii::IndexSet                             relevant_dofs;
    dealii::AffineConstraints<double>            constraints;

    /**
     * Which matrices setup_system() builds: the monolithic Jacobian (the
     * Trilinos direct solvers; not with PETSc) and/or the block Jacobian with
     * the pressure mass matrix (block preconditioner, PETSc direct solver),
     * and/or the pressure mass matrix alone (the matrix-free solver).
     */
    bool                       use_monolithic_matrix = true;
    bool                       use_block_matrix      = false;
    bool                       use_pressure_mass     = false;
    LA::MPI::SparseMatrix      monolithic_jacobian;
    LA::MPI::BlockSparseMatrix block_jacobian;
    LA::MPI::BlockSparseMatrix pressure_mass;

    /** Index of the u block and the p block. */
    static constexpr unsigned int u_block = 0;
    static constexpr unsigned int p_block = 1;
  };
} // namespace buckle
