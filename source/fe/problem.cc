// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/fe/problem.h>

#include <deal.II/base/function.h>
#include <deal.II/distributed/solution_transfer.h>
#include <deal.II/dofs/dof_renumbering.h>
#include <deal.II/dofs/dof_tools.h>
#include <deal.II/fe/fe_q.h>
#include <deal.II/lac/block_sparsity_pattern.h>
#include <deal.II/lac/sparsity_tools.h>
#include <deal.II/numerics/vector_tools.h>
#ifndef BUCKLE_USE_PETSC
#  include <deal.II/lac/trilinos_sparsity_pattern.h>
#endif
#include <deal.II/numerics/vector_tools.h>

#include <unistd.h>

#include <cmath>
#include <iomanip>
#include <limits>
#include <set>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  Problem::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  Problem::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Discretisation");
    section.add("Polynomial degree",
                degree,
                "2",
                Patterns::Integer(2, 4),
                "Degree k of the displacement (Qk); the pressure is Q(k-1) "
                "(Taylor-Hood).");
    section.add("Global refinements",
                global_refinements,
                "1",
                Patterns::Integer(0, 6),
                "Global refinements of the scene's coarse mesh; each one halves "
                "every element edge (8x the elements).");
    section.add("Nested iteration",
                nested_iteration,
                "true",
                Patterns::Bool(),
                "If true, the load path is followed on the coarse mesh and the "
                "converged state interpolated to each finer mesh, where Newton "
                "finishes at full load; if false, the whole path is followed on "
                "the final mesh.");
    section.add("Start from axisymmetric",
                start_from_axisymmetric,
                "false",
                Patterns::Bool(),
                "For the disc and the annulus in 3D: follow the load path in the "
                "axisymmetric model on the meridian mesh of the final resolution, "
                "revolve its solution onto the final 3D mesh and finish there by "
                "Newton at full load, instead of the load path on the coarse 3D mesh "
                "and nested iteration. Not with a deflation sweep or a fit.");
  }


  void
  Problem::Parameters::check_size(const double       coarse_cells,
                                  const std::string &scene_subsection,
                                  MPI_Comm           comm) const
  {
    const double k     = degree;
    const double cells = coarse_cells * std::pow(8.0, global_refinements);
    const double dofs  = cells * (3 * k * k * k + (k - 1) * (k - 1) * (k - 1));
    const double bytes = dofs * bytes_per_dof;

    MPI_Comm node;
    MPI_Comm_split_type(comm, MPI_COMM_TYPE_SHARED, 0, MPI_INFO_NULL, &node);
    const double ranks_on_node = Utilities::MPI::n_mpi_processes(node);
    MPI_Comm_free(&node);
    const double node_memory = double(sysconf(_SC_PHYS_PAGES)) * double(sysconf(_SC_PAGE_SIZE));
    const double job_memory  = Utilities::MPI::sum(node_memory / ranks_on_node, comm);
    // Trilinos (Epetra) counts global indices in int unless deal.II has 64-bit indices.
    const double max_dofs = sizeof(types::global_dof_index) < 8 ?
                              double(std::numeric_limits<int>::max()) :
                              double(std::numeric_limits<types::global_dof_index>::max());

    if (dofs <= max_dofs && bytes <= job_memory)
      return;
    auto count = [](const double x) {
      std::ostringstream s;
      if (x < 1e7)
        s << std::fixed << std::setprecision(0) << x;
      else
        s << std::setprecision(3) << x;
      return s.str();
    };
    std::ostringstream what;
    if (global_refinements > 0)
      what << "Discretisation/Global refinements: " << global_refinements << " refinements of the "
           << count(coarse_cells) << " coarse cells make " << count(cells) << " cells";
    else
      what << scene_subsection << ": the element sizes make a coarse mesh of " << count(cells)
           << " cells";
    what << " and at least " << count(dofs) << " DoFs";
    if (dofs > max_dofs)
      what << ", more than the " << count(max_dofs) << " that 32-bit DoF indices count";
    else
      {
        const double GiB = 1024. * 1024. * 1024.;
        what << std::setprecision(3) << ", which need at least " << bytes / GiB << " GiB ("
             << bytes_per_dof / 1000 << " kB per DoF); the job has " << job_memory / GiB
             << " GiB on " << Utilities::MPI::n_mpi_processes(comm) << " rank(s)";
      }
    throw InputError(what.str());
  }

  Problem::Problem(MPI_Comm comm, const Scene &scene, const unsigned int degree)
    : comm(comm)
    , scene(scene)
    // The level cells are kept for the geometric multigrid of the displacement block.
    , triangulation(comm,
                    Triangulation<3>::none,
                    parallel::distributed::Triangulation<3>::construct_multigrid_hierarchy)
    , fe(FE_Q<3>(degree), 3, FE_Q<3>(degree - 1), 1)
    , mapping(1)
    , dof_handler(triangulation)
  {}

  void
  Problem::make_mesh(const unsigned int refinements)
  {
    triangulation.clear();
    scene.create_reference_mesh(triangulation);
    if (refinements > 0)
      triangulation.refine_global(refinements);
  }

  void
  Problem::setup_system()
  {
    setup_dofs();
    setup_matrices();
  }

  void
  Problem::setup_dofs()
  {
    dof_handler.distribute_dofs(fe);
    const std::vector<unsigned int> block_component = {0, 0, 0, 1};
    DoFRenumbering::component_wise(dof_handler, block_component);
    dofs_per_block = DoFTools::count_dofs_per_fe_block(dof_handler, block_component);
    const types::global_dof_index n_u = dofs_per_block[0];
    const types::global_dof_index n_p = dofs_per_block[1];

    owned_dofs = dof_handler.locally_owned_dofs();
    DoFTools::extract_locally_relevant_dofs(dof_handler, relevant_dofs);
    owned_partitioning    = {owned_dofs.get_view(0, n_u), owned_dofs.get_view(n_u, n_u + n_p)};
    relevant_partitioning = {relevant_dofs.get_view(0, n_u),
                             relevant_dofs.get_view(n_u, n_u + n_p)};

    constraints.clear();
    constraints.reinit(relevant_dofs);
    DoFTools::make_hanging_node_constraints(dof_handler, constraints);
    for (const auto &condition : scene.dirichlet_conditions())
      {
        ComponentMask mask(4, false);
        for (unsigned int d = 0; d < 3; ++d)
          mask.set(d, condition.fixed_components[d]);
        VectorTools::interpolate_boundary_values(
          mapping, dof_handler, condition.id, Functions::ZeroFunction<3>(4), constraints, mask);
      }
    const std::vector<types::boundary_id> mirrors = scene.mirror_boundaries();
    if (!mirrors.empty())
      VectorTools::compute_no_normal_flux_constraints(dof_handler,
                                                      0,
                                                      std::set<types::boundary_id>(mirrors.begin(),
                                                                                   mirrors.end()),
                                                      constraints,
                                                      mapping);
    constraints.close();
  }

  void
  Problem::setup_matrices()
  {
    [[maybe_unused]] const unsigned int this_rank = Utilities::MPI::this_mpi_process(comm);
    Table<2, DoFTools::Coupling>        coupling(4, 4);
    for (unsigned int c = 0; c < 4; ++c)
      for (unsigned int d = 0; d < 4; ++d)
        coupling[c][d] = (c == 3 && d == 3) ? DoFTools::none : DoFTools::always;

    monolithic_jacobian.clear();
    block_jacobian.clear();
    pressure_mass.clear();
    if (use_monolithic_matrix)
      {
#ifdef BUCKLE_USE_PETSC
        // PETSc owns contiguous row ranges only; this numbering gives each
        // rank a range in the u block and one in the p block.
        AssertThrow(false, ExcMessage("the PETSc back end has no monolithic Jacobian"));
#else
        TrilinosWrappers::SparsityPattern sp(owned_dofs, owned_dofs, relevant_dofs, comm);
        DoFTools::make_sparsity_pattern(dof_handler, coupling, sp, constraints, false, this_rank);
        sp.compress();
        monolithic_jacobian.reinit(sp);
#endif
      }
    if (use_block_matrix)
      {
        reinit_block_matrix(block_jacobian, coupling, true);
      }
    if (use_block_matrix || use_pressure_mass)
      {
        Table<2, DoFTools::Coupling> mass_coupling(4, 4);
        for (unsigned int c = 0; c < 4; ++c)
          for (unsigned int d = 0; d < 4; ++d)
            mass_coupling[c][d] = (c == 3 && d == 3) ? DoFTools::always : DoFTools::none;
        reinit_block_matrix(pressure_mass, mass_coupling);
      }
  }

  void
  Problem::reinit_block_matrix(LA::MPI::BlockSparseMatrix         &matrix,
                               const Table<2, DoFTools::Coupling> &coupling,
                               const bool                          keep_constrained_entries) const
  {
    const unsigned int this_rank = Utilities::MPI::this_mpi_process(comm);
#ifdef BUCKLE_USE_PETSC
    BlockDynamicSparsityPattern sp(relevant_partitioning);
    DoFTools::make_sparsity_pattern(
      dof_handler, coupling, sp, constraints, keep_constrained_entries, this_rank);
    SparsityTools::distribute_sparsity_pattern(sp, owned_dofs, comm, relevant_dofs);
    matrix.reinit(owned_partitioning, sp, comm);
#else
    TrilinosWrappers::BlockSparsityPattern sp(owned_partitioning,
                                              owned_partitioning,
                                              relevant_partitioning,
                                              comm);
    DoFTools::make_sparsity_pattern(
      dof_handler, coupling, sp, constraints, keep_constrained_entries, this_rank);
    sp.compress();
    matrix.reinit(sp);
#endif
  }

  void
  Problem::refine_and_transfer(BlockVector &state)
  {
    const BlockVector                                       ghosted = make_ghosted(state);
    parallel::distributed::SolutionTransfer<3, BlockVector> transfer(dof_handler);
    triangulation.set_all_refine_flags();
    triangulation.prepare_coarsening_and_refinement();
    transfer.prepare_for_coarsening_and_refinement(ghosted);
    triangulation.execute_coarsening_and_refinement();
    setup_dofs();
    state = make_vector();
    transfer.interpolate(state);
    constraints.distribute(state);
  }

  BlockVector
  Problem::reference_state(const double p0) const
  {
    BlockVector x    = make_vector();
    x.block(p_block) = p0;
    return x;
  }

  BlockVector
  Problem::make_vector() const
  {
    return BlockVector(owned_partitioning, comm);
  }

  BlockVector
  Problem::make_ghosted(const BlockVector &owned) const
  {
    BlockVector g(owned_partitioning, relevant_partitioning, comm);
    g = owned;
    return g;
  }
} // namespace buckle
