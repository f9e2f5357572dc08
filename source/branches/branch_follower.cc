// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/branches/branch_follower.h>
#include <buckle/core/parameter_tools.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  BranchFollower::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  BranchFollower::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Branches");
    section.add("Enabled",
                enabled,
                "false",
                Patterns::Bool(),
                "After the first solution (and any search), follow its branch in "
                "'Parameter' by pseudo-arclength continuation, with the index and the "
                "softest eigenvalues at every point (subsection 'Stability'); locate "
                "folds and bifurcations and switch onto the branches that leave them. "
                "Writes branches.csv and the critical modes.");
    section.add("Parameter",
                parameter,
                "tau_n",
                Patterns::Selection("tau_n|kappa|rho_g|load factor"),
                "The load parameter followed: the normal traction tau_n (tau_t "
                "follows at fixed kappa and s0), the fringing strength kappa (tau_t "
                "follows at fixed tau_n), the gravity rho_g, or the factor that scales "
                "all loads (1 is the loads as given; the only one for the box).");
    section.add(
      "Direction",
      [this](const std::string &v) { direction = v == "up" ? 1 : -1; },
      "up",
      Patterns::Selection("up|down"),
      "Whether the first branch is followed towards larger or smaller "
      "values of the parameter.");
    section.add("Step",
                step,
                "1",
                Patterns::Double(0.0),
                "First arclength step. Arclength is sqrt(<du, du> + w dlambda^2) with "
                "<du, du> the mean square displacement change (D0^2) and w the "
                "'Parameter weight'; the step grows after easy steps up to 'Maximum "
                "step' and halves after failed ones down to 'Minimum step'.");
    section.add(
      "Minimum step", minimum_step, "1e-3", Patterns::Double(0.0), "Smallest arclength step.");
    section.add(
      "Maximum step", maximum_step, "10", Patterns::Double(0.0), "Largest arclength step.");
    section.add("Parameter weight",
                parameter_weight,
                "1e4",
                Patterns::Double(0.0),
                "Weight w of the parameter in the arclength (see 'Step'): with 1e4 a "
                "change of 0.01 in the parameter counts as much as an RMS "
                "displacement change of one thickness.");
    section.add("Minimum",
                minimum,
                "0",
                Patterns::Double(),
                "A branch ends where the parameter leaves [Minimum, Maximum].");
    section.add("Maximum", maximum, "1", Patterns::Double(), "See 'Minimum'.");
    section.add("Maximum points",
                max_points,
                "100",
                Patterns::Integer(1),
                "Most continuation points per branch.");
    section.add("Maximum corrector iterations",
                max_corrector_iterations,
                "12",
                Patterns::Integer(1),
                "Newton iterations of one pseudo-arclength corrector before the step "
                "is halved.");
    add_bifurcation_parameters(section);
  }

  void
  BranchFollower::Parameters::add_bifurcation_parameters(ParameterTools::Section &section)
  {
    section.add("Locate tolerance",
                locate_tolerance,
                "1e-3",
                Patterns::Double(0.0, 1.0),
                "A bifurcation is located when the bracket in which the index "
                "changes is narrower than this, relative, in the parameter; a bracket "
                "the index jumps by more than one across is narrowed on, to 1/100 of "
                "this, to split crossings that lie close.");
    section.add("Stop at first bifurcation",
                stop_at_first_bifurcation,
                "false",
                Patterns::Bool(),
                "Stop at the first located bifurcation (the onset): report its "
                "parameter, the critical mode's wavenumber and wavelength. With "
                "'Switch branches', each branch stops at its first bifurcation and the "
                "branches switched onto there are followed to theirs (up to 'Maximum "
                "branches'): where the first bifurcation is not the one sought, as "
                "for a flat sheet without gravity, which first bulges axisymmetrically "
                "and ripples later, on the bulged branch.");
    section.add("Switch branches",
                switch_branches,
                "true",
                Patterns::Bool(),
                "At every bifurcation (while 'Maximum branches' leaves room for the "
                "new branches), locate it, start Newton from the critical state plus "
                "and minus 'Switch amplitude' times the critical mode and follow both "
                "new half-branches (see 'Switched halves'). Where several eigenvalues "
                "cross within one step, each bifurcation is located in turn. Index "
                "changes with no room left are listed where they are, not located "
                "(a location costs about ten stability analyses). False: the first "
                "bifurcation of each step is located, and none is switched onto. "
                "Model = axisymmetric: only axisymmetric (m = 0) bifurcations are "
                "switched at; the others are located.");
    section.add(
      "Switched halves",
      [this](const std::string &v) { both_halves = v == "both"; },
      "both",
      Patterns::Selection("both|one"),
      "Which halves of a new branch are followed from a bifurcation: 'both' "
      "(along plus and minus the critical mode) or 'one' (along plus). 'one' "
      "where the two halves are images of each other under a symmetry of "
      "the problem, as at the rippling of an axisymmetric state (the minus "
      "half is the plus half turned by half a wavelength): the other half "
      "repeats it.");
    section.add("Maximum branches",
                max_branches,
                "5",
                Patterns::Integer(1),
                "Most branches followed in all, the first included.");
    section.add("Start at",
                start_at_entry,
                "",
                Patterns::Anything(),
                "Empty: the branches start at the first solution. A value: the first "
                "solution is first carried along its branch to this value of "
                "'Parameter' (Newton in steps), and the branches start there; the "
                "states where switched branches pass the given loads are kept all the "
                "same (see Deflation/'Start from branches'). For loads far beyond the "
                "first bifurcations: start just below them, and the branches that "
                "leave there are followed up to the given loads.");
    section.add("Switch amplitude",
                switch_amplitude,
                "1",
                Patterns::Double(0.0),
                "Arclength (RMS displacement, D0) along the critical mode of the first "
                "step onto a new branch.");
  }

  void
  BranchFollower::Parameters::check()
  {
    start_at =
      start_at_entry.given() ? start_at_entry.value() : std::numeric_limits<double>::quiet_NaN();
    ParameterTools::require(minimum < maximum, "Branches", "Maximum", "must exceed 'Minimum'");
    ParameterTools::require(minimum_step > 0 && minimum_step <= step && step <= maximum_step,
                            "Branches",
                            "Step",
                            "must lie in [Minimum step, Maximum step], with Minimum step > 0");
  }

  BranchFollower::BranchFollower(const Parameters &parameters, const ConditionalOStream &log)
    : parameters(parameters)
    , log(log)
  {}

  double
  BranchFollower::norm(Problem &problem, const BlockVector &u, const double lambda) const
  {
    return std::sqrt(problem.inner(u, u) + parameters.parameter_weight * lambda * lambda);
  }

  bool
  BranchFollower::correct(Problem           &problem,
                          const BlockVector &u0,
                          const double       lambda0,
                          const BlockVector &tu,
                          const double       tlambda,
                          const double       ds,
                          BlockVector       &u,
                          double            &lambda,
                          unsigned int      &iterations) const
  {
    NonlinearSystem &system = problem.system();
    const double     w      = parameters.parameter_weight;
    BlockVector      a(u), b(u), dF(u), rhs(u), d(u);
    for (iterations = 0; iterations <= parameters.max_corrector_iterations; ++iterations)
      {
        problem.set_parameter(lambda);
        const NonlinearSystem::Evaluation e = problem.evaluate(u, true);
        std::ostringstream                why;
        why << std::setprecision(3);
        if (!e.admissible)
          {
            why << "an inadmissible state at iteration " << iterations << " (min det F " << e.min_J
                << ", |F| " << e.residual_norm << ") at " << parameters.parameter << " = "
                << std::setprecision(6) << lambda;
            corrector_failure = why.str();
            return false;
          }
        d = u;
        d -= u0;
        const double N = problem.inner(tu, d) + w * tlambda * (lambda - lambda0) - ds;
        if (e.residual_norm <= problem.tolerance() && std::abs(N) <= 1e-8 * std::max(ds, 1.0))
          return true;
        if (iterations == parameters.max_corrector_iterations)
          {
            why << "|F| " << e.residual_norm << " (tolerance " << problem.tolerance()
                << ") and the arclength condition " << N << " after " << iterations
                << " iterations, min det F " << e.min_J << ", at " << parameters.parameter << " = "
                << std::setprecision(6) << lambda;
            corrector_failure = why.str();
            return false;
          }
        // Keller's bordering: J a = -F, J b = -dF/dlambda, then the constraint.
        a = 0;
        system.solve_for_update(a);
        problem.parameter_derivative(u, dF);
        rhs = dF;
        rhs *= -1.0;
        b = 0;
        system.solve_linear(rhs, b);
        const double dlambda = (-N - problem.inner(tu, a)) / (problem.inner(tu, b) + w * tlambda);
        if (!std::isfinite(dlambda))
          {
            corrector_failure = "a singular bordered system (the parameter update is not finite)";
            return false;
          }
        u += a;
        u.add(dlambda, b);
        lambda += dlambda;
      }
    return false;
  }

  bool
  BranchFollower::solve_at(Problem &problem, BlockVector &x, const double lambda) const
  {
    // With the tangent (0, 1) and no step, the arclength constraint holds
    // the parameter at lambda and the corrector is Newton's method.
    BlockVector  zero(x);
    double       l = lambda;
    unsigned int iterations;
    zero = 0;
    return correct(problem, x, lambda, zero, 1.0, 0.0, x, l, iterations);
  }

  void
  BranchFollower::initial_tangent(Problem           &problem,
                                  const BlockVector &x,
                                  const int          sign,
                                  BlockVector       &tu,
                                  double            &tl) const
  {
    NonlinearSystem &system = problem.system();
    problem.evaluate(x, true);
    BlockVector dF(x), rhs(x);
    problem.parameter_derivative(x, dF);
    rhs = dF;
    rhs *= -1.0;
    tu = 0;
    system.solve_linear(rhs, tu); // du/dlambda
    const double n = norm(problem, tu, 1.0);
    tu *= sign / n;
    tl = sign / n;
  }

  double
  BranchFollower::tangent_lambda(Problem           &problem,
                                 const BlockVector &u,
                                 const BlockVector &tu,
                                 const double       tl) const
  {
    BlockVector t(u);
    double      t_lambda;
    initial_tangent(problem, u, 1, t, t_lambda);
    // Oriented along the step's direction.
    const double along = problem.inner(t, tu) + parameters.parameter_weight * t_lambda * tl;
    return along >= 0 ? t_lambda : -t_lambda;
  }

  BranchFollower::SpecialPoint
  BranchFollower::locate(
    Problem                                                                       &problem,
    const BlockVector                                                             &u0,
    const double                                                                   l0,
    const BlockVector                                                             &tu,
    const double                                                                   tl,
    const double                                                                   ds,
    double                                                                         g0,
    double                                                                         g1,
    const std::function<double(const BlockVector &, double, Stability::Result &)> &g,
    Stability::Result                                                             &at) const
  {
    // Regula falsi (Illinois) on g(s) along the step, from g(0) = g0 to g(ds) = g1.
    double      s0 = 0, s1 = ds, lambda = l0 + ds * tl, previous = l0;
    BlockVector u(u0);
    int         side = 0;
    for (unsigned int iteration = 0; iteration < 40; ++iteration)
      {
        double s = s1 - g1 * (s1 - s0) / (g1 - g0);
        if (!(s > std::min(s0, s1) && s < std::max(s0, s1)))
          s = 0.5 * (s0 + s1);
        u = u0;
        u.add(s, tu);
        lambda = l0 + s * tl;
        unsigned int its;
        if (!correct(problem, u0, l0, tu, tl, s, u, lambda, its))
          break;
        const double value = g(u, lambda, at);
        log << "      locating: " << parameters.parameter << " = " << std::setprecision(8) << lambda
            << ", " << std::setprecision(4) << value << std::endl;
        if ((value > 0) == (g0 > 0))
          {
            s0 = s, g0 = value;
            if (side == -1)
              g1 *= 0.5;
            side = -1;
          }
        else
          {
            s1 = s, g1 = value;
            if (side == 1)
              g0 *= 0.5;
            side = 1;
          }
        if (std::abs(lambda - previous) <= parameters.locate_tolerance * std::abs(lambda))
          break;
        previous = lambda;
      }
    SpecialPoint p;
    p.parameter = lambda;
    p.state     = u;
    return p;
  }

  BranchFollower::SpecialPoint
  BranchFollower::locate_bifurcation(Problem           &problem,
                                     const BlockVector &u0,
                                     const double       l0,
                                     const BlockVector &tu,
                                     const double       tl,
                                     BracketEnd        &begin,
                                     const BracketEnd  &end) const
  {
    // The bracket [s0, s1] along the step keeps the index of the step's start
    // at s0 and another index at s1: the inertia, exact, decides the side, so
    // the bracket closes on the first point where the index changes even when
    // several eigenvalues cross within the step or the crossing mode is not
    // the softest at the start. The eigenvalue that crosses first (the
    // index0-th, 0-based, when the index rises; the one below it when it
    // falls) gives a secant guess on alternate iterations, the others
    // bisect: the bracket at least halves every two iterations.
    const Stability::Result &now    = end.stability;
    const int                index0 = begin.stability.index;
    const unsigned int       k      = now.index > index0 ? index0 : std::max(0, index0 - 1);
    // NaN where not all unstable pairs were computed: then bisection only.
    const auto eigenvalue = [k](const Stability::Result &r) {
      return r.consistent() && k < r.eigenvalues.size() ? r.eigenvalues[k] :
                                                          std::numeric_limits<double>::quiet_NaN();
    };
    double            s0 = begin.s, s1 = end.s, lambda0 = begin.lambda, lambda1 = end.lambda;
    Stability::Result r0 = begin.stability, r1 = now;
    BlockVector       u(u0), x0(begin.state), x1(end.state);
    bool              have_x1 = false, failed = false;
    for (unsigned int iteration = 0; iteration < 40; ++iteration)
      {
        // Narrow enough; a bracket the index jumps by more than one across
        // is narrowed on (to 1/100 of the tolerance) to split crossings that
        // lie close, as the ripples' wavenumbers do at the onset.
        const double width = std::abs(lambda1 - lambda0),
                     scale = std::max(std::abs(lambda1), std::abs(lambda0));
        if (width <= parameters.locate_tolerance * scale &&
            (std::abs(r1.index - index0) <= 1 ||
             width <= 0.01 * parameters.locate_tolerance * scale))
          break;
        const double g0 = eigenvalue(r0), g1 = eigenvalue(r1);
        double       s = 0.5 * (s0 + s1);
        if (iteration % 2 == 1 && std::isfinite(g0) && std::isfinite(g1) && g0 * g1 < 0)
          {
            const double secant = s0 - g0 * (s1 - s0) / (g1 - g0);
            // Kept inside the bracket, away from its ends.
            s = std::clamp(secant, s0 + 0.05 * (s1 - s0), s1 - 0.05 * (s1 - s0));
          }
        u = u0;
        u.add(s, tu);
        double       lambda = l0 + s * tl;
        unsigned int its;
        if (!correct(problem, u0, l0, tu, tl, s, u, lambda, its))
          {
            failed = true;
            break;
          }
        const Stability::Result r = problem.stability(u);
        log << "      locating: " << parameters.parameter << " = " << std::setprecision(8) << lambda
            << ", index " << r.index << ", eigenvalue " << std::setprecision(4) << eigenvalue(r)
            << std::endl;
        if (r.index == index0)
          s0 = s, lambda0 = lambda, r0 = r, x0 = u;
        else
          s1 = s, lambda1 = lambda, r1 = r, x1 = u, have_x1 = true;
      }
    // The end of the bracket whose crossing eigenvalue is nearer zero, at
    // the parameter where the secant through both ends puts the crossing.
    const bool at_end1 =
      have_x1 && !(std::abs(eigenvalue(r1)) >= std::abs(eigenvalue(r0))); // NaN: the far end
    Stability::Result at = at_end1 ? r1 : r0;
    SpecialPoint      p;
    p.state           = at_end1 ? x1 : x0;
    p.state_parameter = at_end1 ? lambda1 : lambda0;
    // A corrector that failed leaves the bracket as it was: not located.
    p.located       = !failed;
    const double g0 = eigenvalue(r0), g1 = eigenvalue(r1);
    p.parameter         = (std::isfinite(g0) && std::isfinite(g1) && g0 * g1 < 0) ?
                            lambda0 - g0 * (lambda1 - lambda0) / (g1 - g0) :
                            0.5 * (lambda0 + lambda1);
    p.parameter_bracket = {lambda0, lambda1};
    p.type              = "bifurcation";
    p.index_before      = index0;
    p.index_after       = r1.index;
    begin               = {s1, r1, x1, lambda1};
    // The crossing eigenvalue's mode (the k-th lowest). Not the one nearest
    // zero: where two crossings lie within one bracket width, the second is
    // located at the first one's state, and the mode nearest zero there
    // would be switched along twice. Without all the unstable pairs, the
    // nearest zero.
    unsigned int chosen = 0;
    for (unsigned int j = 0; j < at.eigenvalues.size(); ++j)
      if (std::abs(at.eigenvalues[j]) < std::abs(at.eigenvalues[chosen]))
        chosen = j;
    if (at.consistent() && k < at.eigenvalues.size())
      chosen = k;
    if (!at.modes.empty() && p.located)
      p.mode = at.modes[std::min<std::size_t>(chosen, at.modes.size() - 1)];
    if (chosen < at.wavenumbers.size())
      {
        p.wavenumber = at.wavenumbers[chosen];
        p.wavelength = problem.wavelength(p.wavenumber);
      }
    else
      std::tie(p.wavenumber, p.wavelength) = problem.wavenumber(p.mode);
    return p;
  }

  std::string
  BranchFollower::csv_header(const std::string &parameter)
  {
    return "branch,point," + parameter +
           ",energy,central_deflection,ripples,ripple_amplitude,index,smallest_eigenvalue,type,"
           "thickness\n";
  }

  std::string
  BranchFollower::csv_row(const Point &p)
  {
    std::ostringstream row;
    row << p.branch << ',' << p.number << ',' << std::setprecision(10) << p.parameter << ','
        << p.measures.energy << ',' << p.measures.central_deflection << ','
        << (p.measures.ripples < 0 ? std::string() : std::to_string(p.measures.ripples)) << ','
        << p.measures.ripple_amplitude << ',' << p.index << ',' << p.smallest_eigenvalue << ','
        << p.type << ',' << p.measures.thickness << '\n';
    return row.str();
  }

  BranchFollower::Result
  BranchFollower::run(Problem                                                       &problem,
                      const BlockVector                                             &x,
                      const double                                                   lambda,
                      const std::function<void(const Point &, const BlockVector &)> &on_point) const
  {
    Result            result;
    std::deque<Start> queue;
    Start             first{x, x, lambda, 0, 0};
    if (std::isfinite(parameters.start_at) && parameters.start_at != lambda)
      {
        AssertThrow(carry(problem, first.x, lambda, parameters.start_at),
                    dealii::ExcMessage("Branches: the first solution could not be carried "
                                       "from " +
                                       parameters.parameter + " = " + std::to_string(lambda) +
                                       " to 'Start at' " + std::to_string(parameters.start_at)));
        first.lambda = parameters.start_at;
      }
    problem.set_parameter(first.lambda);
    initial_tangent(problem, first.x, parameters.direction, first.tangent, first.tangent_lambda);
    queue.push_back(first);
    while (!queue.empty() && result.n_branches < parameters.max_branches)
      {
        const Start start = queue.front();
        queue.pop_front();
        follow(problem, start, lambda, result.n_branches++, queue, result, on_point);
        if (parameters.stop_at_first_bifurcation && !parameters.switch_branches &&
            !result.special_points.empty() && result.special_points.back().type == "bifurcation")
          break;
      }
    problem.set_parameter(lambda);
    log << "Branches: " << result.n_branches << " followed, " << result.crossings.size()
        << " switched branch state(s) at " << parameters.parameter << " = " << lambda
        << ", special points:" << std::endl;
    for (const auto &p : result.special_points)
      {
        log << "  " << p.type << " on branch " << p.branch << " at " << parameters.parameter
            << " = " << std::setprecision(6) << p.parameter << " (index " << p.index_before
            << " -> " << p.index_after << ")";
        if (!p.located)
          log << ", not located (no branch switched onto there)";
        if (p.type == "bifurcation")
          log << ", between " << std::setprecision(6) << p.parameter_bracket.first << " and "
              << p.parameter_bracket.second;
        if (p.wavenumber > 0)
          log << ", critical wavenumber " << p.wavenumber << ", wavelength " << std::setprecision(4)
              << p.wavelength;
        log << std::endl;
      }
    return result;
  }

  bool
  BranchFollower::carry(Problem &problem, BlockVector &x, const double from, const double to) const
  {
    // Steps in the parameter up to the largest an arclength step allows.
    const double largest = parameters.maximum_step / std::sqrt(parameters.parameter_weight);
    const double least   = parameters.minimum_step / std::sqrt(parameters.parameter_weight);
    double       l = from, h = std::min(largest, std::abs(to - from));
    log << "Carrying the first solution from " << parameters.parameter << " = " << from << " to "
        << to << ":" << std::endl;
    while (l != to)
      {
        const double next = std::abs(to - l) <= h ? to : l + (to > l ? h : -h);
        BlockVector  y(x);
        if (solve_at(problem, y, next))
          {
            x = y, l = next;
            h = std::min(1.5 * h, largest);
            log << "    " << parameters.parameter << " = " << std::setprecision(6) << l
                << std::endl;
          }
        else if ((h *= 0.5) < least)
          return false;
      }
    return true;
  }

  void
  BranchFollower::bifurcations_in_step(Problem           &problem,
                                       const BlockVector &u0,
                                       const double       l0,
                                       const BlockVector &tu,
                                       const double       tl,
                                       const BracketEnd  &start,
                                       const BracketEnd  &end,
                                       const unsigned int id,
                                       std::deque<Start> &queue,
                                       Result            &result) const
  {
    const unsigned int halves = parameters.both_halves ? 2 : 1;
    // Branches that can still be followed after those started and queued.
    const auto room = [&]() {
      const unsigned int planned = result.n_branches + queue.size();
      return parameters.max_branches > planned ? parameters.max_branches - planned : 0u;
    };
    // Every bifurcation with room for its branches, or the first only.
    const bool   all     = parameters.switch_branches && !parameters.stop_at_first_bifurcation;
    const int    index   = end.stability.index;
    BracketEnd   begin   = start;
    unsigned int located = 0;
    while (begin.stability.index != index && (all ? room() > 0 : located == 0))
      {
        SpecialPoint p = locate_bifurcation(problem, u0, l0, tu, tl, begin, end);
        p.branch       = id;
        ++located;
        if (parameters.switch_branches && p.mode.size() > 0)
          for (const int sign : {1, -1})
            if ((sign == 1 || halves == 2) && room() > 0)
              {
                // From the bracket's end nearer the crossing, at its parameter.
                Start s{p.state, p.mode, p.state_parameter, 0, id};
                s.tangent *= sign / norm(problem, p.mode, 0);
                queue.push_back(s);
              }
        result.special_points.push_back(std::move(p));
        if (parameters.stop_at_first_bifurcation)
          return;
      }
    if (begin.stability.index != index)
      {
        // Not located (no branch would be switched onto there, or only the
        // first of a step is): the index change is listed where it is,
        // between the last point located and the step's end.
        SpecialPoint p;
        p.type              = "bifurcation";
        p.located           = false;
        p.branch            = id;
        p.parameter_bracket = {begin.lambda, end.lambda};
        p.parameter         = 0.5 * (begin.lambda + end.lambda);
        p.index_before      = begin.stability.index;
        p.index_after       = index;
        result.special_points.push_back(std::move(p));
      }
  }


  void
  BranchFollower::keep_crossing(Problem           &problem,
                                const BlockVector &u0,
                                const double       l0,
                                const BlockVector &tu,
                                const double       tl,
                                const double       ds,
                                const double       l,
                                const double       target,
                                const unsigned int id,
                                Result            &result) const
  {
    // Located on the branch along the step (the corrector keeps it there; a
    // secant between the points can fall nearer another branch), then
    // Newton at the target.
    Stability::Result unused;
    BlockVector       x = locate(
                      problem,
                      u0,
                      l0,
                      tu,
                      tl,
                      ds,
                      l0 - target,
                      l - target,
                      [&](const BlockVector &, const double lambda, Stability::Result &) {
                        return lambda - target;
                      },
                      unused)
                      .state;
    if (solve_at(problem, x, target))
      {
        const double energy = problem.measure(x).energy;
        result.crossings.push_back({id, x, energy});
        log << "    branch " << id << " passes " << parameters.parameter << " = " << target
            << ": state kept (Pi = " << std::setprecision(8) << energy << ")" << std::endl;
      }
    else
      log << "    branch " << id << " passes " << parameters.parameter << " = " << target
          << ": Newton failed there" << std::endl;
    problem.set_parameter(l);
  }

  namespace
  {
    /** Add a point of a branch: to the result, to the caller's on_point and to the log. */
    struct AddPoint
    {
      BranchFollower::Problem                                                       &problem;
      BranchFollower::Result                                                        &result;
      const std::function<void(const BranchFollower::Point &, const BlockVector &)> &on_point;
      const ConditionalOStream                                                      &log;
      const std::string                                                             &parameter;
      const unsigned int                                                             id;

      void
      operator()(const BlockVector       &x,
                 const double             l,
                 const Stability::Result &s,
                 const std::string       &type,
                 const unsigned int       number) const
      {
        using Point = BranchFollower::Point;
        const double smallest =
          s.consistent() ? s.smallest() : std::numeric_limits<double>::quiet_NaN();
        problem.set_parameter(l); // locating a special point moved it

        const Point p{id, number, l, problem.measure(x), s.index, smallest, type};
        result.points.push_back(p);
        if (on_point)
          on_point(p, x);
        log << "    branch " << id << " point " << number << ": " << parameter << " = "
            << std::setprecision(6) << l << ", Pi = " << std::setprecision(8) << p.measures.energy
            << ", index " << s.index << (type == "regular" ? "" : ", " + type) << std::endl;
      }
    };

    /** Say that the first step off a bifurcation went too far along the parameter. */
    void
    log_first_step_halved(const ConditionalOStream &log,
                          const unsigned int        id,
                          const double              distance,
                          const double              ds)
    {
      log << "    branch " << id << ": the first step went " << distance
          << " (more than twice its length " << ds << "): halved" << std::endl;
    }

    /** Halve the arclength step after a failed corrector; true (and said) if the branch ends. */
    bool
    halve_step(const ConditionalOStream &log,
               const unsigned int        id,
               const double              minimum_step,
               const std::string        &why,
               double                   &ds)
    {
      ds *= 0.5;
      if (ds < minimum_step)
        {
          log << "    branch " << id << " ends: the corrector fails down to step " << minimum_step
              << " (last failure: " << why << ")" << std::endl;
          return true;
        }
      return false;
    }

    /** Complete the fold @p p located on branch @p id and add it to the special points. */
    void
    add_fold(BranchFollower::SpecialPoint &p,
             const unsigned int            id,
             const int                     index_before,
             const int                     index_after,
             BranchFollower::Result       &result)
    {
      p.type              = "fold";
      p.parameter_bracket = {p.parameter, p.parameter};
      p.state_parameter   = p.parameter;
      p.branch            = id;
      p.index_before      = index_before;
      p.index_after       = index_after;
      result.special_points.push_back(p);
    }

    /** Step-size control: longer after a quick corrector, shorter after a slow one. */
    void
    adapt_step(const BranchFollower::Parameters &parameters,
               const unsigned int                its,
               const bool                        first_switched_step,
               double                           &ds)
    {
      if (its <= 3)
        ds = std::min(1.5 * ds, parameters.maximum_step);
      else if (its >= 8)
        ds = std::max(0.7 * ds, parameters.minimum_step);
      if (first_switched_step)
        ds = parameters.step;
    }

    /** True (and said) where the branch leaves [Minimum, Maximum] (a start outside may come in). */
    bool
    leaves_range(const BranchFollower::Parameters &parameters,
                 const ConditionalOStream         &log,
                 const unsigned int                id,
                 const double                      l,
                 const double                      tl)
    {
      if ((l < parameters.minimum && tl < 0) || (l > parameters.maximum && tl > 0))
        {
          log << "    branch " << id << " ends: " << parameters.parameter << " left ["
              << parameters.minimum << ", " << parameters.maximum << "]" << std::endl;
          return true;
        }
      return false;
    }
  } // namespace

  void
  BranchFollower::follow(
    Problem                                                       &problem,
    const Start                                                   &start,
    const double                                                   target,
    const unsigned int                                             id,
    std::deque<Start>                                             &queue,
    Result                                                        &result,
    const std::function<void(const Point &, const BlockVector &)> &on_point) const
  {
    BlockVector u0 = start.x, tu = start.tangent, u(start.x), secant(start.x);
    double      l0 = start.lambda, tl = start.tangent_lambda, ds = parameters.step;
    const bool  switched = id > 0;
    if (switched)
      ds = parameters.switch_amplitude;
    problem.set_parameter(l0);
    Stability::Result previous = problem.stability(u0);
    const AddPoint    add{problem, result, on_point, log, parameters.parameter, id};
    log << "Branch " << id
        << (switched ? " (switched from branch " + std::to_string(start.parent) + ")" : "")
        << " from " << parameters.parameter << " = " << l0 << ":" << std::endl;
    add(u0, l0, previous, switched ? "bifurcation" : "start", 0);

    for (unsigned int n = 1; n <= parameters.max_points; ++n)
      {
        double       l         = 0;
        unsigned int its       = 0;
        bool         converged = false;
        while (!converged)
          {
            u = u0;
            u.add(ds, tu);
            l         = l0 + ds * tl;
            converged = correct(problem, u0, l0, tu, tl, ds, u, l, its);
            if (converged && switched && n == 1)
              {
                // The first step off a bifurcation constrains the mode's
                // amplitude only: a corrector that ran far along the
                // parameter left the new branch. Halved four times at most
                // (where the parameter moves in proportion to the amplitude,
                // as at a transcritical bifurcation, the ratio stays).
                secant = u;
                secant -= u0;
                const double distance = norm(problem, secant, l - l0);
                if (distance > 2 * ds && ds > parameters.switch_amplitude / 10)
                  {
                    log_first_step_halved(log, id, distance, ds);
                    corrector_failure = "the first step off the bifurcation left the new branch";
                    converged         = false;
                  }
              }
            if (!converged && halve_step(log, id, parameters.minimum_step, corrector_failure, ds))
              return;
          }
        const Stability::Result now = problem.stability(u);
        secant                      = u;
        secant -= u0;
        double       secant_l = l - l0;
        const double length   = norm(problem, secant, secant_l);
        secant /= length;
        secant_l /= length;

        std::string type   = "regular";
        const bool  turned = secant_l * tl < 0;
        if (turned && !(switched && n == 1))
          {
            // A fold: located where the tangent's parameter component vanishes.
            type                 = "fold";
            Stability::Result at = now;
            SpecialPoint      p  = locate(
              problem,
              u0,
              l0,
              tu,
              tl,
              ds,
              tl,
              tangent_lambda(problem, u, tu, tl),
              [&](const BlockVector &x, double, Stability::Result &) {
                return tangent_lambda(problem, x, tu, tl);
              },
              at);
            add_fold(p, id, previous.index, now.index, result);
          }
        else if (now.index != previous.index && !(switched && n == 1))
          {
            type = "bifurcation";
            bifurcations_in_step(
              problem, u0, l0, tu, tl, {0, previous, u0, l0}, {ds, now, u, l}, id, queue, result);
            if (parameters.stop_at_first_bifurcation)
              {
                add(u, l, now, type, n);
                return;
              }
          }
        add(u, l, now, type, n);
        if (switched && (l0 - target) * (l - target) <= 0 && l != l0)
          keep_crossing(problem, u0, l0, tu, tl, ds, l, target, id, result);
        u0       = u;
        l0       = l;
        tu       = secant;
        tl       = secant_l;
        previous = now;
        adapt_step(parameters, its, switched && n == 1, ds);
        if (leaves_range(parameters, log, id, l, tl))
          return;
      }
    log << "    branch " << id << " ends: 'Maximum points' reached" << std::endl;
  }
} // namespace buckle
