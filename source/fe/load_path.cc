// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/load_path.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  /** The defaults: those the entries declare. */
  LoadPath::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  LoadPath::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Load stepping");
    section.add("First load",
                first_load,
                "1e-8",
                Patterns::Double(0.0, 1.0),
                "Load factor of the first step (all loads scale together). Use 1 "
                "to solve at full load directly.");
    section.add("Initial growth factor",
                initial_growth,
                "10",
                Patterns::Double(1.0),
                "Ratio of the second load factor to the first.");
    section.add("Maximum growth factor",
                maximum_growth,
                "10000",
                Patterns::Double(1.0),
                "Largest ratio of successive load factors.");
    section.add("Minimum growth factor",
                minimum_growth,
                "1.01",
                Patterns::Double(1.0),
                "If a failed step shrinks the growth factor below this, the path "
                "fails (the load is too large for the solver).");
    section.add("Easy step iterations",
                easy_iterations,
                "6",
                Patterns::Integer(0),
                "After a step converged in at most this many Newton iterations the "
                "growth factor f becomes f^1.5; a failed step makes it sqrt(f).");
    section.add(
      "Maximum steps", max_steps, "200", Patterns::Integer(1), "Limit on attempted load steps.");
    section.add("Predictor",
                predictor,
                "power law",
                Patterns::Selection("power law|secant|none"),
                "Initial guess of a step from the last two converged states d_k = "
                "x_k - x_ref: 'power law' scales d_k by (load ratio)^beta with beta "
                "fitted to |d_k|/|d_(k-1)| (exact for linear plates and for "
                "membranes); 'secant' extrapolates linearly in the load; 'none' "
                "starts from the last converged state.");
  }

  void
  LoadPath::Parameters::check() const
  {
    ParameterTools::require(first_load > 0, "Load stepping", "First load", "must be positive");
    ParameterTools::require(minimum_growth < initial_growth || first_load == 1,
                            "Load stepping",
                            "Minimum growth factor",
                            "must be below the initial growth factor");
    ParameterTools::require(initial_growth <= maximum_growth,
                            "Load stepping",
                            "Maximum growth factor",
                            "must be at least the initial growth factor");
  }

  LoadPath::LoadPath(const Parameters         &parameters,
                     const NewtonSolver       &newton,
                     const ConditionalOStream &log)
    : parameters(parameters)
    , newton(newton)
    , log(log)
  {}

  namespace
  {
    /** The predictor: @p guess (the reference) plus the displacement extrapolated to @p load. */
    void
    predict(const std::string                                 &predictor,
            const std::vector<std::pair<double, BlockVector>> &history,
            const double                                       load,
            BlockVector                                       &guess)
    {
      const auto &[l1, d1] = history.back();
      double factor        = 1;
      if (predictor == "none")
        factor = 1;
      else if (history.size() == 1)
        factor = load / l1;
      else
        {
          const auto &[l0, d0] = history[history.size() - 2];
          if (predictor == "secant")
            {
              // d = d1 + (d1 - d0) (load - l1) / (l1 - l0)
              const double w = (load - l1) / (l1 - l0);
              guess.add(1.0 + w, d1);
              guess.add(-w, d0);
              factor = 0;
            }
          else
            {
              const double n1 = d1.l2_norm(), n0 = d0.l2_norm();
              double       beta = 1;
              if (n0 > 0 && n1 > 0)
                beta = std::log(n1 / n0) / std::log(l1 / l0);
              beta   = std::clamp(beta, 0.0, 2.0);
              factor = std::pow(load / l1, beta);
            }
        }
      if (factor != 0)
        guess.add(factor, d1);
    }
  } // namespace

  NewtonResult
  LoadPath::run(NonlinearSystem                             &system,
                const BlockVector                           &reference,
                BlockVector                                 &x,
                double                                      &last_load,
                const std::function<void(const LoadStep &)> &on_step) const
  {
    // Converged history: (load, state - reference), newest last.
    std::vector<std::pair<double, BlockVector>> history;
    double                                      growth = parameters.initial_growth;
    // Without external loads the path is trivial: solve at full load.
    double       load = (system.load_scale(1.0) == 0) ? 1.0 : std::min(1.0, parameters.first_load);
    NewtonResult total;
    last_load = 0;
    x         = reference;

    BlockVector guess(x);
    for (unsigned int step = 1;; ++step)
      {
        if (step > parameters.max_steps)
          throw ConvergenceFailure("load path: more than " + std::to_string(parameters.max_steps) +
                                   " load steps without reaching full load (last converged "
                                   "load factor " +
                                   std::to_string(last_load) + ")");

        // Predictor.
        guess = reference;
        if (!history.empty())
          predict(parameters.predictor, history, load, guess);

        log << "  load step " << std::setw(3) << step << ": load factor " << std::scientific
            << std::setprecision(4) << load << std::defaultfloat << std::endl;
        BlockVector        trial(guess);
        const NewtonResult r = newton.solve(system, trial, load);
        total.iterations += r.iterations;
        total.linear_iterations += r.linear_iterations;
        on_step({step, load, r.converged, r.iterations, r.residual});

        if (r.converged)
          {
            x         = trial;
            last_load = load;
            BlockVector d(x);
            d -= reference;
            history.emplace_back(load, d);
            if (history.size() > 2)
              history.erase(history.begin());
            total.residual = r.residual;
            if (load >= 1.0)
              {
                total.converged = true;
                return total;
              }
            if (r.iterations <= parameters.easy_iterations)
              growth = std::min(std::pow(growth, 1.5), parameters.maximum_growth);
            load = std::min(1.0, load * growth);
          }
        else
          {
            log << "    load step " << step << " (load factor " << std::scientific
                << std::setprecision(4) << load << std::defaultfloat << ") failed: " << r.reason
                << std::endl;
            growth = std::sqrt(growth);
            if (growth < parameters.minimum_growth)
              {
                std::ostringstream what;
                what << "load path: Newton failed at load factor " << load << " (load step " << step
                     << ", " << r.reason
                     << ") and the growth factor fell below its minimum; the largest load "
                        "factor that converged is "
                     << last_load;
                throw ConvergenceFailure(what.str());
              }
            load = history.empty() ? load / parameters.initial_growth :
                                     std::min(1.0, history.back().first * growth);
          }
      }
  }
} // namespace buckle
