// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric/axisymmetric_run.h>
#include <buckle/axisymmetric/axisymmetric_system.h>
#include <buckle/branches/elasticity_branch.h>
#include <buckle/fe/load_parameter.h>
#include <buckle/scenes/circular_scene.h>
#include <buckle/studies/leave_unstable_state.h>
#include <buckle/three_d/three_d_run.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <memory>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** The summary's record of @p level's mesh, with its Newton @p steps and linear solver. */
    RunSummary::Mesh
    mesh_record(const Level &level, const std::vector<NewtonStep> &steps)
    {
      return {level.refinements(),
              level.problem.n_dofs(),
              level.problem.triangulation.n_global_active_cells(),
              steps,
              level.linear_solver().parameters.description(),
              level.linear_solver().reason,
              level.system.fallback()};
    }
  } // namespace

  ThreeDRun::ThreeDRun(Configuration &config, const RunContext &context)
    : comm(context.comm)
    , prm(config.prm)
    , pcout(context.log)
    , config(config)
    , scene(config.scene())
    , newton(context.newton)
    , stability(config.stability, context.log)
  {}

  void
  ThreeDRun::run(const MooneyRivlin &material,
                 OutputWriter       &writer,
                 TimerOutput        &timer,
                 RunSummary         &summary)
  {
    if (const CircularScene *circular = scene.circular())
      {
        summary.domain           = circular->domain_label();
        summary.full_disc_factor = 2 * M_PI / circular->sector_angle();
      }
    Level       level(comm, scene, material, config.discretisation.degree, timer, pcout);
    double      residual = 0;
    BlockVector state;
    if (config.discretisation.start_from_axisymmetric)
      state = start_from_axisymmetric(level, material, writer, timer, summary, residual);
    else
      state = follow_load_path(level, material, writer, summary, residual);
    BlockVector first_on_path_mesh = state;
    if (!config.discretisation.start_from_axisymmetric)
      finish_on_final_mesh(level, state, writer, summary, residual);
    if (config.fit.enabled())
      fit_profiles(level, material, state, first_on_path_mesh, writer, timer, summary);
    SolutionRecorder recorder(scene, writer, stability, timer, pcout);
    record_first_solution(level, state, residual, recorder, summary);
    if (config.voltage.enabled())
      run_voltage_series(level, state, writer, recorder, summary);
    if (config.search.enabled())
      search(level, material, state, first_on_path_mesh, recorder, writer, timer, summary);
    if (config.branches.enabled && !summary.branches)
      follow_branches(level, state, writer, summary);
    summary.solutions = recorder.records();
    summary.solution  = summary.solutions.front();
  }

  BlockVector
  ThreeDRun::start_from_axisymmetric(Level              &level,
                                     const MooneyRivlin &material,
                                     OutputWriter       &writer,
                                     TimerOutput        &timer,
                                     RunSummary         &summary,
                                     double             &residual) const
  {
    const FourierStability::Parameters unused;
    const AxisymmetricRun model(*scene.circular(), material, config, unused, newton, pcout);
    AxisymmetricSystem meridian(*scene.circular(), material, config.discretisation.degree, timer);
    const BlockVector  axisymmetric = model.follow_load_path(meridian, writer, summary, residual);

    level.build(config.discretisation.global_refinements, config.linear_solver);
    pcout << "Start from the axisymmetric solution, revolved onto " << level.description() << ":"
          << std::endl;
    BlockVector state = level.problem.make_vector();
    {
      TimerOutput::Scope scope(timer, "revolve axisymmetric state");
      VectorTools::interpolate(level.problem.mapping,
                               level.problem.dof_handler,
                               *meridian.revolved(axisymmetric),
                               state);
      level.problem.constraints.distribute(state);
    }
    pcout << "  " << level.solver_description() << std::endl;
    const NewtonResult result = newton.solve(level.system, state, 1.0);
    summary.meshes.push_back(mesh_record(level, result.steps));
    if (!result.converged)
      {
        writer.write_solution(level.problem, level.problem.make_ghosted(state), "last-iterate", 0);
        throw ConvergenceFailure("Newton failed on the final mesh from the axisymmetric start: " +
                                 result.reason);
      }
    summary.newton_iterations += result.iterations;
    summary.fine_newton_iterations = result.iterations;
    summary.n_dofs                 = level.problem.n_dofs();
    summary.n_cells                = level.problem.triangulation.n_global_active_cells();
    residual                       = result.residual;
    return state;
  }

  BlockVector
  ThreeDRun::follow_load_path(Level              &level,
                              const MooneyRivlin &material,
                              OutputWriter       &writer,
                              RunSummary         &summary,
                              double             &residual) const
  {
    const LinearSolver::Parameters solver = config.path_solver();
    level.build(config.path_level(), solver);
    pcout << "  " << level.description() << "\n  " << level.solver_description() << std::endl;
    summary.meshes.push_back(mesh_record(level, {}));

    const LoadPath    path(config.load_path, newton, pcout);
    const BlockVector reference =
      level.problem.reference_state(scene.prestretch().pressure(material));
    BlockVector state     = reference;
    double      last_load = 0;
    pcout << "Load path on mesh level " << config.path_level() << " ("
          << level.linear_solver().parameters.type << " solver):" << std::endl;
    NewtonResult result;
    try
      {
        result = path.run(level.system, reference, state, last_load, [&](const LoadStep &s) {
          summary.load_path.push_back(s);
          writer.write_load_path(summary.load_path);
        });
      }
    catch (const ConvergenceFailure &)
      {
        if (last_load > 0)
          {
            pcout << "Writing the last converged state (load factor " << last_load
                  << ") as 'last-converged'." << std::endl;
            writer.write_solution(level.problem,
                                  level.problem.make_ghosted(state),
                                  "last-converged",
                                  0);
          }
        throw;
      }
    summary.meshes.back().fallback = level.system.fallback();
    summary.load_steps             = summary.load_path.size();
    summary.newton_iterations      = result.iterations;
    summary.fine_newton_iterations = result.iterations;
    residual                       = result.residual;
    pcout << "  reached full load in " << summary.load_steps << " load steps, " << result.iterations
          << " Newton iterations" << std::endl;
    return state;
  }

  void
  ThreeDRun::finish_on_final_mesh(Level        &level,
                                  BlockVector  &state,
                                  OutputWriter &writer,
                                  RunSummary   &summary,
                                  double       &residual) const
  {
    const Level::Finish fine = level.refine_and_solve(
      state, config.discretisation.global_refinements, config.linear_solver, newton, pcout);
    for (const auto &m : fine.meshes)
      summary.meshes.push_back({m.level,
                                m.n_dofs,
                                m.n_cells,
                                m.newton.steps,
                                m.linear_solver,
                                m.solver_reason,
                                m.fallback});
    if (!fine.converged)
      {
        writer.write_solution(level.problem, level.problem.make_ghosted(state), "last-iterate", 0);
        throw ConvergenceFailure("Newton failed on mesh level " +
                                 std::to_string(fine.failed_level) +
                                 " at full load: " + fine.reason);
      }
    if (!fine.meshes.empty())
      {
        summary.newton_iterations += fine.iterations;
        summary.fine_newton_iterations = fine.last_level_iterations;
        residual                       = fine.residual;
      }
    summary.n_dofs  = level.problem.n_dofs();
    summary.n_cells = level.problem.triangulation.n_global_active_cells();
  }

  void
  ThreeDRun::fit_profiles(Level              &level,
                          const MooneyRivlin &material,
                          BlockVector        &state,
                          BlockVector        &on_path_mesh,
                          OutputWriter       &writer,
                          TimerOutput        &timer,
                          RunSummary         &summary)
  {
    std::unique_ptr<Level> coarse;
    if (config.path_level() < level.refinements())
      {
        coarse = std::make_unique<Level>(
          comm, scene, material, config.discretisation.degree, timer, pcout);
        coarse->build(config.path_level(), config.path_solver());
      }
    std::ostringstream iterates;
    iterates << "stage,mesh_level,iteration,model_solves,rms_residual,values\n";
    const auto on_iterate = [&](const ProfileFit::Iterate &it) {
      iterates << it.stage << ',' << it.mesh_level << ',' << it.iteration << ',' << it.evaluations
               << ',' << std::setprecision(10) << it.rms_residual << ',';
      for (unsigned int k = 0; k < it.values.size(); ++k)
        iterates << (k ? ";" : "") << it.values[k];
      iterates << '\n';
      writer.write_file("fit.csv", iterates.str());
    };
    ProfileFit         fit(config.fit, scene, config.loads, newton, pcout);
    ProfileFit::Result result = fit.run(coarse.get(), on_path_mesh, level, state, on_iterate);
    std::ostringstream profiles;
    profiles << "stage,position,stretched_position,measured,model\n" << std::setprecision(10);
    for (const auto &stage : result.stages)
      for (unsigned int i = 0; i < stage.data.position.size(); ++i)
        profiles << stage.name << ',' << stage.data.position[i] << ','
                 << result.stretch * stage.data.position[i] << ',' << stage.data.deflection[i]
                 << ',' << stage.model[i] << '\n';
    writer.write_file("fit_profiles.csv", profiles.str());
    pcout << "Fitted: " << result.loads.summary() << ", stretch factor " << result.stretch
          << std::endl;
    for (const auto &stage : result.stages)
      for (const auto &e : stage.estimates)
        pcout << "  " << e.name << " = " << std::setprecision(6) << e.value << " +- "
              << std::setprecision(2) << e.standard_error << " (" << stage.name
              << " profile, rms residual " << std::setprecision(3) << stage.rms_residual << ")"
              << std::endl;
    config.loads = result.loads;
    summary.newton_iterations += result.newton_iterations;
    summary.fit = std::move(result);
  }

  void
  ThreeDRun::record_first_solution(Level             &level,
                                   const BlockVector &state,
                                   const double       residual,
                                   SolutionRecorder  &recorder,
                                   RunSummary        &summary) const
  {
    SolutionRecord first;
    first.newton_iterations = summary.newton_iterations;
    first.residual          = residual;
    first.found_by =
      config.discretisation.nested_iteration && config.discretisation.global_refinements > 0 ?
        "load path + nested iteration" :
        "load path";
    recorder.record(level, state, first);
    if (const Function<3> *exact = scene.exact_solution())
      summary.errors =
        SolutionMeasures::errors(level.problem, level.problem.make_ghosted(state), *exact);
  }

  void
  ThreeDRun::search(Level              &level,
                    const MooneyRivlin &material,
                    const BlockVector  &first,
                    const BlockVector  &first_on_path_mesh,
                    SolutionRecorder   &recorder,
                    OutputWriter       &writer,
                    TimerOutput        &timer,
                    RunSummary         &summary)
  {
    const LinearSolver::Parameters solver = config.path_solver();
    SolutionSearch::Context        search_context{comm,
                                           prm,
                                           scene,
                                           config.loads,
                                           material,
                                           config.discretisation.degree,
                                           config.path_level(),
                                           config.discretisation.global_refinements,
                                           solver,
                                           config.linear_solver,
                                           config.newton,
                                           newton,
                                           config.run.output_directory + "/checkpoint",
                                           timer,
                                           pcout};
    search_context.stability = &config.stability;
    if (config.branches.enabled)
      search_context.branch_states = [&](Level &on, const BlockVector &x) {
        return follow_branches(on, x, writer, summary);
      };
    SolutionSearch search(config.search, search_context, level, recorder);
    summary.search = search.run(first, first_on_path_mesh);
  }

  std::vector<BlockVector>
  ThreeDRun::follow_branches(Level             &level,
                             const BlockVector &first,
                             OutputWriter      &writer,
                             RunSummary        &summary)
  {
    const bool                     factor = config.branches.parameter == "load factor";
    std::unique_ptr<LoadParameter> parameter;
    if (!factor)
      parameter = std::make_unique<LoadParameter>(config.branches.parameter, scene, config.loads);
    const double          start               = factor ? 1.0 : parameter->given_value();
    Stability::Parameters analysis_parameters = config.stability;
    analysis_parameters.enabled               = true;
    analysis_parameters.n_eigenvalues         = std::max(2u, config.stability.n_eigenvalues);
    const Stability      analysis(analysis_parameters, pcout);
    ElasticityBranch     problem(level, scene, parameter.get(), analysis, config.newton);
    const BranchFollower follower(config.branches, pcout);
    pcout << "Following branches in " << config.branches.parameter << " from " << start
          << " within [" << config.branches.minimum << ", " << config.branches.maximum
          << "]:" << std::endl;
    std::string table    = BranchFollower::csv_header(config.branches.parameter);
    const auto  on_point = [&](const BranchFollower::Point &p, const BlockVector &) {
      table += BranchFollower::csv_row(p);
      writer.write_file("branches.csv", table);
    };
    BranchFollower::Result result = follower.run(problem, first, start, on_point);
    unsigned int           k      = 0;
    for (const auto &p : result.special_points)
      if (p.type == "bifurcation" && p.mode.size() > 0)
        {
          writer.write_solution(
            level.problem, level.problem.make_ghosted(p.mode), "critical-mode", k, false);
          writer.write_solution(
            level.problem, level.problem.make_ghosted(p.state), "critical-state", k++, false);
        }
    if (parameter)
      parameter->set(start, level.system);
    std::vector<BlockVector> states;
    for (const auto &c : result.crossings)
      states.push_back(c.state);
    summary.branches = std::move(result);
    return states;
  }

  void
  ThreeDRun::run_voltage_series(Level             &level,
                                const BlockVector &first,
                                OutputWriter      &writer,
                                SolutionRecorder  &recorder,
                                RunSummary        &summary)
  {
    std::string table    = VoltageSeries::csv_header();
    const auto  on_point = [&](const VoltageSeries::Point &p, const BlockVector &x) {
      Stability::Result stable;
      SolutionRecord    r = recorder.measure(level, x, SolutionRecord(), stable);
      r.id                = summary.voltage_series.size();
      r.newton_iterations = p.newton_iterations;
      std::ostringstream by;
      by << "voltage " << p.voltage;
      r.found_by = by.str();
      summary.voltage_series.push_back({p, r});
      std::ostringstream number;
      number << std::setw(4) << std::setfill('0') << r.id;
      const BlockVector g = level.problem.make_ghosted(x);
      writer.write_solution(level.problem, g, "voltage", r.id, false);
      writer.write_profile("profile-voltage-" + number.str() + ".csv",
                           SolutionMeasures::midline_profile(level.problem, g));
      table += VoltageSeries::csv_row(p, r);
      writer.write_file("voltage_series.csv", table);
      pcout << VoltageSeries::describe(p, r) << std::endl;
    };
    const auto thickness = [&](const BlockVector &x) {
      return SolutionMeasures::thickness(level.problem, level.problem.make_ghosted(x));
    };
    VoltageSeries series(
      config.voltage, level.system, thickness, scene, config.loads, newton, pcout);
    VoltageSeries::Switch leave;
    if (config.voltage.leave_unstable)
      leave = [&](BlockVector &x) {
        return leave_unstable_state(level,
                                    x,
                                    config.stability,
                                    config.search,
                                    config.newton.absolute_tolerance,
                                    config.newton.relative_tolerance,
                                    pcout);
      };
    series.run(first, on_point, leave);
  }

} // namespace buckle
