// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/scene.h>
#include <buckle/solvers/displacement_multigrid.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/grid/manifold.h>
#include <deal.II/lac/diagonal_matrix.h>
#include <deal.II/lac/dynamic_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/multigrid/mg_tools.h>

#ifdef BUCKLE_USE_PETSC
#  include <deal.II/lac/petsc_solver.h>
#else
#  include <deal.II/lac/trilinos_solver.h>
#endif

#include <cmath>
#include <set>
#include <string>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /**
     * Whether every face of each mirror boundary in @p mirrors is normal to
     * one coordinate axis, the same for the whole boundary (MGConstrainedDoFs'
     * no-normal-flux constraints need that); on all ranks.
     */
    bool
    mirror_planes_aligned(const Triangulation<3>                &triangulation,
                          const std::vector<types::boundary_id> &mirrors,
                          types::boundary_id                    &offending)
    {
      for (const types::boundary_id id : mirrors)
        {
          int  axis    = -1;
          bool aligned = true;
          for (const auto &face : triangulation.active_face_iterators())
            if (face->at_boundary() && face->boundary_id() == id)
              {
                const Tensor<1, 3> n = face->get_manifold().normal_vector(face, face->center());
                int                face_axis = -1;
                for (unsigned int d = 0; d < 3; ++d)
                  if (std::abs(std::abs(n[d]) - n.norm()) < 1e-10 * n.norm())
                    face_axis = d;
                aligned = aligned && face_axis >= 0 && (axis < 0 || axis == face_axis);
                axis    = face_axis;
              }
          if (Utilities::MPI::min(aligned ? 1 : 0, triangulation.get_communicator()) == 0)
            {
              offending = id;
              return false;
            }
        }
      return true;
    }

    /** Throw unless mirror_planes_aligned(). */
    void
    check_mirror_planes(const Triangulation<3>                &triangulation,
                        const std::vector<types::boundary_id> &mirrors)
    {
      types::boundary_id id = 0;
      AssertThrow(mirror_planes_aligned(triangulation, mirrors, id),
                  ExcMessage("the displacement multigrid needs coordinate-aligned mirror planes "
                             "(quarter and half domains); mirror boundary " +
                             std::to_string(id) + " is not normal to a coordinate axis"));
    }
  } // namespace

  /**
   * The coarse level's solve: the assembled level operator factorised by a
   * direct solver (Trilinos: Amesos_Klu; PETSc: MUMPS); constrained rows act
   * as the identity, as on the level operator.
   */
  class DisplacementMultigrid::CoarseSolver : public MGCoarseGridBase<VectorType>
  {
  public:
    CoarseSolver(const LevelOperator             &level_operator,
                 const AffineConstraints<double> &constraints,
                 const DoFHandler<3>             &dof_handler,
                 const IndexSet                  &boundary,
                 MPI_Comm                         comm)
      : owned(dof_handler.locally_owned_mg_dofs(0))
      , boundary(boundary)
      , control(1, 0)
#ifdef BUCKLE_USE_PETSC
      , solver(control, comm)
#else
      , solver(control, TrilinosWrappers::SolverDirect::AdditionalData(false, "Amesos_Klu"))
#endif
    {
      const IndexSet relevant = DoFTools::extract_locally_relevant_level_dofs(dof_handler, 0);
      DynamicSparsityPattern pattern(relevant);
      MGTools::make_sparsity_pattern(dof_handler, pattern, 0);
      SparsityTools::distribute_sparsity_pattern(pattern, owned, comm, relevant);
      matrix.reinit(owned, owned, pattern, comm);
      level_operator.compute_matrix(matrix, constraints);
#ifndef BUCKLE_USE_PETSC
      solver.initialize(matrix);
#endif
      x.reinit(owned, comm);
      b.reinit(owned, comm);
    }

    void
    operator()(const unsigned int, VectorType &dst, const VectorType &src) const override
    {
      for (const auto i : owned)
        b(i) = boundary.is_element(i) ? 0.0 : src(i);
      b.compress(VectorOperation::insert);
#ifdef BUCKLE_USE_PETSC
      solver.solve(matrix, x, b);
#else
      solver.solve(x, b);
#endif
      for (const auto i : owned)
        dst(i) = boundary.is_element(i) ? src(i) : x(i);
    }

  private:
    IndexSet                owned;
    IndexSet                boundary;
    LA::MPI::SparseMatrix   matrix;
    mutable LA::MPI::Vector x, b;
    mutable SolverControl   control;
#ifdef BUCKLE_USE_PETSC
    mutable PETScWrappers::SparseDirectMUMPS solver;
#else
    mutable TrilinosWrappers::SolverDirect solver;
#endif
  };

  DisplacementMultigrid::DisplacementMultigrid(const Problem            &problem,
                                               const MooneyRivlin       &material,
                                               const MatrixFreeJacobian &jacobian,
                                               const Parameters         &parameters)
    : problem(problem)
    , material(material)
    , jacobian(jacobian)
    , parameters(parameters)
  {}

  DisplacementMultigrid::~DisplacementMultigrid() = default;

  bool
  DisplacementMultigrid::supports(const Problem &problem)
  {
#ifdef BUCKLE_USE_PETSC
    (void)problem;
    return false;
#else
    types::boundary_id                     id = 0;
    return problem.fe.degree == 2 && problem.triangulation.n_global_levels() > 1 &&
           mirror_planes_aligned(problem.triangulation, problem.scene.mirror_boundaries(), id);
#endif
  }

  unsigned int
  DisplacementMultigrid::n_levels() const
  {
    return problem.triangulation.n_global_levels();
  }

  void
  DisplacementMultigrid::make_level_constraints()
  {
    const DoFHandler<3> &dof_u = jacobian.displacement_dof_handler();
    check_mirror_planes(problem.triangulation, problem.scene.mirror_boundaries());
    constrained_u.initialize(dof_u);
    for (const auto &condition : problem.scene.dirichlet_conditions())
      {
        ComponentMask mask(3, false);
        for (unsigned int d = 0; d < 3; ++d)
          mask.set(d, condition.fixed_components[d]);
        if (mask.n_selected_components() > 0)
          constrained_u.make_zero_boundary_constraints(dof_u, {condition.id}, mask);
      }
    for (const types::boundary_id id : problem.scene.mirror_boundaries())
      constrained_u.make_no_normal_flux_constraints(dof_u, id, 0);
    constrained_p.initialize(jacobian.pressure_dof_handler());

    const unsigned int n = n_levels();
    level_constraints.resize(0, n - 1);
    for (unsigned int level = 0; level < n; ++level)
      {
        AffineConstraints<double> &c = level_constraints[level];
        c.clear();
        c.reinit(DoFTools::extract_locally_relevant_level_dofs(dof_u, level));
        c.add_lines(constrained_u.get_boundary_indices(level));
        c.close();
      }
  }

  void
  DisplacementMultigrid::reinit()
  {
    const DoFHandler<3> &dof_u = jacobian.displacement_dof_handler();
    const DoFHandler<3> &dof_p = jacobian.pressure_dof_handler();
    AssertThrow(dof_u.has_level_dofs(),
                ExcMessage("the displacement multigrid needs a triangulation with the "
                           "multigrid hierarchy (construct_multigrid_hierarchy)"));
    make_level_constraints();
    transfer_u.clear();
    transfer_u.initialize_constraints(constrained_u);
    transfer_u.build(dof_u);
    transfer_p.clear();
    transfer_p.initialize_constraints(constrained_p);
    transfer_p.build(dof_p);

    const unsigned int n = n_levels();
    operators.resize(0, n - 1);
    state_u.resize(0, n - 1);
    state_p.resize(0, n - 1);
    const std::vector<const DoFHandler<3> *> dof_handlers = {&dof_u, &dof_p};
    for (unsigned int level = 0; level < n; ++level)
      {
        AffineConstraints<double> no_constraints;
        no_constraints.reinit(DoFTools::extract_locally_relevant_level_dofs(dof_p, level));
        no_constraints.close();
        const std::vector<const AffineConstraints<double> *> constraints = {
          &level_constraints[level], &no_constraints};
        typename MatrixFree<3, double>::AdditionalData additional_data;
        additional_data.tasks_parallel_scheme = MatrixFree<3, double>::AdditionalData::none;
        additional_data.mapping_update_flags = update_values | update_gradients | update_JxW_values;
        additional_data.mg_level             = level;
        auto data                            = std::make_shared<MatrixFree<3, double>>();
        data->reinit(problem.mapping, dof_handlers, constraints, QGauss<1>(3), additional_data);
        operators[level].clear();
        operators[level].initialize(data, constrained_u, level, {0});
        operators[level].set_material(material, problem.scene.prestretch().displacement_gradient());
        operators[level].initialize_dof_vector(state_u[level]);
        data->initialize_dof_vector(state_p[level], 1);
      }
    level_matrices = std::make_unique<mg::Matrix<VectorType>>(operators);

    IndexSet relevant_u;
    DoFTools::extract_locally_relevant_dofs(dof_u, relevant_u);
    src_here.reinit(dof_u.locally_owned_dofs(), relevant_u, problem.comm);
    dst_here.reinit(src_here);
    multigrid.reset();
    preconditioner.reset();
  }

  void
  DisplacementMultigrid::set_state(const BlockVector &ghosted_state)
  {
    // the last state's smoothers, blocks and coarse factorisation go first
    preconditioner.reset();
    multigrid.reset();
    smoother.reset();
    column_blocks.resize(0, 0);
    coarse.reset();
    const DoFHandler<3>                   *dof[2]      = {&jacobian.displacement_dof_handler(),
                                                          &jacobian.pressure_dof_handler()};
    MGLevelObject<VectorType>             *levels[2]   = {&state_u, &state_p};
    const MGTransferMatrixFree<3, double> *transfer[2] = {&transfer_u, &transfer_p};
    const unsigned int                     n           = n_levels();
    for (unsigned int b = 0; b < 2; ++b)
      {
        IndexSet relevant;
        DoFTools::extract_locally_relevant_dofs(*dof[b], relevant);
        VectorType fine(dof[b]->locally_owned_dofs(), relevant, problem.comm);
        jacobian.to_own_numbering(ghosted_state.block(b), b, fine);
        fine.update_ghost_values();
        MGLevelObject<VectorType> interpolated(0, n - 1);
        transfer[b]->interpolate_to_mg(*dof[b], interpolated, fine);
        for (unsigned int level = 0; level < n; ++level)
          {
            (*levels[b])[level].copy_locally_owned_data_from(interpolated[level]);
            (*levels[b])[level].update_ghost_values();
          }
      }
    for (unsigned int level = 0; level < n; ++level)
      {
        operators[level].set_state(state_u[level], state_p[level]);
        if (parameters.relaxation == Relaxation::point_jacobi)
          operators[level].compute_diagonal();
      }
    setup_smoothers();
    coarse    = std::make_unique<CoarseSolver>(operators[0],
                                            level_constraints[0],
                                            *dof[0],
                                            constrained_u.get_boundary_indices(0),
                                            problem.comm);
    multigrid = std::make_unique<Multigrid<VectorType>>(
      *level_matrices, *coarse, transfer_u, *smoother, *smoother, 0, n - 1);
    preconditioner =
      std::make_unique<PreconditionMG<3, VectorType, MGTransferMatrixFree<3, double>>>(*dof[0],
                                                                                       *multigrid,
                                                                                       transfer_u);
  }

  void
  DisplacementMultigrid::setup_smoothers()
  {
    const unsigned int n = n_levels();
    if (parameters.smoother_degree == 0)
      smoother = std::make_unique<MGSmootherIdentity<VectorType>>();
    else if (parameters.relaxation == Relaxation::point_jacobi)
      {
        MGLevelObject<std::shared_ptr<DiagonalMatrix<VectorType>>> diagonals(0, n - 1);
        for (unsigned int level = 0; level < n; ++level)
          diagonals[level] = operators[level].get_matrix_diagonal_inverse();
        setup_chebyshev<PointSmoother>(diagonals);
      }
    else
      {
        column_blocks.resize(0, n - 1);
        for (unsigned int level = 0; level < n; ++level)
          column_blocks[level].reset();
        for (unsigned int level = 0; level < n; ++level)
          {
            column_blocks[level] = std::make_shared<ColumnBlockJacobi>();
            operators[level].compute_column_blocks(*column_blocks[level],
                                                   problem.mapping,
                                                   constrained_u.get_boundary_indices(level));
          }
        setup_chebyshev<ColumnSmoother>(column_blocks);
      }
  }

  template <typename SmootherType, typename PreconditionerType>
  void
  DisplacementMultigrid::setup_chebyshev(
    const MGLevelObject<std::shared_ptr<PreconditionerType>> &preconditioners)
  {
    const unsigned int                                   n = n_levels();
    MGLevelObject<typename SmootherType::AdditionalData> data(0, n - 1);
    for (unsigned int level = 0; level < n; ++level)
      {
        data[level].smoothing_range     = parameters.smoothing_range;
        data[level].degree              = parameters.smoother_degree;
        data[level].eig_cg_n_iterations = parameters.eigenvalue_iterations;
        data[level].preconditioner      = preconditioners[level];
      }
    auto relaxation = std::make_unique<mg::SmootherRelaxation<SmootherType, VectorType>>();
    relaxation->initialize(operators, data);
    smoother = std::move(relaxation);
  }

  void
  DisplacementMultigrid::vmult(LA::MPI::Vector &dst, const LA::MPI::Vector &src) const
  {
    // The problem's constrained rows are diagonal: invert them directly, and
    // keep them out of the cycle.
    jacobian.to_own_numbering(src, 0, src_here);
    const std::vector<unsigned int> &positions = jacobian.constrained_displacement_positions();
    const std::vector<double>       &diagonal  = jacobian.constrained_displacement_diagonal();
    for (const unsigned int i : positions)
      src_here.local_element(i) = 0;
    preconditioner->vmult(dst_here, src_here);
    jacobian.to_own_numbering(src, 0, src_here);
    for (unsigned int k = 0; k < positions.size(); ++k)
      dst_here.local_element(positions[k]) = src_here.local_element(positions[k]) / diagonal[k];
    jacobian.from_own_numbering(dst_here, 0, dst);
  }

  std::size_t
  DisplacementMultigrid::quadrature_data_memory() const
  {
    std::size_t bytes = 0;
    for (unsigned int level = operators.min_level(); level <= operators.max_level(); ++level)
      bytes += operators[level].quadrature_data_memory();
    return bytes;
  }

  std::size_t
  DisplacementMultigrid::smoother_memory() const
  {
    std::size_t bytes = 0;
    if (column_blocks.n_levels() > 0)
      for (unsigned int level = column_blocks.min_level(); level <= column_blocks.max_level();
           ++level)
        bytes += column_blocks[level] ? column_blocks[level]->memory_consumption() : 0;
    return bytes;
  }
} // namespace buckle
