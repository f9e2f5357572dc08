// SPDX-License-Identifier: LGPL-2.1-or-later
// Pseudo-arclength continuation through a fold: the 1-D Bratu problem
// -u'' = lambda exp(u) on (0, 1), u(0) = u(1) = 0, by second-order finite
// differences on 400 interior points. Its branch from u = 0 turns at
// lambda* = 3.51383 (the continuum value; the grid's differs by about 1e-5)
// and goes back towards lambda = 0 with u growing; the lower half is stable
// (index 0), the upper half has index 1. The follower must pass the fold,
// locate it to 1e-3 and see the index change there.
#include "test_tools.h"

#include <buckle/branches/branch_follower.h>

#include <cmath>

namespace
{
  using buckle::BlockVector;

  constexpr unsigned int N = 400;
  constexpr double       h = 1.0 / (N + 1);

  /** The finite-difference equations, with a tridiagonal (Thomas) solver. */
  class Bratu : public buckle::NonlinearSystem, public buckle::BranchFollower::Problem
  {
  public:
    BlockVector
    make_vector() const
    {
      BlockVector v;
      v.reinit(std::vector<dealii::IndexSet>{dealii::complete_index_set(N)}, MPI_COMM_WORLD);
      return v;
    }

    // NonlinearSystem
    Evaluation
    evaluate(const BlockVector &x, double, bool) override
    {
      u.resize(N);
      for (unsigned int i = 0; i < N; ++i)
        u[i] = x(i);
      residual.assign(N, 0);
      diagonal.assign(N, 0);
      double norm = 0;
      for (unsigned int i = 0; i < N; ++i)
        {
          const double left  = i > 0 ? u[i - 1] : 0;
          const double right = i + 1 < N ? u[i + 1] : 0;
          residual[i]        = (2 * u[i] - left - right) / (h * h) - lambda * std::exp(u[i]);
          diagonal[i]        = 2 / (h * h) - lambda * std::exp(u[i]);
          norm += residual[i] * residual[i];
        }
      Evaluation e;
      e.residual_norm = std::sqrt(norm);
      return e;
    }
    unsigned int
    solve_for_update(BlockVector &dx) override
    {
      std::vector<double> rhs(N);
      for (unsigned int i = 0; i < N; ++i)
        rhs[i] = -residual[i];
      thomas(rhs, dx);
      return 1;
    }
    unsigned int
    solve_linear(const BlockVector &b, BlockVector &x) override
    {
      std::vector<double> rhs(N);
      for (unsigned int i = 0; i < N; ++i)
        rhs[i] = b(i);
      thomas(rhs, x);
      return 1;
    }
    double
    load_scale(double) const override
    {
      return 1;
    }

    // BranchFollower::Problem
    buckle::NonlinearSystem &
    system() override
    {
      return *this;
    }
    void
    set_parameter(const double l) override
    {
      lambda = l;
    }
    void
    parameter_derivative(const BlockVector &x, BlockVector &dF) override
    {
      for (unsigned int i = 0; i < N; ++i)
        dF(i) = -std::exp(x(i));
      dF.compress(dealii::VectorOperation::insert);
    }
    double
    inner(const BlockVector &a, const BlockVector &b) const override
    {
      return (a * b) / N;
    }
    buckle::Stability::Result
    stability(const BlockVector &x) override
    {
      evaluate(x, 1, true);
      // Sturm counts of the symmetric tridiagonal Jacobian: the index, and
      // the two smallest eigenvalues by bisection (the mass is h I).
      buckle::Stability::Result r;
      r.computed = true;
      r.index    = below(0);
      for (unsigned int k = 0; k < 2; ++k)
        {
          double lo = -4 / (h * h), hi = 4 / (h * h);
          for (unsigned int it = 0; it < 200; ++it)
            {
              const double mid           = 0.5 * (lo + hi);
              (below(mid) > k ? hi : lo) = mid;
            }
          r.eigenvalues.push_back(0.5 * (lo + hi));
          r.residuals.push_back(0);
          r.negative_eigenvalues += r.eigenvalues.back() < 0;
        }
      return r;
    }
    buckle::BranchFollower::Measures
    measure(const BlockVector &x) override
    {
      buckle::BranchFollower::Measures m;
      m.central_deflection = x(N / 2);
      return m;
    }
    double
    tolerance() const override
    {
      return 1e-8;
    }

  private:
    /** How many eigenvalues of the Jacobian lie below @p sigma (Sturm sequence). */
    unsigned int
    below(const double sigma) const
    {
      unsigned int count = 0;
      double       d     = 1;
      for (unsigned int i = 0; i < N; ++i)
        {
          const double off = i > 0 ? 1 / (h * h) : 0;
          d                = diagonal[i] - sigma - (i > 0 ? off * off / d : 0);
          if (d == 0)
            d = 1e-300;
          count += d < 0;
        }
      return count;
    }
    void
    thomas(std::vector<double> rhs, BlockVector &x) const
    {
      const double        off = -1 / (h * h);
      std::vector<double> c(N), d(N);
      c[0] = off / diagonal[0];
      d[0] = rhs[0] / diagonal[0];
      for (unsigned int i = 1; i < N; ++i)
        {
          const double m = diagonal[i] - off * c[i - 1];
          c[i]           = off / m;
          d[i]           = (rhs[i] - off * d[i - 1]) / m;
        }
      for (int i = N - 1; i >= 0; --i)
        {
          const double v = d[i] - (i + 1 < int(N) ? c[i] * x(i + 1) : 0.0);
          x(i)           = v;
        }
      x.compress(dealii::VectorOperation::insert);
    }

    double              lambda = 0;
    std::vector<double> u, residual, diagonal;
  };
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  buckle::BranchFollower::Parameters parameters;
  parameters.parameter        = "lambda";
  parameters.step             = 0.5;
  parameters.maximum_step     = 1.0;
  parameters.parameter_weight = 1;
  parameters.minimum          = 1;
  parameters.maximum          = 10;
  parameters.max_points       = 200;
  parameters.switch_branches  = false;
  const dealii::ConditionalOStream quiet(std::cout, false);
  const buckle::BranchFollower     follower(parameters, quiet);
  Bratu                            bratu;
  const BlockVector                zero   = bratu.make_vector();
  const auto                       result = follower.run(bratu, zero, 0.0);

  double       largest = 0;
  unsigned int lower = 0, upper = 0;
  bool         past_fold = false;
  for (const auto &p : result.points)
    {
      largest   = std::max(largest, p.parameter);
      past_fold = past_fold || p.type == "fold";
      (past_fold ? upper : lower) += (p.index == (past_fold ? 1 : 0));
    }
  out << "points: " << result.points.size() << ", special points: " << result.special_points.size()
      << std::endl;
  for (const auto &s : result.special_points)
    out << s.type << " at lambda = " << buckle_test::round(s.parameter, 5)
        << ", within 1e-3 of 3.51383: "
        << (std::abs(s.parameter - 3.51383) <= 1e-3 * 3.51383 ? "yes" : "NO") << ", index "
        << s.index_before << " -> " << s.index_after << std::endl;
  out << "largest lambda on the branch below the located fold: "
      << (largest <= result.special_points.front().parameter * (1 + 1e-6) ? "yes" : "NO")
      << std::endl;
  out << "the branch returns below lambda = 1 past the fold: "
      << (result.points.back().parameter < 1 && past_fold ? "yes" : "NO") << std::endl;
  out << "every point before the fold has index 0, after it index 1: "
      << (lower + upper == result.points.size() ? "yes" : "NO") << std::endl;
}
