#include <buckle/driver.h>
#include <buckle/deflation_sweep.h>
#include <buckle/parameter_continuation.h>
#include <buckle/solution_set.h>
#include <buckle/elasticity_system.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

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
    DeflationSweep::Parameters::declare_parameters(prm);
    ParameterContinuation::Parameters::declare_parameters(prm);
    prm.enter_subsection("Deflation");
    prm.declare_entry("Distinct tolerance",
                      "1e-3",
                      Patterns::Double(0.0),
                      "A converged state is a known solution if |u - u_i| <= this times "
                      "max(|u|, |u_i|) (Euclidean norms of the displacement); the same test "
                      "against the mirror images of the known solutions (the scene's "
                      "symmetries) reports a state as equivalent to a known one.");
    prm.declare_entry("Search on coarse mesh",
                      "true",
                      Patterns::Bool(),
                      "With nested iteration and global refinements, run the deflation "
                      "sweep and the continuation on the load path's coarse mesh, and "
                      "finish every new solution found there on the final mesh (refine, "
                      "Newton) before it is compared, recorded and written: each deflated "
                      "iteration then costs a coarse solve. False: search on the final mesh.");
    prm.declare_entry("Resume",
                      "false",
                      Patterns::Bool(),
                      "Continue a stopped sweep: the sweep journals every deflated solve "
                      "and saves every state it converges to in 'Output directory'/"
                      "checkpoint as it goes; with true (or the command-line option "
                      "--resume), a run with the same parameters ('Time limit', "
                      "'Output directory' and this entry may differ) replays that journal without solving and goes on "
                      "where it stopped, ending with the same solutions as an "
                      "uninterrupted run on the same number of ranks. The load path and "
                      "the finishing of each solution on the final mesh are computed "
                      "again; a continuation is run again in full. False, or a checkpoint "
                      "of other parameters: a new sweep (the old checkpoint is removed).");
    prm.declare_entry("Search at fringing strength",
                      "",
                      Patterns::Anything(),
                      "Empty: the sweep runs at the loads of subsection 'Loads'. A value "
                      "kappa_s: the first solution is followed (in steps of 'Continuation/"
                      "Step') to fringing strength kappa_s, the sweep runs there, and every "
                      "new solution it finds is followed back to the given kappa before it "
                      "is compared, recorded and written. For branches that are hard to reach "
                      "at the given kappa: the paper's ripples of the annulus flatten as "
                      "kappa grows, and at kappa = 0 the axisymmetric state is unstable. "
                      "Needs a normal traction and a fringe width.");
    prm.declare_entry("Deflate images",
                      "true",
                      Patterns::Bool(),
                      "Deflate the mirror images of every solution found as well, so that "
                      "the sweep does not spend iterations finding them again.");
    prm.leave_subsection();
  }

  Driver::Driver(MPI_Comm comm, ParameterHandler &prm, std::ostream &log)
    : comm(comm)
    , prm(prm)
    , pcout(log, Utilities::MPI::this_mpi_process(comm) == 0)
  {
    run_parameters.parse_parameters(prm);
    material_parameters.parse_parameters(prm);
    loads.parse_parameters(prm);
    discretisation.parse_parameters(prm);
    newton_parameters.parse_parameters(prm);
    load_path_parameters.parse_parameters(prm);
    solver_parameters.parse_parameters(prm);
    output_parameters.parse_parameters(prm);
    deflation_parameters.parse_parameters(prm);
    continuation_parameters.parse_parameters(prm);
    prm.enter_subsection("Deflation");
    distinct_tolerance = prm.get_double("Distinct tolerance");
    deflate_images     = prm.get_bool("Deflate images");
    search_on_coarse_mesh = prm.get_bool("Search on coarse mesh");
    resume                = prm.get_bool("Resume");
    if (ParameterTools::is_given(prm, "Search at fringing strength"))
      {
        search_kappa = ParameterTools::get_finite_double(prm, "Search at fringing strength",
                                                         "Deflation");
        ParameterTools::require(search_kappa >= 0, "Deflation", "Search at fringing strength",
                                "must not be negative");
        ParameterTools::require(loads.tau_n > 0 && loads.fringe_width > 0,
                                "Deflation",
                                "Search at fringing strength",
                                "kappa can only be changed with a normal traction and a "
                                "fringe width (Loads: tau_n > 0, s0 > 0)");
      }
    prm.leave_subsection();
    if (continuation_parameters.enabled)
      {
        const bool   in_kappa = continuation_parameters.parameter == "kappa";
        const double value0   = in_kappa ? loads.kappa : loads.rho_g;
        ParameterTools::require(!in_kappa || (loads.tau_n > 0 && loads.fringe_width > 0),
                                "Continuation",
                                "Parameter",
                                "kappa can only be stepped with a normal traction and a "
                                "fringe width (Loads: tau_n > 0, s0 > 0)");
        std::ostringstream range;
        range << "the starting value " << continuation_parameters.parameter << " = "
              << value0 << " (subsection 'Loads') lies outside [Minimum, Maximum] = ["
              << continuation_parameters.minimum << ", "
              << continuation_parameters.maximum << "]";
        ParameterTools::require(value0 >= continuation_parameters.minimum &&
                                  value0 <= continuation_parameters.maximum,
                                "Continuation",
                                value0 < continuation_parameters.minimum ? "Minimum"
                                                                         : "Maximum",
                                range.str());
      }
    scene = Scene::create(run_parameters.scene, prm, loads);
    scene->check_resolution(discretisation.global_refinements);
    discretisation.check_size(scene->n_coarse_cells(), scene->subsection(), comm);
  }

  namespace
  {
    // Samples along the ripple path: enough for several points per element.
    unsigned int
    ripple_samples(const Problem &)
    {
      return 720;
    }

    double
    peak_memory_mib(MPI_Comm comm)
    {
      Utilities::System::MemoryStats stats;
      Utilities::System::get_memory_stats(stats);
      return Utilities::MPI::max(stats.VmHWM / 1024.0, comm);
    }
  } // namespace

  RunSummary
  Driver::run()
  {
    Timer       wall;
    TimerOutput timer(pcout, TimerOutput::summary, TimerOutput::wall_times);
    RunSummary  summary;

    const MooneyRivlin material(material_parameters);
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    pcout << "buckle: scene '" << run_parameters.scene << "' on " << n_ranks << " MPI rank(s)\n"
          << "  " << scene->description() << "\n"
          << "  material: c1 = " << material_parameters.c1 << ", c2 = " << material_parameters.c2
          << " (reference pressure " << material.reference_pressure() << ")\n";
    if (run_parameters.scene != "box")
      pcout << "  loads: " << loads.summary() << "\n";
    pcout << "  linear solver: " << solver_parameters.description() << "\n  output: " << run_parameters.output_directory << std::endl;

    OutputWriter writer(output_parameters, comm, run_parameters.output_directory);
    writer.start(prm);

    const unsigned int final_level = discretisation.global_refinements;
    const unsigned int path_level  = discretisation.nested_iteration ? 0 : final_level;

    Problem          problem(comm, *scene, discretisation.degree);
    ElasticitySystem system(problem, material, timer);
    LinearSolver::Parameters path_solver = solver_parameters;
    if (path_level < final_level && solver_parameters.direct_on_coarse_meshes)
      path_solver.type = "direct";
    system.use_linear_solver(path_solver);
    {
      TimerOutput::Scope scope(timer, "mesh");
      problem.make_mesh(path_level);
      problem.setup_system();
    }
    system.setup();

    auto describe_mesh = [&](const unsigned int level) {
      pcout << "  mesh level " << level << ": " << problem.triangulation.n_global_active_cells()
            << " cells, " << problem.n_dofs() << " DoFs (" << problem.dofs_per_block[0]
            << " u + " << problem.dofs_per_block[1] << " p)" << std::endl;
    };
    describe_mesh(path_level);

    const NewtonSolver newton(newton_parameters, pcout);
    const LoadPath     path(load_path_parameters, newton, pcout);
    std::vector<LoadStep> steps;
    BlockVector           state     = problem.reference_state(material.reference_pressure());
    double                last_load = 0;

    pcout << "Load path on mesh level " << path_level << " (" << path_solver.type
          << " solver):" << std::endl;
    NewtonResult result;
    try
      {
        result = path.run(system,
                          problem.reference_state(material.reference_pressure()),
                          state,
                          last_load,
                          [&](const LoadStep &s) {
                            steps.push_back(s);
                            writer.write_load_path(steps);
                          });
      }
    catch (const ConvergenceFailure &)
      {
        if (last_load > 0)
          {
            pcout << "Writing the last converged state (load factor " << last_load
                  << ") as 'last-converged'." << std::endl;
            writer.write_solution(problem, problem.make_ghosted(state), "last-converged", 0);
          }
        throw;
      }
    summary.load_steps        = steps.size();
    summary.newton_iterations = result.iterations;
    summary.fine_newton_iterations = result.iterations;
    pcout << "  reached full load in " << steps.size() << " load steps, " << result.iterations
          << " Newton iterations" << std::endl;

    // Refine from the load path's mesh to the final one, solving at full
    // load on each level; false (with the reason in @p r) if Newton fails.
    unsigned int last_level_iterations = 0;
    auto finish_on_final_mesh = [&](BlockVector &x, NewtonResult &r, unsigned int &failed_level) {
      r.iterations = 0;
      for (unsigned int level = path_level + 1; level <= final_level; ++level)
        {
          {
            TimerOutput::Scope scope(timer, "mesh");
            system.release();
            system.use_linear_solver(solver_parameters);
            problem.refine_and_transfer(x);
          }
          system.setup();
          describe_mesh(level);
          pcout << "  Newton at full load on mesh level " << level << ":" << std::endl;
          const NewtonResult step = newton.solve(system, x, 1.0);
          r.iterations += step.iterations;
          r.residual  = step.residual;
          r.converged = step.converged;
          r.reason    = step.reason;
          last_level_iterations = step.iterations;
          if (!step.converged)
            {
              failed_level = level;
              return false;
            }
        }
      return true;
    };

    const bool searching = deflation_parameters.enabled || continuation_parameters.enabled;
    const bool search_on_coarse = searching && search_on_coarse_mesh && path_level < final_level;
    const BlockVector coarse_first = state;
    {
      NewtonResult fine;
      unsigned int failed_level = 0;
      if (!finish_on_final_mesh(state, fine, failed_level))
        {
          writer.write_solution(problem, problem.make_ghosted(state), "last-iterate", 0);
          throw ConvergenceFailure("Newton failed on mesh level " + std::to_string(failed_level) +
                                   " at full load: " + fine.reason);
        }
      if (path_level < final_level)
        {
          summary.newton_iterations += fine.iterations;
          summary.fine_newton_iterations = last_level_iterations;
          result.residual = fine.residual;
        }
    }

    summary.n_dofs  = problem.n_dofs();
    summary.n_cells = problem.triangulation.n_global_active_cells();

    // Measure, write and list one solution; the table is rewritten each time,
    // so a run stopped half way keeps every solution it had.
    std::vector<SolutionRecord> records;
    auto record_solution = [&](const BlockVector &x, SolutionRecord r) {
      TimerOutput::Scope scope(timer, "postprocessing and output");
      const BlockVector  g = problem.make_ghosted(x);
      r.id                 = records.size();
      r.energy             = system.assembler().energy(g, 1.0);
      r.central_deflection = SolutionMeasures::point_value(problem, g, scene->central_point(), 2);
      r.max_deflection     = SolutionMeasures::max_deflection(problem, x);
      std::vector<Point<3>> ripple_points;
      double                ripple_length;
      if (scene->ripple_path(ripple_samples(problem), ripple_points, ripple_length))
        r.ripples = SolutionMeasures::ripple_count(
          problem, g, ripple_points, ripple_length, r.wavelength);
      std::ostringstream number;
      number << std::setw(4) << std::setfill('0') << r.id;
      writer.write_solution(problem, g, "solution", r.id);
      const auto profile = SolutionMeasures::midline_profile(problem, g);
      if (profile.empty())
        pcout << "  warning: no displacement node lies on the midline (z = D0/2); "
                 "profile-" << number.str() << ".csv is empty" << std::endl;
      writer.write_profile("profile-" + number.str() + ".csv", profile);
      records.push_back(r);
      unsigned int best = 0;
      for (unsigned int i = 0; i < records.size(); ++i)
        {
          records[i].minimum_energy = false;
          if (records[i].energy.total() < records[best].energy.total())
            best = i;
        }
      records[best].minimum_energy = true;
      writer.write_solution_table(records);
      return r;
    };

    SolutionRecord first;
    first.newton_iterations = summary.newton_iterations;
    first.residual          = result.residual;
    first.found_by          = discretisation.nested_iteration && final_level > 0 ?
                                "load path + nested iteration" :
                                "load path";
    record_solution(state, first);
    if (const Function<3> *exact = scene->exact_solution())
      summary.errors = SolutionMeasures::errors(problem, problem.make_ghosted(state), *exact);

    if (searching)
      {
        // The search runs on the final mesh, or (nested) on the load path's
        // coarse mesh, each new solution there finished on the final mesh.
        std::unique_ptr<Problem>          coarse_problem;
        std::unique_ptr<ElasticitySystem> coarse_system;
        Problem *                         search_problem = &problem;
        ElasticitySystem *                search_system  = &system;
        BlockVector                       search_first   = state;
        if (search_on_coarse)
          {
            coarse_problem = std::make_unique<Problem>(comm, *scene, discretisation.degree);
            coarse_system  = std::make_unique<ElasticitySystem>(*coarse_problem, material, timer);
            coarse_system->use_linear_solver(path_solver);
            coarse_problem->make_mesh(path_level);
            coarse_problem->setup_system();
            coarse_system->setup();
            search_problem = coarse_problem.get();
            search_system  = coarse_system.get();
            search_first   = coarse_first; // a rebuilt mesh numbers its DoFs the same
            pcout << "Searching for further solutions on mesh level " << path_level
                  << "; each new one is finished on mesh level " << final_level << "."
                  << std::endl;
          }
        TimerOutput::Scope images_scope(timer, "symmetry images");
        SolutionSet search_set(*search_problem, *scene, distinct_tolerance);
        std::unique_ptr<SolutionSet> final_set;
        if (search_on_coarse)
          final_set = std::make_unique<SolutionSet>(problem, *scene, distinct_tolerance);
        for (const auto &name : search_set.symmetry_names())
          pcout << "  symmetry: " << name << std::endl;
        const std::vector<BlockVector> first_images = search_set.add(search_first, 0);
        if (search_on_coarse)
          final_set->add(state, 0);
        unsigned int n_searched = 1; // solutions on the search mesh
        // The record (table) id of each search-mesh solution; -1: not recorded.
        std::vector<int> record_of = {0};
        auto             name_of   = [&](const unsigned int search_id) {
          return record_of[search_id] >= 0 ?
                   "solution " + std::to_string(record_of[search_id]) :
                   "coarse solution " + std::to_string(search_id) + " (not recorded)";
        };
        images_scope.stop();

        // A converged state on the search mesh: report it if it is known,
        // else keep it, record it (finished on the final mesh if nested) and
        // return its images for deflation.
        auto accept = [&](const BlockVector &x, SolutionRecord r) {
          auto say = [&](const SolutionSet::Match &m, const std::string &where,
                         const std::string &who) {
            if (m.image.empty())
              pcout << "    " << where << "the same as " << who << std::endl;
            else
              pcout << "    " << where << "equivalent to " << who << " (its " << m.image
                    << " image)" << std::endl;
          };
          TimerOutput::Scope       scope(timer, "symmetry images");
          const SolutionSet::Match match = search_set.find(x);
          if (match.found)
            {
              say(match, search_on_coarse ? "on the coarse mesh " : "", name_of(match.id));
              return std::vector<BlockVector>();
            }
          const unsigned int search_id = n_searched++;
          record_of.push_back(-1);
          std::vector<BlockVector> images = search_set.add(x, search_id);
          BlockVector              y      = x;
          scope.stop();
          if (search_on_coarse)
            {
              pcout << "    new on mesh level " << path_level << " (coarse solution "
                    << search_id << "), finishing it on mesh level " << final_level << ":"
                    << std::endl;
              {
                TimerOutput::Scope scope(timer, "mesh");
                system.release();
                system.use_linear_solver(path_solver);
                problem.make_mesh(path_level);
                problem.setup_system();
              }
              system.setup();
              y = problem.make_vector();
              y = x;
              NewtonResult fine;
              unsigned int failed_level = 0;
              if (!finish_on_final_mesh(y, fine, failed_level))
                {
                  pcout << "    Newton failed on mesh level " << failed_level << " ("
                        << fine.reason << "): not recorded" << std::endl;
                  return images;
                }
              TimerOutput::Scope fine_scope(timer, "symmetry images");
              final_set->mesh_rebuilt();
              const SolutionSet::Match fine_match = final_set->find(y);
              fine_scope.stop();
              if (fine_match.found)
                {
                  say(fine_match, "on the final mesh ",
                      "solution " + std::to_string(fine_match.id));
                  return images;
                }
              r.newton_iterations += fine.iterations;
              r.residual = fine.residual;
              r.found_by += " + nested iteration";
            }
          r                    = record_solution(y, r);
          record_of[search_id] = r.id;
          if (search_on_coarse)
            {
              TimerOutput::Scope fine_scope(timer, "symmetry images");
              final_set->add(y, r.id);
            }
          pcout << "    new solution " << r.id << ": Pi = " << std::setprecision(8)
                << r.energy.total() << ", central deflection " << r.central_deflection;
          if (r.ripples >= 0)
            pcout << ", ripples " << r.ripples << ", wavelength " << std::setprecision(4)
                  << r.wavelength;
          pcout << std::endl;
          return images;
        };

        // Change kappa (or the gravity) on the search mesh; the given value
        // restores exactly the loads of subsection 'Loads'.
        const ElectrodeLoads given_loads = loads;
        auto set_load_parameter = [&](const bool kappa, const double value) {
          loads = given_loads;
          if (kappa && value != given_loads.kappa)
            loads.set_fringing_strength(value);
          else if (!kappa && value != given_loads.rho_g)
            loads.rho_g = value;
          search_system->update_external_force();
        };
        const DeflationNorm search_norm(deflation_parameters.norm, *search_problem);
        auto distance = [&search_norm](const BlockVector &a, const BlockVector &b) {
          BlockVector d = a;
          d -= b;
          return std::sqrt(search_norm.inner(d, d));
        };
        const ConditionalOStream silent(std::cout, false);
        const NewtonSolver       quiet(newton_parameters, silent);

        if (deflation_parameters.enabled)
          {
            // Optionally the sweep runs at another kappa, its solutions
            // followed back to the given one.
            const bool elsewhere = search_kappa >= 0 && search_kappa != given_loads.kappa;
            ParameterContinuation::Callbacks kappa_steps;
            kappa_steps.set_parameter = [&](const double k) { set_load_parameter(true, k); };
            kappa_steps.distance      = distance;
            ParameterContinuation::Parameters kappa_parameters = continuation_parameters;
            kappa_parameters.parameter = "kappa";
            const ParameterContinuation kappa_path(kappa_parameters, quiet, pcout);
            BlockVector                 sweep_first  = search_first;
            std::vector<BlockVector>    sweep_images = first_images;
            std::unique_ptr<SolutionSet> elsewhere_set;
            unsigned int                 n_elsewhere = 1;
            if (elsewhere)
              {
                pcout << "Following solution 0 from kappa " << given_loads.kappa
                      << " to kappa " << search_kappa << " for the sweep:" << std::endl;
                unsigned int iterations = 0;
                if (!kappa_path.follow(*search_system,
                                       sweep_first,
                                       given_loads.kappa,
                                       search_kappa,
                                       kappa_steps,
                                       iterations))
                  {
                    set_load_parameter(true, given_loads.kappa);
                    throw ConvergenceFailure("could not follow the first solution to kappa " +
                                             std::to_string(search_kappa) +
                                             " (Deflation/Search at fringing strength)");
                  }
                TimerOutput::Scope scope(timer, "symmetry images");
                elsewhere_set =
                  std::make_unique<SolutionSet>(*search_problem, *scene, distinct_tolerance);
                sweep_images = elsewhere_set->add(sweep_first, 0);
              }
            pcout << "Deflation sweep (alpha from " << deflation_parameters.initial_shift
                  << " by " << deflation_parameters.shift_ratio << " down to "
                  << deflation_parameters.minimum_shift << "):" << std::endl;
            SweepCheckpoint checkpoint(run_parameters.output_directory + "/checkpoint",
                                       prm,
                                       resume,
                                       comm,
                                       pcout.get_stream());
            const DeflationSweep sweep(deflation_parameters,
                                       newton_parameters.absolute_tolerance,
                                       newton_parameters.relative_tolerance,
                                       pcout);
            if (elsewhere)
              pcout << "  at kappa " << search_kappa << std::endl;
            sweep.run(*search_system,
                      *search_problem,
                      sweep_first,
                      deflate_images ? sweep_images : std::vector<BlockVector>(),
                      [&](const BlockVector &              x,
                          const DeflationSweep::Found &    found,
                          std::vector<BlockVector> &       also_deflate) {
                        SolutionRecord r;
                        r.newton_iterations = found.iterations;
                        r.residual          = found.residual;
                        r.found_by          = "deflation";
                        r.shift             = found.shift;
                        if (elsewhere)
                          {
                            // New at kappa_s? Then follow it to the given kappa
                            // and accept it there; it is the sweep's next base
                            // whatever it becomes there.
                            TimerOutput::Scope scope(timer, "symmetry images");
                            const SolutionSet::Match m = elsewhere_set->find(x);
                            if (m.found)
                              {
                                pcout << "    at kappa " << search_kappa << " "
                                      << (m.image.empty() ? "the same as" : "equivalent to")
                                      << " state " << m.id << " found there" << std::endl;
                                return DeflationSweep::Verdict::known;
                              }
                            const unsigned int id     = n_elsewhere++;
                            const auto         images = elsewhere_set->add(x, id);
                            scope.stop();
                            if (deflate_images)
                              also_deflate = images;
                            pcout << "    new at kappa " << search_kappa << " (state " << id
                                  << " there), following it to kappa " << given_loads.kappa
                                  << ":" << std::endl;
                            BlockVector  y          = x;
                            unsigned int iterations = 0;
                            const bool   followed   = kappa_path.follow(*search_system,
                                                                    y,
                                                                    search_kappa,
                                                                    given_loads.kappa,
                                                                    kappa_steps,
                                                                    iterations);
                            set_load_parameter(true, given_loads.kappa);
                            if (followed)
                              {
                                r.newton_iterations += iterations;
                                r.residual =
                                  search_system->evaluate(y, 1.0, false).residual_norm;
                                std::ostringstream how;
                                how << "deflation at kappa " << search_kappa
                                    << " + kappa continuation";
                                r.found_by = how.str();
                                accept(y, r);
                              }
                            set_load_parameter(true, search_kappa);
                            return DeflationSweep::Verdict::new_solution;
                          }
                        // Only a recorded solution becomes the next base; one that
                        // is new on the coarse mesh but not on the final one is
                        // still deflated (with its images).
                        const std::size_t before     = records.size();
                        const auto        new_images = accept(x, r);
                        if (deflate_images)
                          also_deflate = new_images;
                        return records.size() > before ? DeflationSweep::Verdict::new_solution :
                                                         DeflationSweep::Verdict::known;
                      },
                      &checkpoint);
            if (elsewhere)
              set_load_parameter(true, given_loads.kappa);
          }
        if (continuation_parameters.enabled)
          {
            pcout << "Continuation in " << continuation_parameters.parameter << " (steps of "
                  << continuation_parameters.step << " within [" << continuation_parameters.minimum
                  << ", " << continuation_parameters.maximum << "]):" << std::endl;
            const bool   in_kappa = continuation_parameters.parameter == "kappa";
            const double value0   = in_kappa ? given_loads.kappa : given_loads.rho_g;
            ParameterContinuation::Callbacks callbacks;
            callbacks.set_parameter = [&](const double value) {
              set_load_parameter(in_kappa, value);
            };
            callbacks.distance = distance;
            callbacks.found = [&](const BlockVector &x, const std::string &how,
                                  const unsigned int iterations, const unsigned int start) {
              SolutionRecord r;
              r.newton_iterations = iterations;
              r.found_by          = how + " from " + name_of(start);
              r.residual          = search_system->evaluate(x, 1.0, false).residual_norm;
              accept(x, r);
            };
            try
              {
                ParameterContinuation(continuation_parameters, quiet, pcout)
                  .run(*search_system, search_set.solutions(), value0, callbacks);
              }
            catch (...)
              {
                loads = given_loads;
                throw;
              }
            set_load_parameter(in_kappa, value0);
          }
      }
    summary.solutions = records;
    summary.solution  = records.front();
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
    if (records.size() > 1 || record.ripples >= 0)
      {
        std::vector<SolutionRecord> ranked = records;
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
    pcout << "  DoFs                    = " << summary.n_dofs << "\n"
          << "  peak memory per rank    = " << std::setprecision(4) << peak_memory_mib(comm)
          << " MiB\n"
          << "  wall time               = " << wall.wall_time() << " s" << std::endl;
    return summary;
  }
} // namespace buckle
