// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/gram_schmidt.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/search/deflation_sweep.h>

#include <deal.II/base/bounding_box.h>
#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  DeflationSweep::Parameters::Parameters()
  {
    dealii::ParameterHandler prm;
    ParameterTools::Section  section(prm, "");
    add_parameters(section);
  }

  void
  DeflationSweep::Parameters::add_parameters(ParameterTools::Section &section)
  {
    section.add("Enabled",
                enabled,
                "false",
                Patterns::Bool(),
                "Search for further equilibria by deflation after the first one.");
    section.add(
      "Power", power, "1.5", Patterns::Double(0.0), "q in m(u) = alpha + sum 1/|u - u_i|^q.");
    section.add("Initial shift", initial_shift, "1", Patterns::Double(0.0), "alpha_0.");
    section.add("Shift ratio",
                shift_ratio,
                "0.6666666666666666",
                Patterns::Double(0.0, 1.0),
                "r in alpha_n = r alpha_(n-1), applied when the solver fails.");
    section.add("Minimum shift",
                minimum_shift,
                "5e-3",
                Patterns::Double(0.0),
                "The sweep stops when alpha falls below this.");
    section.add("Maximum iterations",
                max_iterations,
                "300",
                Patterns::Integer(1),
                "Newton iteration limit for one deflated solve.");
    section.add("Residual cap",
                residual_cap,
                "10",
                Patterns::Double(0.0),
                "A deflated solve fails, and the next one restarts from the first "
                "solution, when the undeflated residual exceeds this times the "
                "norm of the external force.");
    add_restart_parameters(section);
  }

  void
  DeflationSweep::Parameters::add_restart_parameters(ParameterTools::Section &section)
  {
    section.add("Perturbation",
                perturbation,
                "0.1",
                Patterns::Double(0.0),
                "Size, in the deflation norm (with 'Normalise norm': a root-mean-"
                "square displacement in D0), of the restart perturbation: a smooth "
                "out-of-plane field, constant through the thickness, made of the 8 x 8 "
                "lowest Fourier modes over the mesh's bounding box with pseudo-random "
                "amplitudes (decaying with the mode number) and phases, a new one for "
                "every restart and the same on any number of ranks; then smoothed by "
                "'Inverse iterations'.");
    section.add("Inverse iterations",
                inverse_iterations,
                "4",
                Patterns::Integer(0),
                "Steps of block inverse iteration (V <- J^-1 M V, J the Jacobian at "
                "the solution restarted from, M the deflation norm's matrix) that turn "
                "'Restart modes' random fields into the softest modes there, where new "
                "branches leave the solution; each restart then perturbs along a "
                "pseudo-random combination of them. 0 gives the paper's plain random "
                "perturbation.");
    section.add("Restart modes",
                restart_modes,
                "8",
                Patterns::Integer(1),
                "How many soft modes span the restart directions (computed once per "
                "solution restarted from).");
    section.add("Minimum step length",
                minimum_step,
                "0.0625",
                Patterns::Double(0.0, 1.0),
                "Damping: the deflated step is halved while it makes det F <= 0 or "
                "|G| grow, down to this length, and then taken anyway if admissible.");
    section.add("Log iterations",
                log_iterations,
                "false",
                Patterns::Bool(),
                "Log every deflated Newton iteration: |F|, the deflation factor m, "
                "the step scaling 1/(1 - grad m . du / m), |du| and the distance to "
                "the nearest known solution; then Newton's line of the step (the "
                "residual after it, the step length, the time split).");
    section.add("Maximum step",
                maximum_step,
                "0",
                Patterns::Double(0.0),
                "Largest deflated Newton step, in the deflation norm (with 'Normalise "
                "norm': a root-mean-square displacement in D0); longer steps are "
                "shortened to it. 0: no limit (the paper's method).");
    section.add("Jacobian reuse",
                jacobian_reuse,
                "0",
                Patterns::Double(0.0, 1.0),
                "Modified Newton in the deflated iterations, with the direct solver: "
                "after a full step that reduced the deflated residual |G| to at most "
                "this fraction of what it was, the next step solves with the same "
                "factorisation instead of assembling and factorising the Jacobian at "
                "the new state (steps that do not reduce |G| as much get a new one). "
                "The log's line of each deflated solve and summary.json's "
                "search.deflated_solves[].earlier_jacobians count the steps that did. 0: "
                "a new Jacobian at every step. Changes the iterates, and with them "
                "which solutions a sweep finds.");
    section.add("Time limit",
                time_limit,
                "0",
                Patterns::Double(0.0),
                "Stop the sweep (at the next deflated Newton iteration) once it has "
                "run this many seconds of wall time; 0 means no limit.");
    section.add("Maximum solutions",
                max_solutions,
                "50",
                Patterns::Integer(1),
                "Stop after this many distinct solutions.");
    norm.add_parameters(section);
  }

  void
  DeflationSweep::Parameters::check() const
  {
    ParameterTools::require(power > 0, "Deflation", "Power", "must be positive");
    ParameterTools::require(initial_shift > 0, "Deflation", "Initial shift", "must be positive");
    ParameterTools::require(shift_ratio > 0 && shift_ratio < 1,
                            "Deflation",
                            "Shift ratio",
                            "must lie strictly between 0 and 1");
    // alpha falls from 'Initial shift' by 'Shift ratio' and stops below
    // 'Minimum shift': a minimum of 0 never stops it, one above the initial
    // shift never starts it.
    ParameterTools::require(minimum_shift > 0,
                            "Deflation",
                            "Minimum shift",
                            "must be positive (the sweep would never end)");
    ParameterTools::require(minimum_shift <= initial_shift,
                            "Deflation",
                            "Minimum shift",
                            "must not exceed 'Initial shift' (the sweep would not start)");
    ParameterTools::require(minimum_step > 0,
                            "Deflation",
                            "Minimum step length",
                            "must be positive (the step halving would never end)");
  }

  DeflationSweep::DeflationSweep(const Parameters         &parameters,
                                 const double              absolute_tolerance,
                                 const double              relative_tolerance,
                                 const ConditionalOStream &log)
    : parameters(parameters)
    , absolute_tolerance(absolute_tolerance)
    , relative_tolerance(relative_tolerance)
    , log(log)
  {}

  namespace
  {
    // splitmix64: a deterministic pseudo-random number in [-1, 1) from a key.
    double
    random_number(std::uint64_t key)
    {
      std::uint64_t z = key * 0x9e3779b97f4a7c15ULL;
      z               = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
      z               = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
      z ^= z >> 31;
      return double(z >> 11) / double(1ULL << 53) * 2.0 - 1.0;
    }

    /**
     * A smooth out-of-plane field, constant through the thickness: a
     * pseudo-random sum of low Fourier modes over the mesh's bounding box, so
     * that it bends the sheet instead of straining it.
     */
    class SmoothPerturbation : public Function<3>
    {
    public:
      SmoothPerturbation(const BoundingBox<3> &box, const unsigned int seed, const double size)
        : Function<3>(4)
        , box(box)
      {
        for (unsigned int m = 0; m < n_modes; ++m)
          for (unsigned int n = 0; n < n_modes; ++n)
            {
              const std::uint64_t key = (std::uint64_t(seed) << 16) + 64 * m + n;
              amplitude[m][n]         = size * random_number(key) / (1.0 + m + n);
              phase[m][n]             = M_PI * random_number(key + 0x5555);
            }
      }

      double
      value(const Point<3> &X, const unsigned int component) const override
      {
        if (component != 2)
          return 0;
        const auto  &corners = box.get_boundary_points();
        const double sx      = (X[0] - corners.first[0]) / (corners.second[0] - corners.first[0]);
        const double sy      = (X[1] - corners.first[1]) / (corners.second[1] - corners.first[1]);
        double       v       = 0;
        for (unsigned int m = 0; m < n_modes; ++m)
          for (unsigned int n = 0; n < n_modes; ++n)
            v += amplitude[m][n] * std::cos(M_PI * (m + 1) * sx + phase[m][n]) *
                 std::cos(M_PI * (n + 1) * sy);
        return v;
      }

    private:
      static constexpr unsigned int n_modes = 8;
      BoundingBox<3>                box;
      double                        amplitude[n_modes][n_modes];
      double                        phase[n_modes][n_modes];
    };
  } // namespace

  BlockVector
  DeflationSweep::random_field(const Problem &problem, const unsigned int seed) const
  {
    const BoundingBox<3> box   = GridTools::compute_bounding_box(problem.triangulation);
    BlockVector          field = problem.make_vector();
    VectorTools::interpolate(problem.mapping,
                             problem.dof_handler,
                             SmoothPerturbation(box, seed, 1.0),
                             field);
    field.block(Problem::p_block) = 0;
    problem.constraints.distribute(field); // admissible: clamped, mirror faces u . n = 0
    return field;
  }

  void
  DeflationSweep::compute_soft_modes(NonlinearSystem              &system,
                                     const Problem                &problem,
                                     const Deflation<BlockVector> &deflation,
                                     const BlockVector            &x,
                                     const unsigned int            seed,
                                     SoftModes                    &soft) const
  {
    // Block inverse iteration with the Jacobian at x: V <- J^-1 M V, then
    // M-orthonormalised, damps the stiff components of random fields and
    // leaves the span of the softest modes of the linearised problem (the
    // incompressibility kept), along which new branches leave x.
    Timer timer;
    soft.modes.clear();
    soft.eigenvalues.assign(parameters.restart_modes, 0.0);
    for (unsigned int j = 0; j < parameters.restart_modes; ++j)
      soft.modes.push_back(random_field(problem, 7919 * seed + j));
    const NonlinearSystem::Evaluation e = system.evaluate(x, 1.0, true);
    if (!e.admissible)
      return;
    BlockVector rhs(x), y(x);
    auto        orthonormalise = [&]() {
      GramSchmidt::orthonormalise(
        soft.modes,
        [&](const BlockVector &v, const BlockVector &b) {
          deflation.riesz_map(b, rhs);
          return v * rhs;
        },
        [](BlockVector &v, const double c, const BlockVector &b) { v.add(-c, b); },
        [&](BlockVector &v) { v *= 1.0 / deflation.norm(v); });
    };
    orthonormalise();
    for (unsigned int k = 0; k < parameters.inverse_iterations; ++k)
      {
        for (unsigned int j = 0; j < soft.modes.size(); ++j)
          {
            deflation.riesz_map(soft.modes[j], rhs);
            problem.constraints.set_zero(rhs);
            y = 0;
            system.solve_linear(rhs, y);
            y.block(Problem::p_block) = 0;
            problem.constraints.distribute(y);
            // Rayleigh quotient of J v = lambda M v for |v| = 1.
            const double y_norm = deflation.norm(y);
            soft.eigenvalues[j] = (y * rhs) / (y_norm * y_norm);
            soft.modes[j]       = y;
          }
        orthonormalise();
      }
    log << "  restart directions at this solution: " << parameters.restart_modes
        << " softest modes by " << parameters.inverse_iterations << " inverse iterations ("
        << std::setprecision(3) << timer.wall_time() << " s), Rayleigh quotients";
    for (const double lambda : soft.eigenvalues)
      log << ' ' << std::setprecision(3) << lambda;
    log << std::endl;
  }

  BlockVector
  DeflationSweep::perturbed(NonlinearSystem              &system,
                            const Problem                &problem,
                            const Deflation<BlockVector> &deflation,
                            const BlockVector            &x,
                            const unsigned int            base_id,
                            const unsigned int            seed,
                            SoftModes                    &soft) const
  {
    BlockVector field = random_field(problem, seed);
    if (parameters.inverse_iterations > 0)
      {
        if (soft.base_id != int(base_id))
          {
            // Seeded by the base, not by the restart: the modes do not depend
            // on which restart first needs them (a resumed sweep recomputes
            // them for its current base).
            compute_soft_modes(system, problem, deflation, x, 1 + base_id, soft);
            soft.base_id = base_id;
          }
        // A pseudo-random combination of the soft modes.
        field = 0;
        for (unsigned int j = 0; j < soft.modes.size(); ++j)
          field.add(random_number((std::uint64_t(seed) << 20) + j), soft.modes[j]);
      }
    BlockVector y = x;
    y.add(parameters.perturbation / deflation.norm(field), field);
    return y;
  }

  bool
  DeflationSweep::out_of_time() const
  {
    return parameters.time_limit > 0 &&
           Utilities::MPI::max(sweep_timer.wall_time(), comm) > parameters.time_limit;
  }

  bool
  DeflationSweep::solve(NonlinearSystem              &system,
                        const Deflation<BlockVector> &deflation,
                        BlockVector                  &x,
                        Found                        &found,
                        bool                         &capped) const
  {
    // Newton's method on G = m F: the deflated step is the undeflated one
    // scaled; the line search decreases |G| and, failing that, takes the
    // shortest admissible step. Stopped at the residual cap or the time limit.
    NewtonSolver::Parameters newton_parameters;
    newton_parameters.absolute_tolerance  = absolute_tolerance;
    newton_parameters.relative_tolerance  = relative_tolerance;
    newton_parameters.max_iterations      = parameters.max_iterations;
    newton_parameters.min_step_length     = parameters.minimum_step;
    newton_parameters.sufficient_decrease = 0;
    newton_parameters.step_tolerance      = 0;
    newton_parameters.jacobian_reuse      = parameters.jacobian_reuse;
    // With 'Log iterations', also Newton's own line of each step (its time split).
    const ConditionalOStream steps(log.get_stream(), log.is_active() && parameters.log_iterations);
    const NewtonSolver       newton(newton_parameters, steps);

    const double cap = parameters.residual_cap * system.load_scale(1.0);
    capped           = false;
    NewtonSolver::Hooks hooks;
    hooks.take_shortest_admissible = true;
    hooks.merit = [&deflation](const BlockVector &y, const double residual_norm) {
      return deflation.factor(y) * residual_norm;
    };
    hooks.stop = [&](const NonlinearSystem::Evaluation &current, std::string &why) {
      capped = current.residual_norm > cap;
      why    = capped ? "residual cap" : "time limit";
      return capped || out_of_time();
    };
    hooks.transform_update = [&](const BlockVector                 &y,
                                 BlockVector                       &dx,
                                 const NonlinearSystem::Evaluation &current,
                                 const unsigned int                 iteration) {
      const double tau = deflation.step_scaling(y, dx);
      dx *= tau;
      // A trust region: near a known solution the scaling can make the step
      // enormous and the next state wildly strained.
      const double length = deflation.norm(dx);
      if (parameters.maximum_step > 0 && length > parameters.maximum_step)
        dx *= parameters.maximum_step / length;
      if (parameters.log_iterations)
        {
          const auto d = deflation.distances(y);
          log << "      deflated Newton " << std::setw(3) << iteration + 1 << "  |F| "
              << std::scientific << std::setprecision(3) << current.residual_norm << "  m "
              << deflation.factor(y) << "  step scaling " << tau << "  |du| " << deflation.norm(dx)
              << "  nearest known " << *std::min_element(d.begin(), d.end()) << std::defaultfloat
              << std::endl;
        }
    };
    const NewtonResult result = newton.solve(system, x, 1.0, hooks);
    found.iterations          = result.iterations;
    found.residual            = result.residual;
    found.kept_jacobians      = std::count_if(result.steps.begin(),
                                         result.steps.end(),
                                         [](const NewtonStep &s) { return s.kept_jacobian; });
    return result.converged;
  }

  bool
  DeflationSweep::solve_deflated(NonlinearSystem                &system,
                                 const Problem                  &problem,
                                 const std::vector<BlockVector> &known,
                                 const double                    alpha,
                                 BlockVector                    &x,
                                 Found                          &found) const
  {
    const DeflationNorm    norm(parameters.norm, problem);
    Deflation<BlockVector> deflation(
      parameters.power,
      alpha,
      [&norm](const BlockVector &a, const BlockVector &b) { return norm.inner(a, b); },
      [&norm](const BlockVector &a, BlockVector &b) { norm.riesz(a, b); });
    for (const auto &y : known)
      deflation.add_known_solution(y);
    comm        = problem.comm;
    found.shift = alpha;
    bool capped = false;
    return solve(system, deflation, x, found, capped);
  }

  bool
  DeflationSweep::solve_along_mode(NonlinearSystem                &system,
                                   const Problem                  &problem,
                                   const std::vector<BlockVector> &known,
                                   const double                    alpha,
                                   const BlockVector              &x0,
                                   const BlockVector              &mode,
                                   const int                       sign,
                                   double                         &amplitude,
                                   BlockVector                    &x,
                                   Found                          &found) const
  {
    const DeflationNorm norm(parameters.norm, problem);
    const double        size      = std::sqrt(norm.inner(mode, mode));
    bool                converged = false;
    for (unsigned int attempt = 0;; ++attempt)
      {
        x = x0;
        x.add(sign * amplitude / size, mode);
        converged = solve_deflated(system, problem, known, alpha, x, found);
        if (found.iterations > 0 || attempt == 3)
          return converged;
        amplitude *= 0.5;
      }
  }

  namespace
  {
    /** Begin a round of the alpha schedule: restart from its home (a start or the first one). */
    void
    start_round(const ConditionalOStream &log,
                const BlockVector        &home,
                const unsigned int        home_id,
                const bool                no_starts,
                BlockVector              &base,
                unsigned int             &base_id)
    {
      base    = home;
      base_id = home_id;
      if (!no_starts)
        log << "  deflation: from "
            << (home_id > 0 ? "start " + std::to_string(home_id) :
                              std::string("the first solution"))
            << std::endl;
    }

    /** Say that the sweep ran out of time at shift @p alpha, and mark the statistics so. */
    void
    stop_at_time_limit(const ConditionalOStream   &log,
                       const double                time_limit,
                       const double                alpha,
                       DeflationSweep::Statistics &statistics)
    {
      log << "  deflation: time limit of " << time_limit << " s reached, sweep stopped at alpha "
          << alpha << std::endl;
      statistics.time_limited = true;
    }

    /** A journaled solve's outcome (iterations, |F|, converged or capped) and converged state. */
    void
    take_journaled_outcome(const SweepCheckpoint::Entry &e,
                           const SweepCheckpoint        &checkpoint,
                           const Problem                &problem,
                           const unsigned int            replayed,
                           DeflationSweep::Found        &found,
                           BlockVector                  &x,
                           bool                         &converged,
                           bool                         &capped)
    {
      found.iterations = e.iterations;
      found.residual   = e.residual;
      converged        = e.outcome == SweepCheckpoint::Outcome::converged;
      capped           = e.outcome == SweepCheckpoint::Outcome::capped;
      if (converged)
        x = checkpoint.state(replayed, problem);
    }

    /** Journal a finished deflated solve: shift index, seed, outcome, iterations, |F|, state. */
    void
    journal_solve(SweepCheckpoint             &checkpoint,
                  const unsigned int           shift_index,
                  const unsigned int           seed,
                  const bool                   converged,
                  const bool                   capped,
                  const DeflationSweep::Found &found,
                  const BlockVector           &x,
                  const Problem               &problem)
    {
      checkpoint.record({shift_index,
                         seed,
                         converged ? SweepCheckpoint::Outcome::converged :
                         capped    ? SweepCheckpoint::Outcome::capped :
                                     SweepCheckpoint::Outcome::failed,
                         found.iterations,
                         found.residual},
                        x,
                        problem);
    }

    /** Log one deflated solve (shift, iterations, |F|, time, outcome); add it to the statistics. */
    void
    report_solve(const ConditionalOStream    &log,
                 const double                 alpha,
                 const DeflationSweep::Found &found,
                 const Timer                 &timer,
                 const bool                   converged,
                 const bool                   capped,
                 const bool                   from_journal,
                 const unsigned int           n_new,
                 DeflationSweep::Statistics  &statistics)
    {
      log << "  deflation: alpha " << std::setprecision(4) << alpha << ", " << found.iterations
          << " iterations"
          << (found.kept_jacobians > 0 ?
                " (" + std::to_string(found.kept_jacobians) + " with an earlier Jacobian)" :
                std::string())
          << ", |F| " << std::scientific << std::setprecision(3) << found.residual
          << std::defaultfloat << ", " << std::setprecision(3) << timer.wall_time() << " s: "
          << (converged ? "converged" :
              capped    ? "residual cap, reset" :
                          "failed")
          << (from_journal ? " [replayed from the checkpoint]" : "") << " (" << n_new + 1
          << " solution(s) kept before this solve)" << std::endl;
      statistics.solves.push_back({alpha,
                                   found.iterations,
                                   found.residual,
                                   converged ? "converged" :
                                   capped    ? "residual cap" :
                                               "failed",
                                   timer.wall_time(),
                                   from_journal,
                                   found.kept_jacobians});
    }

    /** Deflate a converged state and the images the classifier adds; returns its verdict. */
    DeflationSweep::Verdict
    deflate_converged(Deflation<BlockVector>           &deflation,
                      const DeflationSweep::Classifier &classify,
                      const BlockVector                &x,
                      const DeflationSweep::Found      &found)
    {
      deflation.add_known_solution(x);
      std::vector<BlockVector>      images;
      const DeflationSweep::Verdict verdict = classify(x, found, images);
      for (const auto &y : images)
        deflation.add_known_solution(y);
      return verdict;
    }
  } // namespace

  DeflationSweep::Statistics
  DeflationSweep::run(NonlinearSystem                &system,
                      const Problem                  &problem,
                      const BlockVector              &first,
                      const std::vector<BlockVector> &also_deflate,
                      const Classifier               &classify,
                      SweepCheckpoint                *checkpoint,
                      const std::vector<BlockVector> &starts) const
  {
    const DeflationNorm    norm(parameters.norm, problem);
    Deflation<BlockVector> deflation(
      parameters.power,
      parameters.initial_shift,
      [&norm](const BlockVector &a, const BlockVector &b) { return norm.inner(a, b); },
      [&norm](const BlockVector &a, BlockVector &b) { norm.riesz(a, b); });
    log << "  deflation norm: " << norm.description() << std::endl;
    deflation.add_known_solution(first);
    for (const auto &x : also_deflate)
      deflation.add_known_solution(x);

    // One round of the alpha schedule from each of the starts, then from
    // the first solution; the starts have the ids 1, 2, ... of the bases,
    // the solutions found the ids after them.
    unsigned int seed = 1, n_new = 0, shift_index = 0;
    BlockVector  base;
    unsigned int base_id = 0;
    SoftModes    soft;
    Timer        timer;
    comm = problem.comm;
    sweep_timer.restart();
    // The solves the checkpoint journaled before this run (it grows as it runs).
    const std::vector<SweepCheckpoint::Entry> journal =
      checkpoint ? checkpoint->journal() : std::vector<SweepCheckpoint::Entry>();
    unsigned int replayed = 0;
    Statistics   statistics;
    for (unsigned int round = 0; round <= starts.size(); ++round)
      for (double alpha = parameters.initial_shift; alpha >= parameters.minimum_shift;
           alpha *= parameters.shift_ratio, ++shift_index)
        {
          const unsigned int home_id = round < starts.size() ? round + 1 : 0;
          const BlockVector &home    = round < starts.size() ? starts[round] : first;
          if (alpha == parameters.initial_shift)
            start_round(log, home, home_id, starts.empty(), base, base_id);
          deflation.set_shift(alpha);
          while (true)
            {
              if (out_of_time())
                {
                  stop_at_time_limit(log, parameters.time_limit, alpha, statistics);
                  return statistics;
                }
              timer.restart();
              BlockVector x;
              Found       found{alpha, 0, 0, 0};
              bool        capped = false, converged = false;
              const bool  from_journal = replayed < journal.size();
              if (from_journal)
                {
                  // A solve the stopped run finished: take its outcome.
                  const SweepCheckpoint::Entry &e = journal[replayed];
                  AssertThrow(e.shift_index == shift_index && e.seed == seed,
                              ExcMessage("the checkpoint journal does not follow this sweep "
                                         "(solve " +
                                         std::to_string(replayed) + ")"));
                  ++seed;
                  take_journaled_outcome(
                    e, *checkpoint, problem, replayed, found, x, converged, capped);
                  ++replayed;
                }
              else
                {
                  x         = perturbed(system, problem, deflation, base, base_id, seed++, soft);
                  converged = solve(system, deflation, x, found, capped);
                  if (!converged && out_of_time())
                    continue; // cut short: not journaled, a resumed run solves it again
                  if (checkpoint)
                    journal_solve(
                      *checkpoint, shift_index, seed - 1, converged, capped, found, x, problem);
                }
              report_solve(
                log, alpha, found, timer, converged, capped, from_journal, n_new, statistics);
              if (!converged)
                {
                  if (capped && base_id != home_id)
                    {
                      base    = home;
                      base_id = home_id;
                    }
                  break;
                }
              if (deflate_converged(deflation, classify, x, found) == Verdict::new_solution)
                {
                  ++n_new;
                  base    = x;
                  base_id = starts.size() + n_new;
                  if (n_new + 1 + starts.size() >= parameters.max_solutions)
                    return statistics;
                }
            }
        }
    return statistics;
  }
} // namespace buckle
