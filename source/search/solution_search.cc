// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/search/solution_search.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  SolutionSearch::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  SolutionSearch::Parameters::add_parameters(ParameterHandler &prm)
  {
    {
      ParameterTools::Section section(prm, "Deflation");
      sweep.add_parameters(section);
      section.add("Distinct tolerance",
                  distinct_tolerance,
                  "1e-3",
                  Patterns::Double(0.0),
                  "A converged state is a known solution if |u - u_i| <= this times "
                  "max(|u|, |u_i|) (Euclidean norms of the displacement); the same test "
                  "against the mirror images of the known solutions (the scene's "
                  "symmetries) reports a state as equivalent to a known one.");
      section.add("Search on coarse mesh",
                  search_on_coarse_mesh,
                  "true",
                  Patterns::Bool(),
                  "With nested iteration and global refinements, run the deflation "
                  "sweep and the continuation on the load path's coarse mesh, and "
                  "finish every new solution found there on the final mesh (refine, "
                  "Newton) before it is compared, recorded and written: each deflated "
                  "iteration then costs a coarse solve. False: search on the final mesh.");
      section.add(
        "Resume",
        resume,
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
      section.add("Search at fringing strength",
                  search_kappa_entry,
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
      add_start_parameters(section);
    }
    continuation.add_parameters(prm);
  }

  void
  SolutionSearch::Parameters::add_start_parameters(ParameterTools::Section &section)
  {
    section.add("Start from branches",
                start_from_branches,
                "false",
                Patterns::Bool(),
                "Before the sweep, follow the branches of the first solution on the "
                "search mesh (subsection 'Branches', which must be enabled: its "
                "parameter, range and switching), keep every state where a switched "
                "branch passes the given loads as a solution (found by 'branch "
                "switching'), and run the alpha schedule from each new one in turn "
                "before the first solution's, deflating all known ones: the sweep "
                "spends its iterations near the branches that bifurcate from the "
                "first solution's unstable directions. The branches followed are "
                "those the run reports (branches.csv). Also with the sweep off "
                "('Enabled' false): the branches' states are then all that is kept.");
    section.add("Start from unstable modes",
                unstable_mode_starts,
                "0",
                Patterns::Integer(0),
                "Before the sweep (and after 'Start from branches'), this many of the "
                "first solution's most unstable modes (its lowest eigenpairs, "
                "subsection 'Stability', on the search mesh): deflated Newton (at the "
                "initial shift, deflating all "
                "known solutions) from the first solution plus and minus 'Unstable mode "
                "amplitude' times each; every new state is kept as a solution (found by "
                "'unstable mode') and the alpha schedule runs from it in turn. These "
                "are the branches that leave the first solution along its unstable "
                "directions, taken at the given loads. 0: none. Not counted in 'Time "
                "limit'. Also with the sweep off ('Enabled' false).");
    section.add("Unstable mode rounds",
                unstable_mode_rounds,
                "1",
                Patterns::Integer(1),
                "Rounds of 'Start from unstable modes': 1, from the first solution "
                "only; k, also from every unstable solution the round before found "
                "(its own most unstable modes, as many as it has up to 'Start from "
                "unstable modes'; found by 'unstable mode, round k'): the branches out "
                "of the new solutions' unstable directions, where the first solution "
                "is deeply unstable.");
    section.add("Unstable mode amplitude",
                unstable_mode_amplitude,
                "1",
                Patterns::Double(0.0),
                "Size, in the deflation norm (with 'Normalise norm': a root-mean-square "
                "displacement in D0), of the step along an unstable mode for 'Start "
                "from unstable modes'. A start from which deflated Newton takes no "
                "step (its residual above 'Residual cap', or the sheet inverted "
                "somewhere) is tried again at half the size, up to three times.");
    section.add("Deflate images",
                deflate_images,
                "true",
                Patterns::Bool(),
                "Deflate the mirror images of every solution found as well, so that "
                "the sweep does not spend iterations finding them again.");
  }

  void
  SolutionSearch::Parameters::check()
  {
    sweep.check();
    if (search_kappa_entry.given())
      {
        search_kappa = search_kappa_entry.value();
        ParameterTools::require(search_kappa >= 0,
                                "Deflation",
                                "Search at fringing strength",
                                "must not be negative");
      }
    ParameterTools::require(!start_from_branches || search_kappa < 0,
                            "Deflation",
                            "Start from branches",
                            "the branches reach the given loads: not with 'Search at "
                            "fringing strength'");
    continuation.check();
  }

  SolutionSearch::SolutionSearch(const Parameters &parameters,
                                 const Context    &context,
                                 Level            &final_level,
                                 SolutionRecorder &recorder)
    : parameters(parameters)
    , context(context)
    , final(final_level)
    , recorder(recorder)
    , on_coarse_mesh(parameters.search_on_coarse_mesh && context.path_level < context.final_level)
    , silent(std::cout, false)
  {}

  SolutionSearch::Statistics
  SolutionSearch::run(const BlockVector &first, const BlockVector &first_on_path_mesh)
  {
    const ConditionalOStream &log          = context.log;
    BlockVector               search_first = first;
    if (on_coarse_mesh)
      {
        coarse = std::make_unique<Level>(
          context.comm, context.scene, context.material, context.degree, context.timer, log);
        coarse->build(context.path_level, context.path_solver);
        search       = coarse.get();
        search_first = first_on_path_mesh; // a rebuilt mesh numbers its DoFs the same
        log << "Searching for further solutions on mesh level " << context.path_level
            << "; each new one is finished on mesh level " << context.final_level << "."
            << std::endl;
      }
    else
      search = &final;

    TimerOutput::Scope images_scope(context.timer, "symmetry images");
    search_set =
      std::make_unique<SolutionSet>(search->problem, context.scene, parameters.distinct_tolerance);
    if (on_coarse_mesh)
      final_set =
        std::make_unique<SolutionSet>(final.problem, context.scene, parameters.distinct_tolerance);
    for (const auto &name : search_set->symmetry_names())
      log << "  symmetry: " << name << std::endl;
    const std::vector<BlockVector> first_images = search_set->add(search_first, 0);
    if (on_coarse_mesh)
      final_set->add(first, 0);
    record_of = {0};
    images_scope.stop();

    search_norm = std::make_unique<DeflationNorm>(parameters.sweep.norm, search->problem);
    quiet       = std::make_unique<NewtonSolver>(context.newton_parameters, silent);
    kappa       = std::make_unique<LoadParameter>("kappa", context.scene, context.given_loads);
    std::vector<BlockVector> known = first_images, starts;
    if (parameters.start_from_branches && context.branch_states)
      starts = branch_starts(search_first, known);
    if (parameters.unstable_mode_starts > 0 && context.stability)
      mode_starts(search_first, known, starts);
    if (parameters.sweep.enabled)
      sweep(search_first, known, starts);
    if (parameters.continuation.enabled)
      continuation();
    return statistics;
  }

  std::string
  SolutionSearch::name_of(const unsigned int search_id) const
  {
    return record_of[search_id] >= 0 ?
             "solution " + std::to_string(record_of[search_id]) :
             "coarse solution " + std::to_string(search_id) + " (not recorded)";
  }

  void
  SolutionSearch::say_known(const SolutionSet::Match &m,
                            const std::string        &where,
                            const std::string        &who)
  {
    if (m.image.empty())
      {
        ++statistics.same;
        context.log << "    " << where << "the same as " << who << std::endl;
      }
    else
      {
        ++statistics.equivalent;
        context.log << "    " << where << "equivalent to " << who << " (its " << m.image
                    << " image)" << std::endl;
      }
  }

  double
  SolutionSearch::distance(const BlockVector &a, const BlockVector &b) const
  {
    BlockVector d = a;
    d -= b;
    return std::sqrt(search_norm->inner(d, d));
  }

  bool
  SolutionSearch::finish_on_final_level(BlockVector &y, SolutionRecord &r)
  {
    const BlockVector x = y;
    final.build(context.path_level, context.path_solver);
    y                        = final.problem.make_vector();
    y                        = x;
    const Level::Finish fine = final.refine_and_solve(
      y, context.final_level, context.final_solver, context.newton, context.log);
    if (!fine.converged)
      {
        ++statistics.not_finished;
        context.log << "    Newton failed on mesh level " << fine.failed_level << " ("
                    << fine.reason << "): not recorded" << std::endl;
        return false;
      }
    TimerOutput::Scope scope(context.timer, "symmetry images");
    final_set->mesh_rebuilt();
    const SolutionSet::Match match = final_set->find(y);
    scope.stop();
    if (match.found)
      {
        say_known(match, "on the final mesh ", "solution " + std::to_string(match.id));
        return false;
      }
    r.newton_iterations += fine.iterations;
    r.residual = fine.residual;
    r.found_by += " + nested iteration";
    return true;
  }

  std::vector<BlockVector>
  SolutionSearch::accept(const BlockVector &x, SolutionRecord r)
  {
    const ConditionalOStream &log = context.log;
    TimerOutput::Scope        scope(context.timer, "symmetry images");
    const SolutionSet::Match  match = search_set->find(x);
    if (match.found)
      {
        say_known(match, on_coarse_mesh ? "on the coarse mesh " : "", name_of(match.id));
        return std::vector<BlockVector>();
      }
    const unsigned int search_id = n_searched++;
    record_of.push_back(-1);
    std::vector<BlockVector> images = search_set->add(x, search_id);
    BlockVector              y      = x;
    scope.stop();
    if (on_coarse_mesh)
      {
        log << "    new on mesh level " << context.path_level << " (coarse solution " << search_id
            << "), finishing it on mesh level " << context.final_level << ":" << std::endl;
        if (!finish_on_final_level(y, r))
          return images;
      }
    r                    = recorder.record(final, y, r);
    record_of[search_id] = r.id;
    if (on_coarse_mesh)
      {
        TimerOutput::Scope fine_scope(context.timer, "symmetry images");
        final_set->add(y, r.id);
      }
    log << "    new solution " << r.id << ": Pi = " << std::setprecision(8) << r.energy.total()
        << ", central deflection " << r.central_deflection;
    if (r.ripples >= 0)
      log << ", ripples " << r.ripples << ", wavelength " << std::setprecision(4) << r.wavelength;
    log << std::endl;
    return images;
  }

  bool
  SolutionSearch::accept_start(const BlockVector        &x,
                               SolutionRecord            r,
                               std::vector<BlockVector> &known)
  {
    const std::size_t  before          = recorder.records().size();
    const unsigned int searched_before = n_searched;
    const auto         images          = accept(x, r);
    if (n_searched > searched_before) // new on the search mesh
      {
        known.push_back(x);
        known.insert(known.end(), images.begin(), images.end());
      }
    return recorder.records().size() > before;
  }

  std::vector<BlockVector>
  SolutionSearch::branch_starts(const BlockVector &first, std::vector<BlockVector> &known)
  {
    context.log << "Following the branches of the first solution on mesh level "
                << (on_coarse_mesh ? context.path_level : context.final_level)
                << " for the sweep's starts:" << std::endl;
    const std::vector<BlockVector> states = context.branch_states(*search, first);
    std::vector<BlockVector>       starts;
    unsigned int                   n = 0;
    for (const auto &x : states)
      {
        context.log << "  the state of branch crossing " << n++ << ":" << std::endl;
        SolutionRecord r;
        r.found_by = "branch switching";
        if (accept_start(x, r, known))
          starts.push_back(x);
      }
    context.log << "  " << starts.size() << " new solution(s) from " << states.size()
                << " branch state(s)" << std::endl;
    return starts;
  }

  void
  SolutionSearch::mode_starts(const BlockVector        &first,
                              std::vector<BlockVector> &known,
                              std::vector<BlockVector> &starts)
  {
    // Round k starts from the solutions round k - 1 found (the first: the
    // first solution); those recorded as stable (index 0, on the final
    // mesh) have no unstable mode and are not analysed again.
    std::vector<BlockVector> from     = {first};
    std::vector<int>         index_of = {-1};
    for (unsigned int round = 1; round <= parameters.unstable_mode_rounds && !from.empty(); ++round)
      {
        const std::size_t before = starts.size(), records_before = recorder.records().size();
        for (unsigned int k = 0; k < from.size(); ++k)
          {
            const std::string name = round == 1 ? std::string("the first solution") :
                                                  "new solution " + std::to_string(k + 1) +
                                                    " of round " + std::to_string(round - 1);
            if (index_of[k] == 0)
              {
                context.log << "Not starting from " << name << ": it is stable (index 0)"
                            << std::endl;
                continue;
              }
            context.log << "Starting from the unstable modes of " << name << " on mesh level "
                        << (on_coarse_mesh ? context.path_level : context.final_level) << ":"
                        << std::endl;
            modes_of(from[k], round, known, starts);
          }
        // Each start this round added is one new record, in the same order.
        from.assign(starts.begin() + before, starts.end());
        index_of.clear();
        for (std::size_t j = records_before; j < recorder.records().size(); ++j)
          index_of.push_back(recorder.records()[j].index);
        index_of.resize(from.size(), -1);
      }
  }

  void
  SolutionSearch::modes_of(const BlockVector        &x0,
                           const unsigned int        round,
                           std::vector<BlockVector> &known,
                           std::vector<BlockVector> &starts)
  {
    const ConditionalOStream &log = context.log;
    // The most unstable modes: the lowest eigenpairs.
    Stability::Parameters analysis_parameters = *context.stability;
    analysis_parameters.enabled               = true;
    analysis_parameters.lowest                = true;
    analysis_parameters.n_eigenvalues         = parameters.unstable_mode_starts;
    const Stability::Result analysis = Stability(analysis_parameters, log).analyse(*search, x0);
    const unsigned int      n =
      std::min<unsigned int>(parameters.unstable_mode_starts, analysis.negative_eigenvalues);
    if (n == 0)
      {
        log << "  no unstable mode computed (index " << analysis.index << ")" << std::endl;
        return;
      }
    DeflationSweep::Parameters unlimited = parameters.sweep;
    unlimited.time_limit                 = 0; // not part of the sweep's time
    const DeflationSweep deflated(unlimited,
                                  context.newton_parameters.absolute_tolerance,
                                  context.newton_parameters.relative_tolerance,
                                  log);
    const std::size_t    before = starts.size();
    for (unsigned int j = 0; j < n; ++j)
      for (const int sign : {1, -1})
        {
          std::vector<BlockVector> deflate = known;
          deflate.push_back(x0);
          DeflationSweep::Found found{parameters.sweep.initial_shift, 0, 0};
          BlockVector           x;
          double                amplitude = parameters.unstable_mode_amplitude;
          const bool            converged = deflated.solve_along_mode(search->system,
                                                           search->problem,
                                                           deflate,
                                                           parameters.sweep.initial_shift,
                                                           x0,
                                                           analysis.modes[j],
                                                           sign,
                                                           amplitude,
                                                           x,
                                                           found);
          log << "  mode " << j << " (eigenvalue " << std::setprecision(4)
              << analysis.eigenvalues[j] << "), " << (sign > 0 ? "+" : "-") << ", amplitude "
              << amplitude << ": " << found.iterations << " iterations, "
              << (converged ? "converged" : "not converged") << std::endl;
          if (!converged)
            continue;
          SolutionRecord r;
          r.newton_iterations = found.iterations;
          r.residual          = found.residual;
          r.found_by = "unstable mode" + (round > 1 ? ", round " + std::to_string(round) : "");
          r.shift    = found.shift;
          if (accept_start(x, r, known))
            starts.push_back(x);
        }
    log << "  " << starts.size() - before << " new solution(s) from " << 2 * n
        << " unstable-mode starts" << std::endl;
  }

  void
  SolutionSearch::sweep(const BlockVector              &first,
                        const std::vector<BlockVector> &known,
                        const std::vector<BlockVector> &starts)
  {
    const ConditionalOStream &log    = context.log;
    const double              kappa0 = context.given_loads.kappa;
    // Optionally the sweep runs at another kappa, its solutions followed back.
    const bool elsewhere       = parameters.search_kappa >= 0 && parameters.search_kappa != kappa0;
    kappa_parameters           = parameters.continuation;
    kappa_parameters.parameter = "kappa";
    BlockVector              sweep_first  = first;
    std::vector<BlockVector> sweep_images = known;
    if (elsewhere)
      {
        log << "Following solution 0 from kappa " << kappa0 << " to kappa "
            << parameters.search_kappa << " for the sweep:" << std::endl;
        unsigned int iterations = 0;
        if (!ParameterContinuation(kappa_parameters, *quiet, log)
               .follow(search->system,
                       sweep_first,
                       kappa0,
                       parameters.search_kappa,
                       kappa_callbacks(),
                       iterations))
          {
            kappa->set(kappa0, search->system);
            throw ConvergenceFailure("could not follow the first solution to kappa " +
                                     std::to_string(parameters.search_kappa) +
                                     " (Deflation/Search at fringing strength)");
          }
        TimerOutput::Scope scope(context.timer, "symmetry images");
        elsewhere_set = std::make_unique<SolutionSet>(search->problem,
                                                      context.scene,
                                                      parameters.distinct_tolerance);
        sweep_images  = elsewhere_set->add(sweep_first, 0);
      }
    const DeflationSweep::Parameters &p = parameters.sweep;
    log << "Deflation sweep (alpha from " << p.initial_shift << " by " << p.shift_ratio
        << " down to " << p.minimum_shift << "):" << std::endl;
    SweepCheckpoint checkpoint(
      context.checkpoint_directory, context.prm, parameters.resume, context.comm, log.get_stream());
    const DeflationSweep deflation_sweep(p,
                                         context.newton_parameters.absolute_tolerance,
                                         context.newton_parameters.relative_tolerance,
                                         log);
    if (elsewhere)
      log << "  at kappa " << parameters.search_kappa << std::endl;
    statistics.sweep = deflation_sweep.run(
      search->system,
      search->problem,
      sweep_first,
      parameters.deflate_images ? sweep_images : std::vector<BlockVector>(),
      [&](const BlockVector           &x,
          const DeflationSweep::Found &found,
          std::vector<BlockVector>    &also_deflate) {
        SolutionRecord r;
        r.newton_iterations = found.iterations;
        r.residual          = found.residual;
        r.found_by          = "deflation";
        r.shift             = found.shift;
        if (elsewhere)
          return classify_elsewhere(x, r, also_deflate);
        // Only a recorded solution becomes the next base; one that is new on
        // the coarse mesh but not on the final one is still deflated (with
        // its images).
        const std::size_t before     = recorder.records().size();
        const auto        new_images = accept(x, r);
        if (parameters.deflate_images)
          also_deflate = new_images;
        return recorder.records().size() > before ? DeflationSweep::Verdict::new_solution :
                                                    DeflationSweep::Verdict::known;
      },
      &checkpoint,
      starts);
    if (elsewhere)
      kappa->set(kappa0, search->system);
  }

  ParameterContinuation::Callbacks
  SolutionSearch::kappa_callbacks()
  {
    ParameterContinuation::Callbacks steps;
    steps.set_parameter = [this](const double k) { kappa->set(k, search->system); };
    steps.distance = [this](const BlockVector &a, const BlockVector &b) { return distance(a, b); };
    return steps;
  }

  DeflationSweep::Verdict
  SolutionSearch::classify_elsewhere(const BlockVector        &x,
                                     SolutionRecord            r,
                                     std::vector<BlockVector> &also_deflate)
  {
    const ConditionalOStream &log     = context.log;
    const double              kappa0  = context.given_loads.kappa;
    const double              kappa_s = parameters.search_kappa;
    TimerOutput::Scope        scope(context.timer, "symmetry images");
    const SolutionSet::Match  m = elsewhere_set->find(x);
    if (m.found)
      {
        log << "    at kappa " << kappa_s << " "
            << (m.image.empty() ? "the same as" : "equivalent to") << " state " << m.id
            << " found there" << std::endl;
        return DeflationSweep::Verdict::known;
      }
    // New at kappa_s: follow it to the given kappa and accept it there; it is
    // the sweep's next base whatever it becomes there.
    const unsigned int id     = n_elsewhere++;
    const auto         images = elsewhere_set->add(x, id);
    scope.stop();
    if (parameters.deflate_images)
      also_deflate = images;
    log << "    new at kappa " << kappa_s << " (state " << id << " there), following it to kappa "
        << kappa0 << ":" << std::endl;
    BlockVector  y          = x;
    unsigned int iterations = 0;
    const bool   followed =
      ParameterContinuation(kappa_parameters, *quiet, log)
        .follow(search->system, y, kappa_s, kappa0, kappa_callbacks(), iterations);
    kappa->set(kappa0, search->system);
    if (followed)
      {
        r.newton_iterations += iterations;
        r.residual = search->system.evaluate(y, 1.0, false).residual_norm;
        std::ostringstream how;
        how << "deflation at kappa " << kappa_s << " + kappa continuation";
        r.found_by = how.str();
        accept(y, r);
      }
    kappa->set(kappa_s, search->system);
    return DeflationSweep::Verdict::new_solution;
  }

  void
  SolutionSearch::continuation()
  {
    const ParameterContinuation::Parameters &p = parameters.continuation;
    context.log << "Continuation in " << p.parameter << " (steps of " << p.step << " within ["
                << p.minimum << ", " << p.maximum << "]):" << std::endl;
    const LoadParameter              parameter(p.parameter, context.scene, context.given_loads);
    const double                     value0 = parameter.given_value();
    ParameterContinuation::Callbacks callbacks;
    callbacks.set_parameter = [&](const double value) { parameter.set(value, search->system); };
    callbacks.distance      = [this](const BlockVector &a, const BlockVector &b) {
      return distance(a, b);
    };
    callbacks.found = [&](const BlockVector &x,
                          const std::string &how,
                          const unsigned int iterations,
                          const unsigned int start) {
      SolutionRecord r;
      r.newton_iterations = iterations;
      r.found_by          = how + " from " + name_of(start);
      r.residual          = search->system.evaluate(x, 1.0, false).residual_norm;
      accept(x, r);
    };
    try
      {
        ParameterContinuation(p, *quiet, context.log)
          .run(search->system, search_set->solutions(), value0, callbacks);
      }
    catch (...)
      {
        context.scene.set_electrode_loads(context.given_loads);
        throw;
      }
    parameter.set(value0, search->system);
  }
} // namespace buckle
