#include <buckle/deflation_sweep.h>
#include <buckle/parameters.h>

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

  void
  DeflationSweep::Parameters::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Deflation");
    prm.declare_entry("Enabled",
                      "false",
                      Patterns::Bool(),
                      "Search for further equilibria by deflation after the first one.");
    prm.declare_entry("Power",
                      "1.5",
                      Patterns::Double(0.0),
                      "q in m(u) = alpha + sum 1/|u - u_i|^q (the norm: Euclidean, over the "
                      "displacement coefficients).");
    prm.declare_entry("Initial shift", "1", Patterns::Double(0.0), "alpha_0.");
    prm.declare_entry("Shift ratio",
                      "0.6666666666666666",
                      Patterns::Double(0.0, 1.0),
                      "r in alpha_n = r alpha_(n-1), applied when the solver fails.");
    prm.declare_entry("Minimum shift",
                      "5e-3",
                      Patterns::Double(0.0),
                      "The sweep stops when alpha falls below this.");
    prm.declare_entry("Maximum iterations",
                      "300",
                      Patterns::Integer(1),
                      "Newton iteration limit for one deflated solve.");
    prm.declare_entry("Residual cap",
                      "10",
                      Patterns::Double(0.0),
                      "A deflated solve fails, and the next one restarts from the first "
                      "solution, when the undeflated residual exceeds this times the "
                      "norm of the external force.");
    prm.declare_entry("Perturbation",
                      "0.1",
                      Patterns::Double(0.0),
                      "Size (in D0) of the restart perturbation: a smooth out-of-plane "
                      "field, constant through the thickness, made of the 8 x 8 lowest "
                      "Fourier modes over the mesh's bounding box with pseudo-random "
                      "amplitudes (decaying with the mode number) and phases; a new one "
                      "for every restart, the same on any number of ranks.");
    prm.declare_entry("Minimum step length",
                      "0.0625",
                      Patterns::Double(0.0, 1.0),
                      "Damping: the deflated step is halved while it makes det F <= 0 or "
                      "|G| grow, down to this length, and then taken anyway if admissible.");
    prm.declare_entry("Log iterations",
                      "false",
                      Patterns::Bool(),
                      "Log every deflated Newton iteration: |F|, the deflation factor m, "
                      "the step scaling 1/(1 - grad m . du / m), |du| and the distance to "
                      "the nearest known solution.");
    prm.declare_entry("Maximum solutions",
                      "50",
                      Patterns::Integer(1),
                      "Stop after this many distinct solutions.");
    prm.leave_subsection();
  }

  void
  DeflationSweep::Parameters::parse_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("Deflation");
    enabled        = prm.get_bool("Enabled");
    power          = prm.get_double("Power");
    initial_shift  = prm.get_double("Initial shift");
    shift_ratio    = prm.get_double("Shift ratio");
    minimum_shift  = prm.get_double("Minimum shift");
    max_iterations = prm.get_integer("Maximum iterations");
    residual_cap   = prm.get_double("Residual cap");
    perturbation   = prm.get_double("Perturbation");
    minimum_step   = prm.get_double("Minimum step length");
    max_solutions  = prm.get_integer("Maximum solutions");
    log_iterations = prm.get_bool("Log iterations");
    prm.leave_subsection();
    ParameterTools::require(power > 0, "Deflation", "Power", "must be positive");
    ParameterTools::require(initial_shift > 0, "Deflation", "Initial shift", "must be positive");
    ParameterTools::require(shift_ratio > 0 && shift_ratio < 1, "Deflation", "Shift ratio",
                            "must lie strictly between 0 and 1");
  }

  DeflationSweep::DeflationSweep(const Parameters &        parameters,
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
  DeflationSweep::perturbed(const Problem &problem, const BlockVector &x, const unsigned int seed) const
  {
    const BoundingBox<3> box = GridTools::compute_bounding_box(problem.triangulation);
    BlockVector          field(x);
    VectorTools::interpolate(problem.mapping,
                             problem.dof_handler,
                             SmoothPerturbation(box, seed, parameters.perturbation),
                             field);
    problem.constraints.set_zero(field); // keep the Dirichlet values
    BlockVector y = x;
    y.add(1.0, field);
    return y;
  }

  bool
  DeflationSweep::solve(NonlinearSystem &              system,
                        const Deflation<BlockVector> &deflation,
                        BlockVector &                  x,
                        Found &                        found,
                        bool &                         capped) const
  {
    const double scale     = system.load_scale(1.0);
    const double tolerance = std::max(absolute_tolerance, relative_tolerance * scale);
    const double cap       = parameters.residual_cap * scale;
    capped                 = false;

    BlockVector dx(x), trial(x);
    NonlinearSystem::Evaluation current = system.evaluate(x, 1.0, true);
    for (found.iterations = 0; found.iterations < parameters.max_iterations; ++found.iterations)
      {
        found.residual = current.residual_norm;
        if (!current.admissible)
          return false;
        if (current.residual_norm <= tolerance)
          return true;
        if (current.residual_norm > cap)
          {
            capped = true;
            return false;
          }
        system.solve_for_update(dx);
        const double tau = deflation.step_scaling(x, dx);
        dx *= tau;
        if (parameters.log_iterations)
          {
            const auto d = deflation.distances(x);
            log << "      deflated Newton " << std::setw(3) << found.iterations + 1 << "  |F| "
                << std::scientific << std::setprecision(3) << current.residual_norm << "  m "
                << deflation.factor(x) << "  step scaling " << tau << "  |du| "
                << dx.block(0).l2_norm() << "  nearest known "
                << *std::min_element(d.begin(), d.end()) << std::defaultfloat << std::endl;
          }

        // Halve while |G| grows or det F <= 0; take the shortest admissible
        // step if none decreases |G|. The system keeps the Jacobian of the
        // last evaluation, so the accepted state is evaluated last.
        const double                G        = deflation.factor(x) * current.residual_norm;
        double                      accepted = 0, last = 0;
        NonlinearSystem::Evaluation accepted_evaluation;
        for (double step = 1.0; step >= parameters.minimum_step; step *= 0.5)
          {
            trial = x;
            trial.add(step, dx);
            const NonlinearSystem::Evaluation next = system.evaluate(trial, 1.0, true);
            last                                   = step;
            if (!next.admissible)
              continue;
            accepted            = step;
            accepted_evaluation = next;
            if (deflation.factor(trial) * next.residual_norm < G)
              break;
          }
        if (accepted == 0)
          return false;
        x.add(accepted, dx);
        current = (last == accepted) ? accepted_evaluation : system.evaluate(x, 1.0, true);
      }
    found.residual = current.residual_norm;
    return current.residual_norm <= tolerance;
  }

  void
  DeflationSweep::run(NonlinearSystem &                                                 system,
                      const Problem &                                                   problem,
                      const BlockVector &                                               first,
                      const std::function<Verdict(const BlockVector &, const Found &)> &classify) const
  {
    // The norm is Euclidean over the displacement coefficients.
    Deflation<BlockVector> deflation(
      parameters.power,
      parameters.initial_shift,
      [](const BlockVector &a, const BlockVector &b) { return a.block(0) * b.block(0); },
      [](const BlockVector &a, BlockVector &b) {
        b          = a;
        b.block(1) = 0;
      });
    deflation.add_known_solution(first);

    unsigned int seed = 1, n_new = 0;
    BlockVector  base = first;
    Timer        timer;
    for (double alpha = parameters.initial_shift; alpha >= parameters.minimum_shift;
         alpha *= parameters.shift_ratio)
      {
        deflation.set_shift(alpha);
        while (true)
          {
            timer.restart();
            BlockVector x = perturbed(problem, base, seed++);
            Found       found{alpha, 0, 0};
            bool        capped    = false;
            const bool  converged = solve(system, deflation, x, found, capped);
            log << "  deflation: alpha " << std::setprecision(4) << alpha << ", "
                << found.iterations << " iterations, |F| " << std::scientific
                << std::setprecision(3) << found.residual << std::defaultfloat << ", "
                << std::setprecision(3) << timer.wall_time() << " s: "
                << (converged ? "converged" : capped ? "residual cap, reset" : "failed")
                << std::endl;
            if (!converged)
              {
                if (capped)
                  base = first;
                break;
              }
            deflation.add_known_solution(x);
            if (classify(x, found) == Verdict::new_solution)
              {
                ++n_new;
                base = x;
                if (n_new + 1 >= parameters.max_solutions)
                  return;
              }
          }
      }
  }
} // namespace buckle
