// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric_model.h>
#include <buckle/axisymmetric_system.h>
#include <buckle/deflation_sweep.h>
#include <buckle/driver.h>
#include <buckle/elasticity_branch.h>
#include <buckle/load_parameter.h>
#include <buckle/scenes/circular_scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/utilities.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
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

  void
  Driver::declare_parameters(ParameterHandler &prm)
  {
    RunParameters::declare_parameters(prm);
    MooneyRivlin::Parameters::declare_parameters(prm);
    ElectrodeLoads::declare_parameters(prm);
    Scene::declare_parameters(prm);
    Problem::Parameters::declare_parameters(prm);
    NewtonSolver::Parameters::declare_parameters(prm);
    LoadPath::Parameters::declare_parameters(prm);
    LinearSolver::Parameters::declare_parameters(prm);
    OutputWriter::Parameters::declare_parameters(prm);
    SolutionSearch::Parameters::declare_parameters(prm);
    Stability::Parameters::declare_parameters(prm);
    FourierStability::Parameters::declare_parameters(prm);
    BranchFollower::Parameters::declare_parameters(prm);
    VoltageSeries::Parameters::declare_parameters(prm);
    ProfileFit::Parameters::declare_parameters(prm);
  }

  Driver::Driver(MPI_Comm comm, ParameterHandler &prm, std::ostream &log)
    : comm(comm)
    , prm(prm)
    , pcout(log, Utilities::MPI::this_mpi_process(comm) == 0)
    , newton(newton_parameters, pcout)
    , stability(stability_parameters, pcout)
  {
    run_parameters.parse_parameters(prm);
    material_parameters.parse_parameters(prm);
    loads.parse_parameters(prm);
    discretisation.parse_parameters(prm);
    newton_parameters.parse_parameters(prm);
    load_path_parameters.parse_parameters(prm);
    solver_parameters.parse_parameters(prm);
    output_parameters.parse_parameters(prm);
    search_parameters.parse_parameters(prm, loads);
    stability_parameters.parse_parameters(prm);
    fourier_parameters.parse_parameters(prm);
    branch_parameters.parse_parameters(prm);
    voltage_parameters.parse_parameters(prm);
    fit_parameters.parse_parameters(prm);
    scene = Scene::create(run_parameters.scene, prm, loads);
    ParameterTools::require(!search_parameters.continuation.enabled ||
                              scene->electrode_loads() != nullptr,
                            "Continuation",
                            "Enabled",
                            "the scene '" + run_parameters.scene +
                              "' has no electrode loads to follow");
    if (branch_parameters.enabled)
      {
        const bool factor = branch_parameters.parameter == "load factor";
        ParameterTools::require(factor || scene->electrode_loads() != nullptr,
                                "Branches",
                                "Parameter",
                                "the scene '" + run_parameters.scene +
                                  "' has no electrode loads; follow its 'load factor'");
        const double value =
          factor ? 1.0 : LoadParameter(branch_parameters.parameter, *scene, loads).given_value();
        ParameterTools::require(value >= branch_parameters.minimum &&
                                  value <= branch_parameters.maximum,
                                "Branches",
                                "Minimum",
                                "the starting value " + branch_parameters.parameter + " = " +
                                  std::to_string(value) +
                                  " (subsection 'Loads') lies outside [Minimum, Maximum]");
        ParameterTools::require(branch_parameters.parameter != "kappa" ||
                                  (loads.tau_n > 0 && loads.fringe_width > 0),
                                "Branches",
                                "Parameter",
                                "kappa can only be followed with a normal traction and a "
                                "fringe width (Loads: tau_n > 0, s0 > 0)");
      }
    ParameterTools::require(!voltage_parameters.enabled() ||
                              (scene->electrode_loads() != nullptr && loads.tau_n > 0),
                            "Voltage",
                            "Voltages",
                            "a voltage series needs electrode loads with a normal traction "
                            "(Loads/Normal traction > 0: the reference voltage's)");
    ParameterTools::require(!fit_parameters.enabled() ||
                              (scene->electrode_loads() != nullptr && loads.tau_n > 0 &&
                               loads.tau_t > 0 && loads.rho_g > 0),
                            "Fit",
                            "Gravity profile",
                            "a fit needs electrode loads whose rho_g, tau_n and tau_t (the "
                            "starting guesses, subsection 'Loads') are positive");
    ParameterTools::require(!search_parameters.start_from_branches || branch_parameters.enabled,
                            "Deflation",
                            "Start from branches",
                            "needs subsection 'Branches' enabled (its parameter and range)");
    if (run_parameters.model == "axisymmetric")
      check_axisymmetric();
    if (discretisation.start_from_axisymmetric)
      {
        ParameterTools::require(dynamic_cast<const CircularScene *>(scene.get()) != nullptr &&
                                  run_parameters.model == "3d",
                                "Discretisation",
                                "Start from axisymmetric",
                                "needs a circular scene (disc or annulus) in the 3d model");
        ParameterTools::require(!search_parameters.enabled() && !fit_parameters.enabled(),
                                "Discretisation",
                                "Start from axisymmetric",
                                "not with a deflation sweep, continuation or fit, which need the "
                                "load path's coarse mesh");
      }
    scene->check_resolution(discretisation.global_refinements);
    if (run_parameters.model == "3d")
      discretisation.check_size(scene->n_coarse_cells(), scene->subsection(), comm);
  }

  void
  Driver::check_axisymmetric() const
  {
    ParameterTools::require(dynamic_cast<const CircularScene *>(scene.get()) != nullptr,
                            "",
                            "Model",
                            "the axisymmetric model needs a circular scene (disc or annulus), "
                            "not '" +
                              run_parameters.scene + "'");
    const std::vector<std::pair<bool, std::string>> not_yet = {
      {search_parameters.enabled(), "Deflation/Continuation"},
      {voltage_parameters.enabled() && voltage_parameters.leave_unstable,
       "stability analysis for Voltage/Leave unstable states"},
      {fit_parameters.enabled(), "Fit"}};
    for (const auto &[on, what] : not_yet)
      ParameterTools::require(
        !on, "", "Model", "the axisymmetric model has no " + what + " yet: run it with Model = 3d");
  }

  RunSummary
  Driver::run()
  {
    Timer       wall;
    TimerOutput timer(pcout, TimerOutput::summary, TimerOutput::wall_times);
    RunSummary  summary;
    summary.scene         = run_parameters.scene;
    summary.model         = run_parameters.model;
    summary.linear_solver = solver_description();
    summary.n_ranks       = Utilities::MPI::n_mpi_processes(comm);
#ifdef BUCKLE_USE_PETSC
    summary.back_end = "PETSc";
#else
    summary.back_end = "Trilinos";
#endif

    const MooneyRivlin material(material_parameters);
    report_setup(material);
    OutputWriter writer(output_parameters, comm, run_parameters.output_directory);
    writer.start(prm);
    try
      {
        if (run_parameters.model == "axisymmetric")
          run_axisymmetric(material, writer, timer, summary);
        else
          run_3d(material, writer, timer, summary);
      }
    catch (const ConvergenceFailure &e)
      {
        summary.exit_reason = std::string("failed: ") + e.what();
        complete_summary(summary, timer, wall.wall_time());
        throw;
      }
    complete_summary(summary, timer, wall.wall_time());
    report_results(summary);
    return summary;
  }

  void
  Driver::run_axisymmetric(const MooneyRivlin &material,
                           OutputWriter       &writer,
                           TimerOutput        &timer,
                           RunSummary         &summary)
  {
    const AxisymmetricModel model(
      dynamic_cast<CircularScene &>(*scene), material, axisymmetric_setup(), newton, pcout);
    model.run(writer, timer, summary);
  }

  AxisymmetricModel::Setup
  Driver::axisymmetric_setup() const
  {
    AxisymmetricModel::Setup setup;
    setup.degree      = discretisation.degree;
    setup.refinements = discretisation.global_refinements;
    setup.load_path   = &load_path_parameters;
    setup.voltages    = &voltage_parameters;
    setup.loads       = &loads;
    setup.stability   = &stability_parameters;
    setup.fourier     = &fourier_parameters;
    setup.branches    = &branch_parameters;
    setup.newton      = &newton_parameters;
    return setup;
  }

  BlockVector
  Driver::start_from_axisymmetric(Level              &level,
                                  const MooneyRivlin &material,
                                  OutputWriter       &writer,
                                  TimerOutput        &timer,
                                  RunSummary         &summary,
                                  double             &residual) const
  {
    const AxisymmetricModel model(
      dynamic_cast<CircularScene &>(*scene), material, axisymmetric_setup(), newton, pcout);
    AxisymmetricSystem meridian(dynamic_cast<CircularScene &>(*scene),
                                material,
                                discretisation.degree,
                                timer);
    const BlockVector  axisymmetric = model.follow_load_path(meridian, writer, summary, residual);

    level.build(discretisation.global_refinements, solver_parameters);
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

  void
  Driver::run_3d(const MooneyRivlin &material,
                 OutputWriter       &writer,
                 TimerOutput        &timer,
                 RunSummary         &summary)
  {
    Level       level(comm, *scene, material, discretisation.degree, timer, pcout);
    double      residual = 0;
    BlockVector state;
    if (discretisation.start_from_axisymmetric)
      state = start_from_axisymmetric(level, material, writer, timer, summary, residual);
    else
      state = follow_load_path(level, material, writer, summary, residual);
    BlockVector first_on_path_mesh = state;
    if (!discretisation.start_from_axisymmetric)
      finish_on_final_mesh(level, state, writer, summary, residual);
    if (fit_parameters.enabled())
      fit_profiles(level, material, state, first_on_path_mesh, writer, timer, summary);
    SolutionRecorder recorder(*scene, writer, stability, timer, pcout);
    record_first_solution(level, state, residual, recorder, summary);
    if (voltage_parameters.enabled())
      run_voltage_series(level, state, writer, recorder, summary);
    if (search_parameters.enabled())
      search(level, material, state, first_on_path_mesh, recorder, writer, timer, summary);
    if (branch_parameters.enabled && !summary.branches)
      follow_branches(level, state, writer, summary);
    summary.solutions = recorder.records();
    summary.solution  = summary.solutions.front();
  }

  std::string
  Driver::solver_description() const
  {
    return run_parameters.model == "3d" ? solver_parameters.description() :
                                          "direct (UMFPACK), every rank";
  }

  unsigned int
  Driver::path_level() const
  {
    return discretisation.nested_iteration ? 0 : discretisation.global_refinements;
  }

  LinearSolver::Parameters
  Driver::path_solver() const
  {
    LinearSolver::Parameters path = solver_parameters;
    if (path_level() < discretisation.global_refinements &&
        solver_parameters.direct_on_coarse_meshes && solver_parameters.type == "iterative")
      path.type = "direct";
    return path;
  }

  void
  Driver::report_setup(const MooneyRivlin &material) const
  {
    pcout << "buckle: scene '" << run_parameters.scene << "' on "
          << Utilities::MPI::n_mpi_processes(comm) << " MPI rank(s)\n"
          << "  " << scene->description() << "\n"
          << "  material: c1 = " << material_parameters.c1 << ", c2 = " << material_parameters.c2
          << " (reference pressure " << material.reference_pressure() << ")\n";
    if (const ElectrodeLoads *electrode_loads = scene->electrode_loads())
      pcout << "  loads: " << electrode_loads->summary() << "\n";
    pcout << "  model: " << run_parameters.model << "\n  linear solver: " << solver_description()
          << "\n  output: " << run_parameters.output_directory << std::endl;
  }

  BlockVector
  Driver::follow_load_path(Level              &level,
                           const MooneyRivlin &material,
                           OutputWriter       &writer,
                           RunSummary         &summary,
                           double             &residual) const
  {
    const LinearSolver::Parameters solver = path_solver();
    level.build(path_level(), solver);
    pcout << "  " << level.description() << "\n  " << level.solver_description() << std::endl;
    summary.meshes.push_back(mesh_record(level, {}));

    const LoadPath    path(load_path_parameters, newton, pcout);
    const BlockVector reference = level.problem.reference_state(material.reference_pressure());
    BlockVector       state     = reference;
    double            last_load = 0;
    pcout << "Load path on mesh level " << path_level() << " ("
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
  Driver::finish_on_final_mesh(Level        &level,
                               BlockVector  &state,
                               OutputWriter &writer,
                               RunSummary   &summary,
                               double       &residual) const
  {
    const Level::Finish fine = level.refine_and_solve(
      state, discretisation.global_refinements, solver_parameters, newton, pcout);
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
  Driver::fit_profiles(Level              &level,
                       const MooneyRivlin &material,
                       BlockVector        &state,
                       BlockVector        &on_path_mesh,
                       OutputWriter       &writer,
                       TimerOutput        &timer,
                       RunSummary         &summary)
  {
    std::unique_ptr<Level> coarse;
    if (path_level() < level.refinements())
      {
        coarse =
          std::make_unique<Level>(comm, *scene, material, discretisation.degree, timer, pcout);
        coarse->build(path_level(), path_solver());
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
    ProfileFit         fit(fit_parameters, *scene, loads, newton, pcout);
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
    loads = result.loads;
    summary.newton_iterations += result.newton_iterations;
    summary.fit = std::move(result);
  }

  void
  Driver::record_first_solution(Level             &level,
                                const BlockVector &state,
                                const double       residual,
                                SolutionRecorder  &recorder,
                                RunSummary        &summary) const
  {
    SolutionRecord first;
    first.newton_iterations = summary.newton_iterations;
    first.residual          = residual;
    first.found_by = discretisation.nested_iteration && discretisation.global_refinements > 0 ?
                       "load path + nested iteration" :
                       "load path";
    recorder.record(level, state, first);
    if (const Function<3> *exact = scene->exact_solution())
      summary.errors =
        SolutionMeasures::errors(level.problem, level.problem.make_ghosted(state), *exact);
  }

  void
  Driver::search(Level              &level,
                 const MooneyRivlin &material,
                 const BlockVector  &first,
                 const BlockVector  &first_on_path_mesh,
                 SolutionRecorder   &recorder,
                 OutputWriter       &writer,
                 TimerOutput        &timer,
                 RunSummary         &summary)
  {
    const LinearSolver::Parameters solver = path_solver();
    SolutionSearch::Context        context{comm,
                                    prm,
                                    *scene,
                                    loads,
                                    material,
                                    discretisation.degree,
                                    path_level(),
                                    discretisation.global_refinements,
                                    solver,
                                    solver_parameters,
                                    newton_parameters,
                                    newton,
                                    run_parameters.output_directory + "/checkpoint",
                                    timer,
                                    pcout};
    context.stability = &stability_parameters;
    if (branch_parameters.enabled)
      context.branch_states = [&](Level &on, const BlockVector &x) {
        return follow_branches(on, x, writer, summary);
      };
    SolutionSearch search(search_parameters, context, level, recorder);
    summary.search = search.run(first, first_on_path_mesh);
  }

  std::vector<BlockVector>
  Driver::follow_branches(Level             &level,
                          const BlockVector &first,
                          OutputWriter      &writer,
                          RunSummary        &summary)
  {
    const bool                     factor = branch_parameters.parameter == "load factor";
    std::unique_ptr<LoadParameter> parameter;
    if (!factor)
      parameter = std::make_unique<LoadParameter>(branch_parameters.parameter, *scene, loads);
    const double          start               = factor ? 1.0 : parameter->given_value();
    Stability::Parameters analysis_parameters = stability_parameters;
    analysis_parameters.enabled               = true;
    analysis_parameters.n_eigenvalues         = std::max(2u, stability_parameters.n_eigenvalues);
    const Stability      analysis(analysis_parameters, pcout);
    ElasticityBranch     problem(level, *scene, parameter.get(), analysis, newton_parameters);
    const BranchFollower follower(branch_parameters, pcout);
    pcout << "Following branches in " << branch_parameters.parameter << " from " << start
          << " within [" << branch_parameters.minimum << ", " << branch_parameters.maximum
          << "]:" << std::endl;
    std::string table    = BranchFollower::csv_header(branch_parameters.parameter);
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
  Driver::run_voltage_series(Level             &level,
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
      return VoltageSeries::thickness(level.problem, level.problem.make_ghosted(x), *scene);
    };
    VoltageSeries series(voltage_parameters, level.system, thickness, *scene, loads, newton, pcout);
    VoltageSeries::Switch leave;
    if (voltage_parameters.leave_unstable)
      leave = [&](BlockVector &x) { return leave_unstable_state(level, x); };
    series.run(first, on_point, leave);
  }

  bool
  Driver::leave_unstable_state(Level &level, BlockVector &x) const
  {
    Stability::Parameters analysis_parameters = stability_parameters;
    analysis_parameters.enabled               = true;
    analysis_parameters.lowest                = true;
    analysis_parameters.n_eigenvalues         = std::max(2u, stability_parameters.n_eigenvalues);
    const Stability::Result analysis = Stability(analysis_parameters, pcout).analyse(level, x);
    if (analysis.index <= 0 || analysis.negative_eigenvalues == 0)
      return false;
    DeflationSweep::Parameters unlimited = search_parameters.sweep;
    unlimited.time_limit                 = 0;
    const DeflationSweep deflated(unlimited,
                                  newton_parameters.absolute_tolerance,
                                  newton_parameters.relative_tolerance,
                                  pcout);
    const auto           energy = [&](const BlockVector &y) {
      return level.system.assembler().energy(level.problem.make_ghosted(y), 1.0).total();
    };
    double      best  = energy(x);
    bool        found = false;
    BlockVector chosen;
    for (const int sign : {1, -1})
      {
        DeflationSweep::Found result{search_parameters.sweep.initial_shift, 0, 0};
        BlockVector           y;
        double                amplitude = search_parameters.unstable_mode_amplitude;
        const bool            converged = deflated.solve_along_mode(level.system,
                                                         level.problem,
                                                         {x},
                                                         search_parameters.sweep.initial_shift,
                                                         x,
                                                         analysis.modes[0],
                                                         sign,
                                                         amplitude,
                                                         y,
                                                         result);
        const double          E = converged ? energy(y) : std::numeric_limits<double>::quiet_NaN();
        pcout << "    unstable (index " << analysis.index << ", eigenvalue " << std::setprecision(4)
              << analysis.eigenvalues[0] << "): deflated Newton along " << (sign > 0 ? "+" : "-")
              << " its mode, " << result.iterations << " iterations, "
              << (converged ? "converged" : "not converged");
        if (converged)
          pcout << ", Pi " << std::setprecision(10) << E << " (the unstable state's " << energy(x)
                << ")";
        pcout << std::endl;
        if (converged && E < best)
          best = E, chosen = y, found = true;
      }
    if (found)
      x = chosen;
    return found;
  }

  void
  Driver::complete_summary(RunSummary        &summary,
                           const TimerOutput &timer,
                           const double       wall_time) const
  {
    Utilities::System::MemoryStats stats;
    Utilities::System::get_memory_stats(stats);
    summary.peak_memory_mib = Utilities::MPI::max(stats.VmHWM / 1024.0, comm);
    summary.timings         = timer.get_summary_data(TimerOutput::total_wall_time);
    summary.wall_time       = wall_time;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      summary.write_json(run_parameters.output_directory + "/summary.json");
  }

  void
  Driver::report_results(const RunSummary &summary) const
  {
    const SolutionRecord &record = summary.solution;
    pcout << std::setprecision(10) << "Results:\n"
          << "  energy Pi               = " << record.energy.total() << "\n"
          << "    strain energy         = " << record.energy.strain << "\n"
          << "    gravity potential     = " << record.energy.gravity << "\n"
          << "    traction potential    = " << record.energy.traction << "\n"
          << "  central deflection      = " << record.central_deflection << "\n"
          << "  max deflection          = " << record.max_deflection << "\n"
          << "  Newton iterations       = " << summary.newton_iterations << " (final mesh "
          << summary.fine_newton_iterations << ")\n"
          << "  final residual          = " << record.residual << "\n";
    if (summary.errors)
      pcout << "  error |u - u_h|_L2      = " << summary.errors->u_L2 << "\n"
            << "  error |u - u_h|_H1      = " << summary.errors->u_H1 << "\n"
            << "  error |p - p_h|_L2      = " << summary.errors->p_L2 << "\n";
    if (summary.solutions.size() > 1 || record.ripples >= 0)
      {
        std::vector<SolutionRecord> ranked = summary.solutions;
        std::sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) {
          return a.energy.total() < b.energy.total();
        });
        pcout << "  solutions by energy:\n"
              << "     id           Pi  central defl.  ripples  wavelength   alpha  found by\n";
        for (const auto &r : ranked)
          pcout << "  " << (r.minimum_energy ? '*' : ' ') << std::setw(4) << r.id << std::fixed
                << std::setprecision(4) << std::setw(13) << r.energy.total() << std::setw(15)
                << r.central_deflection << std::setw(9) << std::setprecision(1) << r.ripples
                << std::setw(12) << std::setprecision(2) << r.wavelength << std::setw(8)
                << std::setprecision(4) << r.shift << "  " << r.found_by << std::defaultfloat
                << "\n";
      }
    if (summary.fit)
      for (const auto &stage : summary.fit->stages)
        {
          pcout << "  fit to the " << stage.name << " profile:";
          for (const auto &e : stage.estimates)
            pcout << ' ' << e.name << " = " << std::setprecision(6) << e.value << " +- "
                  << std::setprecision(2) << e.standard_error;
          if (stage.estimates.size() == 2)
            pcout << ", correlation " << std::setprecision(3) << stage.correlation;
          pcout << " (rms residual " << std::setprecision(3) << stage.rms_residual << ", "
                << stage.evaluations << " model solves)\n";
        }
    if (!summary.voltage_series.empty())
      {
        pcout << "  voltage series (V: tau_n, D at the centre, central deflection"
              << "[, ripples][, index]):\n";
        for (const auto &v : summary.voltage_series)
          {
            pcout << "    " << std::setw(8) << v.point.voltage << ": " << std::setprecision(6)
                  << v.point.tau_n << ", " << v.point.thickness << ", "
                  << v.measures.central_deflection;
            if (v.measures.ripples >= 0)
              pcout << ", " << v.measures.ripples;
            if (v.measures.index >= 0)
              pcout << ", " << v.measures.index;
            pcout << "\n";
          }
      }
    pcout << "  DoFs                    = " << summary.n_dofs << "\n"
          << "  peak memory per rank    = " << std::setprecision(4) << summary.peak_memory_mib
          << " MiB\n"
          << "  wall time               = " << summary.wall_time << " s" << std::endl;
  }
} // namespace buckle
