// SPDX-License-Identifier: LGPL-2.1-or-later
// Modified Newton (Jacobian reuse, 'Deflation/Jacobian reuse'). First, on a
// model system R(u) = u^3 - 8 whose linear solve records the state of the
// Jacobian it uses: with reuse, the full steps that reduce |R| enough are
// followed by steps with that earlier Jacobian, the iteration still
// converges to the root u = 2, with fewer Jacobians than plain Newton, and a
// step solves with a Jacobian of an earlier state only where the log says
// so. Second, the deflation sweep of the small buckling annulus with reuse
// 0.25 (direct solver; with 0.5 its chord steps drift to the residual cap,
// a case of what the parameter's documentation warns of): some deflated
// steps use an earlier Jacobian (the log and the run summary count them,
// alike) and the sweep finds the bulged solution that plain Newton finds
// (tests/annulus_deflation, the same restart perturbation: Pi -24.459,
// central deflection -6.647).
#include "test_tools.h"

#include <buckle/fe/newton_solver.h>

#include <deal.II/base/index_set.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <sstream>

namespace
{
  using buckle::BlockVector;
  using buckle::NonlinearSystem;

  /**
   * R(u) = u^3 - 8 in one unknown (block 0; block 1 plays no part), with a
   * "factorisation" of R'(u) at the last evaluation with the Jacobian that
   * residual-only evaluations keep.
   */
  class CubicSystem : public NonlinearSystem
  {
  public:
    Evaluation
    evaluate(const BlockVector &x, double, bool with_jacobian) override
    {
      u_last = x.block(0)[0];
      if (with_jacobian)
        {
          u_jacobian = u_last;
          ++jacobians;
          factorised = false;
        }
      Evaluation e;
      e.residual_norm = std::abs(residual(u_last));
      return e;
    }

    unsigned int
    solve_for_update(BlockVector &dx) override
    {
      // Only right after an evaluation with the Jacobian (at u_last).
      kept_states_match = kept_states_match && u_jacobian == u_last;
      factorised        = true;
      return update(dx);
    }

    bool
    can_solve_with_earlier_jacobian() const override
    {
      return factorised;
    }

    unsigned int
    solve_with_earlier_jacobian(BlockVector &dx) override
    {
      ++earlier;
      return update(dx);
    }

    unsigned int
    solve_linear(const BlockVector &, BlockVector &) override
    {
      return 0;
    }

    double
    load_scale(double) const override
    {
      return 1;
    }

    static double
    residual(const double u)
    {
      return u * u * u - 8;
    }

    unsigned int jacobians = 0, earlier = 0;
    bool         kept_states_match = true;

  private:
    unsigned int
    update(BlockVector &dx) const
    {
      dx             = 0;
      dx.block(0)[0] = -residual(u_last) / (3 * u_jacobian * u_jacobian);
      dx.compress(dealii::VectorOperation::insert);
      return 1;
    }

    double u_last = 0, u_jacobian = 0;
    bool   factorised = false;
  };

  void
  model(const double reuse)
  {
    buckle::NewtonSolver::Parameters parameters;
    parameters.absolute_tolerance = 1e-12;
    parameters.relative_tolerance = 0;
    parameters.step_tolerance     = 0; // converged by |R| <= 1e-12 only
    parameters.jacobian_reuse     = reuse;
    const dealii::ConditionalOStream silent(std::cout, false);
    const buckle::NewtonSolver       newton(parameters, silent);
    CubicSystem                      system;
    BlockVector                      x(std::vector<dealii::IndexSet>{dealii::complete_index_set(1),
                                                                     dealii::complete_index_set(1)},
                  MPI_COMM_WORLD);
    x                            = 0;
    x.block(0)[0]                = 1.5;
    const buckle::NewtonResult r = newton.solve(system, x, 1.0);
    std::string                kept;
    for (const auto &s : r.steps)
      kept += s.kept_jacobian ? 'k' : 'n';
    const auto logged =
      static_cast<unsigned int>(std::count(kept.begin(), kept.end(), 'k')) == system.earlier;
    buckle_test::output() << "model, reuse " << reuse << ": converged " << r.converged
                          << ", |u - 2| < 1e-12: " << (std::abs(x.block(0)[0] - 2) < 1e-12) << ", "
                          << r.iterations << " steps (" << kept << ": k = earlier Jacobian), "
                          << system.jacobians
                          << " Jacobians; steps marked as they were solved: " << logged
                          << "; new Jacobians at the current state: " << system.kept_states_match
                          << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  model(0);
  model(0.5);
  model(1e-3);

  std::ostringstream log;
  const auto         run    = buckle_test::run(buckle_test::buckling_annulus(R"(
subsection Deflation
  set Jacobian reuse = 0.25
  set Perturbation   = 1
end
)"),
                                    MPI_COMM_WORLD,
                                    &log);
  auto               ranked = run.solutions;
  std::sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) {
    return a.energy.total() < b.energy.total();
  });
  out << "annulus, reuse 0.25: " << run.solutions.size() << " distinct solutions (" << run.n_dofs
      << " DoFs), by energy:" << std::endl;
  for (const auto &r : ranked)
    out << "  " << (r.minimum_energy ? '*' : ' ') << " id " << r.id << ": Pi "
        << buckle_test::round(r.energy.total(), 5) << ", central deflection "
        << buckle_test::round(r.central_deflection, 4) << ", found by " << r.found_by << std::endl;
  // The deflated solves' lines: "N iterations (K with an earlier Jacobian)".
  const std::string text = log.str();
  const std::regex  solve_line(
    R"(deflation: alpha [0-9.e+-]+, (\d+) iterations( \((\d+) with an earlier Jacobian\))?)");
  unsigned int iterations = 0, kept = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), solve_line);
       it != std::sregex_iterator();
       ++it)
    {
      iterations += std::stoi((*it)[1]);
      kept += (*it)[3].matched ? std::stoi((*it)[3]) : 0;
    }
  unsigned int summarised = 0;
  for (const auto &solve : run.search->sweep.solves)
    summarised += solve.earlier_jacobians;
  out << "deflated steps with an earlier Jacobian: " << (kept > 0 ? "some" : "none")
      << ", fewer than all: " << (kept < iterations ? "yes" : "no")
      << ", the run summary's count as the log's: " << (summarised == kept ? "yes" : "no")
      << std::endl;
}
