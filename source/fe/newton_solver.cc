// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/newton_solver.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  NewtonSolver::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  NewtonSolver::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Newton");
    section.add("Absolute tolerance",
                absolute_tolerance,
                "1e-10",
                Patterns::Double(0.0),
                "Converged when the residual norm is below this ...");
    section.add("Relative tolerance",
                relative_tolerance,
                "1e-8",
                Patterns::Double(0.0, 1.0),
                "... or below this times the norm of the external force at the "
                "current load.");
    section.add("Maximum iterations",
                max_iterations,
                "30",
                Patterns::Integer(1),
                "Iteration limit for one Newton solve (one load step).");
    section.add("Minimum step length",
                min_step_length,
                "0.015625",
                Patterns::Double(0.0, 1.0),
                "The line search halves the step until the residual decreases; "
                "below this length the solve fails.");
    section.add("Step tolerance",
                step_tolerance,
                "1e-10",
                Patterns::Double(0.0, 1.0),
                "Also converged when an accepted update of the displacement is below "
                "this times |u| (Euclidean norms); 0 turns the test off.");
    section.add("Sufficient decrease",
                sufficient_decrease,
                "1e-4",
                Patterns::Double(0.0, 1.0),
                "Armijo constant c: accept step s if |R_new| <= (1 - c s) |R|.");
    section.add("Adaptive linear tolerance",
                adaptive_linear_tolerance,
                "true",
                Patterns::Bool(),
                "Iterative linear solver: the Newton step that quadratic convergence predicts to "
                "reach the Newton tolerance (|R_k+1| ~ |R_k|^3 / |R_k-1|^2 after a full step) is "
                "solved tight enough that its linearised |R| is a tenth of that tolerance, so that "
                "it can be the last step; every other step to 'Linear solver/Relative tolerance'. "
                "With a constant tolerance of 1e-3 every step reduces |R| by at most 1e-3 and the "
                "last step is often one more. The log gives each step's tolerance after its linear "
                "iterations. Deflated iterations keep the constant tolerance. The direct solver "
                "ignores it.");
  }

  void
  NewtonSolver::Parameters::check() const
  {
    ParameterTools::require(min_step_length > 0,
                            "Newton",
                            "Minimum step length",
                            "must be positive (the line search would never give up)");
  }

  namespace
  {
    std::string
    to_string(const double x)
    {
      std::ostringstream s;
      s << std::scientific << std::setprecision(3) << x;
      return s.str();
    }
  } // namespace

  std::string
  NewtonSolver::inadmissible(const NonlinearSystem::Evaluation &e)
  {
    if (!std::isfinite(e.residual_norm))
      return "non-finite residual";
    if (!(e.min_J > 0))
      return "det F = " + to_string(e.min_J) + " <= 0 at a quadrature point";
    return "not admissible";
  }

  namespace
  {
    /**
     * The relative tolerance of the linear solve of a Newton step from
     * |R| = @p residual: @p eta_max, but where quadratic convergence,
     * |R_k+1| ~ |R_k|^3 / |R_k-1|^2 from the last full step (from
     * @p last_residual; 0: none), predicts that this step reaches the Newton
     * @p tolerance, tight enough that the linearised |R| is a tenth of it,
     * so that the step can be the last.
     */
    double
    forcing_term(const double eta_max,
                 const double residual,
                 const double last_residual,
                 const double tolerance)
    {
      if (!(last_residual > 0))
        return eta_max;
      const double predicted = residual * residual * residual / (last_residual * last_residual);
      if (!(predicted < tolerance))
        return eta_max;
      return std::min(eta_max, std::max(0.1 * tolerance / residual, 1e-12));
    }

    /** Gives the system back its configured linear tolerance when a solve ends. */
    struct LinearToleranceScope
    {
      NonlinearSystem &system;
      const double     configured;
      ~LinearToleranceScope()
      {
        if (configured > 0)
          system.set_linear_tolerance(configured);
      }
    };
  } // namespace

  NewtonSolver::NewtonSolver(const Parameters &parameters, const ConditionalOStream &log)
    : parameters(parameters)
    , log(log)
  {}

  namespace
  {
    /** One line of a deal.II exception's message (or of any exception's what()). */
    std::string
    one_line(const std::exception &e)
    {
      std::ostringstream message;
      if (const auto *d = dynamic_cast<const ExceptionBase *>(&e))
        d->print_info(message);
      else
        message << e.what();
      std::istringstream words(message.str());
      std::string        what, word;
      while (words >> word)
        what += (what.empty() ? "" : " ") + word;
      return what;
    }
  } // namespace

  void
  NewtonSolver::log_step(const NewtonStep &s, const unsigned int iteration) const
  {
    log << "      Newton " << std::setw(3) << iteration << "  |R| " << std::scientific
        << std::setprecision(3) << s.residual << "  step " << std::fixed << std::setprecision(3)
        << s.step_length << "  linear its " << std::setw(4) << s.linear_iterations;
    if (s.linear_tolerance > 0)
      log << " to " << std::scientific << std::setprecision(1) << s.linear_tolerance << std::fixed;
    log << "  min J " << std::setprecision(4) << s.min_J << "  " << std::setprecision(2)
        << s.seconds << " s (set-up " << s.setup_seconds << ", solve "
        << s.solve_seconds - s.setup_seconds << ", assembly " << s.assembly_seconds
        << ", line search " << s.line_search_seconds << " in " << s.evaluations - 1 << ")"
        << (s.kept_jacobian ? " with an earlier Jacobian" : "") << std::endl;
    log << std::defaultfloat;
  }

  NewtonResult
  NewtonSolver::solve(NonlinearSystem &system, BlockVector &x, const double load) const
  {
    return solve(system, x, load, Hooks());
  }

  NewtonSolver::LineSearch
  NewtonSolver::line_search(NonlinearSystem                   &system,
                            const BlockVector                 &x,
                            const BlockVector                 &dx,
                            const double                       load,
                            const NonlinearSystem::Evaluation &current,
                            const unsigned int                 iteration,
                            const Hooks                       &hooks,
                            const bool                         expect_full_step,
                            BlockVector                       &trial) const
  {
    const auto merit = [&hooks](const BlockVector &y, const double residual_norm) {
      return hooks.merit ? hooks.merit(y, residual_norm) : residual_norm;
    };
    // Halve the step until the merit decreases (Armijo: by the factor
    // 1 - c s), never accepting an inadmissible state; or, if asked, take
    // the shortest admissible step when none decreases it. The full step is
    // evaluated with the Jacobian when it is expected to be taken (the
    // Jacobian is then the next step's); shorter ones with the residual only,
    // and solve() assembles the Jacobian at the one accepted.
    LineSearch                  search;
    Timer                       evaluation_timer; // starts on construction
    const double                bound = merit(x, current.residual_norm);
    double                      step = 1.0, last = 0.0, all_seconds = 0.0, last_seconds = 0.0;
    bool                        decreased = false;
    NonlinearSystem::Evaluation next, full_step;
    bool                        last_with_jacobian = false;
    for (; step >= parameters.min_step_length; step *= 0.5)
      {
        trial = x;
        trial.add(step, dx);
        last_with_jacobian = expect_full_step && step == 1.0;
        evaluation_timer.restart();
        next         = system.evaluate(trial, load, last_with_jacobian);
        last_seconds = evaluation_timer.wall_time();
        all_seconds += last_seconds;
        ++search.evaluations;
        search.jacobians += last_with_jacobian ? 1 : 0;
        last = step;
        if (step == 1.0)
          full_step = next;
        if (!next.admissible)
          continue;
        const double m = merit(trial, next.residual_norm);
        if (hooks.take_shortest_admissible)
          {
            search.step        = step;
            search.evaluation  = next;
            search.merit_after = m;
          }
        if (hooks.take_shortest_admissible ?
              m < bound :
              m <= (1.0 - parameters.sufficient_decrease * step) * bound)
          {
            search.step        = step;
            search.evaluation  = next;
            search.merit_after = m;
            decreased          = true;
            break;
          }
      }
    search.accepted       = decreased || search.step > 0.0;
    search.accepted_last  = search.accepted && last == search.step;
    search.last_evaluated = search.accepted_last && last_with_jacobian;
    search.merit_before   = bound;
    // The accepted state's evaluation is the next step's assembly; the
    // others are the cost of the line search. (When the accepted state was
    // not the last evaluated, solve() evaluates it again.)
    search.accepted_seconds = search.accepted_last ? last_seconds : 0.0;
    search.other_seconds    = all_seconds - search.accepted_seconds;
    if (!search.accepted)
      {
        // Diverging: even the shortest step makes |R| grow, or leaves the
        // admissible states (det F <= 0 somewhere, or not finite).
        std::ostringstream why;
        why << "diverging at iteration " << iteration + 1 << ": line search failed down to step "
            << last << " (";
        if (next.admissible)
          why << "|R| grows from " << std::scientific << std::setprecision(3)
              << current.residual_norm << " to " << next.residual_norm;
        else
          why << inadmissible(next);
        why << "; the full step gave " << std::scientific << std::setprecision(3)
            << (full_step.admissible ? "|R| " + to_string(full_step.residual_norm) :
                                       inadmissible(full_step))
            << ")";
        search.failure = why.str();
      }
    return search;
  }

  bool
  NewtonSolver::ends_before_step(const NonlinearSystem::Evaluation &current,
                                 const double                       tolerance,
                                 const Hooks                       &hooks,
                                 NewtonResult                      &result) const
  {
    if (current.residual_norm <= tolerance)
      {
        result.converged = true;
        return true;
      }
    if (result.iterations == parameters.max_iterations)
      {
        std::ostringstream why;
        why << "iteration limit reached (" << result.iterations << " iterations, |R| "
            << std::scientific << std::setprecision(3) << current.residual_norm
            << " above the tolerance " << tolerance << ")";
        result.reason = why.str();
        return true;
      }
    if (hooks.stop && hooks.stop(current, result.reason))
      {
        result.stopped = true;
        return true;
      }
    return false;
  }

  namespace
  {
    /** The forcing term of this step's linear solve, set on the system (adaptive tolerance). */
    double
    adapt_linear_tolerance(NonlinearSystem    &system,
                           const NewtonResult &result,
                           const double        eta_max,
                           const double        residual,
                           const double        last_residual,
                           const double        tolerance)
    {
      const bool   full_step = !result.steps.empty() && result.steps.back().step_length == 1.0;
      const double eta =
        forcing_term(eta_max, residual, full_step ? last_residual : 0.0, tolerance);
      system.set_linear_tolerance(eta);
      return eta;
    }

    /** Solve for the Newton update (earlier Jacobian or new); false, with why, if it throws. */
    bool
    solve_for_step(NonlinearSystem &system,
                   const bool       kept_jacobian,
                   BlockVector     &dx,
                   unsigned int    &linear,
                   NewtonResult    &result)
    {
      try
        {
          linear =
            kept_jacobian ? system.solve_with_earlier_jacobian(dx) : system.solve_for_update(dx);
        }
      catch (const std::exception &e)
        {
          // A singular or broken Jacobian: the iteration cannot go on.
          result.reason = "the linear solve failed at iteration " +
                          std::to_string(result.iterations + 1) + " (" + one_line(e) + ")";
          return false;
        }
      return true;
    }

    /** True if the update @p dx is finite; otherwise false, with the reason. */
    bool
    finite_update(const BlockVector &dx, NewtonResult &result)
    {
      if (!std::isfinite(dx.l2_norm()))
        {
          result.reason = "the linear solve gave a non-finite update at iteration " +
                          std::to_string(result.iterations + 1);
          return false;
        }
      return true;
    }

    /** Evaluate residual and Jacobian at the accepted state (the line search did not), timed. */
    void
    evaluate_accepted(NonlinearSystem             &system,
                      const BlockVector           &x,
                      const double                 load,
                      NonlinearSystem::Evaluation &current,
                      NewtonStep                  &record)
    {
      // The accepted state's residual, if evaluated, was the search's.
      record.line_search_seconds += record.assembly_seconds;
      Timer assembly_timer;
      current                 = system.evaluate(x, load, true);
      record.assembly_seconds = assembly_timer.wall_time();
      ++record.evaluations;
      ++record.jacobians;
    }

    /** Count the iteration; complete its step's record (|R|, length, times) and keep it. */
    void
    finish_iteration(const NonlinearSystem::Evaluation &current,
                     const double                       step,
                     const unsigned int                 linear,
                     const Timer                       &timer,
                     const double                       solve_time,
                     const double                       setup_time,
                     NewtonStep                        &record,
                     NewtonResult                      &result)
    {
      ++result.iterations;
      result.residual          = current.residual_norm;
      record.residual          = current.residual_norm;
      record.step_length       = step;
      record.linear_iterations = linear;
      record.min_J             = current.min_J;
      record.seconds           = timer.wall_time();
      record.solve_seconds     = solve_time;
      record.setup_seconds     = setup_time;
      result.steps.push_back(record);
    }

    /** True (and said) if the accepted update is below the step tolerance times |u|. */
    bool
    below_step_tolerance(const double              step_tolerance,
                         const ConditionalOStream &log,
                         const double              step,
                         const BlockVector        &dx,
                         const BlockVector        &x)
    {
      const double update = step * dx.block(Problem::u_block).l2_norm();
      if (step_tolerance > 0 && update > 0 &&
          update <= step_tolerance * x.block(Problem::u_block).l2_norm())
        {
          log << "      converged: the update is below the step tolerance" << std::endl;
          return true;
        }
      return false;
    }
  } // namespace

  NewtonResult
  NewtonSolver::solve(NonlinearSystem &system,
                      BlockVector     &x,
                      const double     load,
                      const Hooks     &hooks) const
  {
    NewtonResult result;
    const double tolerance = std::max(parameters.absolute_tolerance,
                                      parameters.relative_tolerance * system.load_scale(load));

    NonlinearSystem::Evaluation current = system.evaluate(x, load, true);
    result.residual                     = current.residual_norm;
    if (!current.admissible)
      {
        result.reason = "the initial guess is not admissible: " + inadmissible(current);
        return result;
      }

    BlockVector dx(x);
    BlockVector trial(x);
    Timer       timer;
    // The forcing term of plain Newton iterations with an iterative solver.
    const double eta_max = system.linear_tolerance();
    const bool   adapt =
      parameters.adaptive_linear_tolerance && eta_max > 0 && !hooks.transform_update;
    const LinearToleranceScope restore{system, adapt ? eta_max : 0.0};
    double                     eta = eta_max, last_residual = current.residual_norm;
    // Modified Newton: this step solves with the factorisation of an earlier
    // Jacobian (the last full step reduced the merit enough).
    bool kept_jacobian = false;
    while (true)
      {
        if (ends_before_step(current, tolerance, hooks, result))
          return result;

        // Wall time of the step, and of its parts: the linear solve
        // (preconditioner or factorisation included) and the evaluations of
        // the line search (residual and Jacobian assembly).
        if (adapt)
          eta = adapt_linear_tolerance(
            system, result, eta_max, current.residual_norm, last_residual, tolerance);
        last_residual = current.residual_norm;
        timer.restart();
        const double setup_before = system.linear_setup_seconds();
        unsigned int linear       = 0;
        if (!solve_for_step(system, kept_jacobian, dx, linear, result))
          return result;
        const double solve_time = timer.wall_time();
        const double setup_time = system.linear_setup_seconds() - setup_before;
        result.linear_iterations += linear;
        if (!finite_update(dx, result))
          return result;
        if (hooks.transform_update)
          hooks.transform_update(x, dx, current, result.iterations);

        const bool expect_full_step =
          result.steps.empty() || result.steps.back().step_length == 1.0;
        // With Jacobian reuse, the full step is evaluated without the
        // Jacobian: if it is taken and reduces the merit enough, the next
        // step keeps this step's factorisation.
        const bool may_keep = parameters.jacobian_reuse > 0 && expect_full_step &&
                              system.can_solve_with_earlier_jacobian();
        const LineSearch search = line_search(system,
                                              x,
                                              dx,
                                              load,
                                              current,
                                              result.iterations,
                                              hooks,
                                              expect_full_step && !may_keep,
                                              trial);
        if (!search.accepted)
          {
            result.reason = search.failure;
            return result;
          }
        const double step = search.step;
        x.add(step, dx);
        NewtonStep record;
        record.assembly_seconds    = search.accepted_seconds;
        record.line_search_seconds = search.other_seconds;
        record.evaluations         = search.evaluations;
        record.jacobians           = search.jacobians;
        record.linear_tolerance    = eta;
        record.kept_jacobian       = kept_jacobian;
        kept_jacobian              = may_keep && step == 1.0 && search.accepted_last &&
                        search.merit_after <= parameters.jacobian_reuse * search.merit_before;
        // The system keeps the Jacobian of its last evaluation: that of x
        // (or, for a kept one, of an earlier state).
        if (search.last_evaluated || kept_jacobian)
          current = search.evaluation;
        else
          evaluate_accepted(system, x, load, current, record);
        finish_iteration(current, step, linear, timer, solve_time, setup_time, record, result);
        log_step(record, result.iterations);

        if (below_step_tolerance(parameters.step_tolerance, log, step, dx, x))
          {
            result.converged = true;
            return result;
          }
      }
  }
} // namespace buckle
