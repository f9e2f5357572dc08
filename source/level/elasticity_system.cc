// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/level/elasticity_system.h>

#include <deal.II/base/mpi.h>

#include <cmath>

namespace buckle
{
  using namespace dealii;

  ElasticitySystem::ElasticitySystem(Problem            &problem,
                                     const MooneyRivlin &material,
                                     TimerOutput        &timer)
    : problem(problem)
    , material(material)
    , assembly(problem, material)
    , timer(timer)
  {}

  void
  ElasticitySystem::use_linear_solver(const LinearSolver::Parameters &parameters)
  {
    if (linear_solver)
      earlier_setup_seconds += linear_solver->setup_seconds();
    linear_solver     = std::make_unique<LinearSolver>(parameters, problem, material);
    solver_parameters = parameters;
    fallback_reason.clear();
    direct                        = parameters.is_direct();
    monolithic                    = LinearSolver::uses_monolithic_jacobian(parameters);
    problem.use_monolithic_matrix = monolithic;
    problem.use_block_matrix      = !monolithic && !parameters.is_matrix_free();
    problem.use_pressure_mass     = parameters.is_matrix_free();
    solver_prepared               = false;
    jacobian_ready                = false; // the matrices it needs are yet to be assembled
  }

  void
  ElasticitySystem::setup()
  {
    TimerOutput::Scope scope(timer, "setup");
    linear_solver->reset();
    residual              = problem.make_vector();
    external_force_vector = problem.make_vector();
    assembly.assemble_external_force(external_force_vector);
    external_force_norm = external_force_vector.l2_norm();
    if (!direct)
      assembly.assemble_pressure_mass(problem.pressure_mass, 1.0);
    jacobian_ready  = false;
    solver_prepared = false;
  }

  void
  ElasticitySystem::update_external_force()
  {
    TimerOutput::Scope scope(timer, "setup");
    assembly.assemble_external_force(external_force_vector);
    external_force_norm = external_force_vector.l2_norm();
  }

  void
  ElasticitySystem::release()
  {
    if (linear_solver)
      linear_solver->reset();
    solver_prepared = false;
  }

  NonlinearSystem::Evaluation
  ElasticitySystem::evaluate(const BlockVector &x, const double load, const bool with_jacobian)
  {
    TimerOutput::Scope scope(timer, with_jacobian ? "assemble Jacobian" : "assemble residual");
    const BlockVector  ghosted = problem.make_ghosted(x);
    AssemblyReport     report;
    if (!with_jacobian || solver_parameters.is_matrix_free())
      report = assembly.assemble_internal<LA::MPI::SparseMatrix>(ghosted, nullptr, residual);
    else if (monolithic)
      report = assembly.assemble_internal(ghosted, &problem.monolithic_jacobian, residual);
    else
      report = assembly.assemble_internal(ghosted, &problem.block_jacobian, residual);
    residual.add(-load, external_force_vector);
    // For a switch to the direct solver and for has_jacobian_at() (a copy
    // costs a thousandth of the assembly).
    if (with_jacobian && solver_parameters.is_matrix_free())
      linear_solver->set_state(ghosted); // instead of the assembled Jacobian
    if (with_jacobian)
      {
        last_state = x;
        last_load  = load;
      }
    jacobian_ready = with_jacobian;
    if (with_jacobian)
      solver_prepared = false; // a residual alone leaves the matrix as it was

    Evaluation e;
    e.residual_norm = residual.l2_norm();
    e.min_J         = report.min_J;
    e.admissible    = std::isfinite(e.residual_norm) && report.min_J > 0;
    return e;
  }

  unsigned int
  ElasticitySystem::solve_for_update(BlockVector &dx)
  {
    Assert(jacobian_ready, ExcMessage("solve_for_update() needs a Jacobian"));
    BlockVector rhs(residual);
    rhs *= -1.0;
    return solve_linear(rhs, dx);
  }

  unsigned int
  ElasticitySystem::solve_linear(const BlockVector &rhs, BlockVector &x)
  {
    Assert(jacobian_ready, ExcMessage("solve_linear() needs a Jacobian"));
    TimerOutput::Scope scope(timer, "linear solve");
    if (!solver_prepared)
      {
        try
          {
            linear_solver->prepare();
          }
        catch (const std::exception &e)
          {
            if (!solver_parameters.fall_back_to_direct)
              throw;
            fall_back_to_direct(std::string("the AMG could not be built (") + e.what() + ")");
            linear_solver->prepare();
          }
      }
    solver_prepared         = true;
    unsigned int iterations = linear_solver->solve(rhs, x);
    if (!linear_solver->converged() && solver_parameters.fall_back_to_direct)
      {
        fall_back_to_direct("FGMRES did not converge in " + std::to_string(iterations) +
                            " iterations");
        linear_solver->prepare();
        solver_prepared = true;
        iterations += linear_solver->solve(rhs, x);
      }
    return iterations;
  }

  void
  ElasticitySystem::fall_back_to_direct(const std::string &why)
  {
    LinearSolver::Parameters direct_solver = solver_parameters;
    direct_solver.type                     = "direct";
    direct_solver.fall_back_to_direct      = false;
    if (log)
      *log << "      linear solver: " << why << "; the direct solver from now on on this mesh"
           << std::endl;
    const BlockVector state = last_state;
    linear_solver->reset();
    use_linear_solver(direct_solver);
    fallback_reason = why;
    problem.setup_matrices();
    evaluate(state, last_load, true);
  }

  void
  ElasticitySystem::assemble_jacobian_matrix(const BlockVector &x)
  {
    if (!solver_parameters.is_matrix_free())
      {
        if (!has_jacobian_at(x)) // as after a converged Newton solve
          evaluate(x, 1.0, true);
        return;
      }
    TimerOutput::Scope scope(timer, "assemble Jacobian");
    if (!problem.use_block_matrix)
      {
        // The matrix for the rest of this mesh; the solves stay matrix-free
        // (prepare() takes the pressure mass anew).
        problem.use_block_matrix = true;
        problem.setup_matrices();
        assembly.assemble_pressure_mass(problem.pressure_mass, 1.0);
        solver_prepared = false;
      }
    BlockVector scratch = problem.make_vector();
    assembly.assemble_internal(problem.make_ghosted(x), &problem.block_jacobian, scratch);
  }

  bool
  ElasticitySystem::can_solve_with_earlier_jacobian() const
  {
    return direct && solver_prepared;
  }

  unsigned int
  ElasticitySystem::solve_with_earlier_jacobian(BlockVector &dx)
  {
    Assert(can_solve_with_earlier_jacobian(), ExcMessage("no factorised Jacobian kept"));
    TimerOutput::Scope scope(timer, "linear solve");
    BlockVector        rhs(residual);
    rhs *= -1.0;
    return linear_solver->solve(rhs, dx);
  }

  double
  ElasticitySystem::linear_setup_seconds() const
  {
    return earlier_setup_seconds + (linear_solver ? linear_solver->setup_seconds() : 0.0);
  }

  double
  ElasticitySystem::linear_tolerance() const
  {
    return direct ? 0.0 : solver_parameters.relative_tolerance;
  }

  void
  ElasticitySystem::set_linear_tolerance(const double relative)
  {
    if (linear_solver)
      linear_solver->set_relative_tolerance(relative);
  }

  bool
  ElasticitySystem::has_jacobian_at(const BlockVector &x) const
  {
    if (Utilities::MPI::min(jacobian_ready ? 1 : 0, problem.comm) == 0 ||
        last_state.size() != x.size())
      return false;
    difference = x;
    difference -= last_state;
    return difference.linfty_norm() == 0.0;
  }

  double
  ElasticitySystem::load_scale(const double load) const
  {
    return load * external_force_norm;
  }
} // namespace buckle
