// SPDX-License-Identifier: LGPL-2.1-or-later
// Several bifurcations within one continuation step: the diagonal system
// F_i = g_i u_i + u_i^3 with g_i = (a_i - lambda) + 2 (a_i - lambda)^2 (six
// unknowns) has the trivial branch u = 0, whose eigenvalues g_i cross zero
// at lambda = a_i (curved, so that a secant does not land on them), where
// the pitchforks u_i^2 = -g_i (i alone nonzero) leave it. With
// a = 1, 1.02, 1.04, ... and a first step from 0.9 to 1.1, three
// eigenvalues cross in one step. The follower must locate each bifurcation
// in turn while 'Maximum branches' leaves room for its new branches, switch
// onto each along the right mode (branch k + 1 moves u_k only), and list
// the index change it has no room for, unlocated, in the step's bracket.
// With 'Stop at first bifurcation', each branch stops at its first. With
// 'Start at', the branches start elsewhere than the given state, and the
// switched branch's state at the given parameter is kept.
#include "test_tools.h"

#include <buckle/branches/branch_follower.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>

namespace
{
  using buckle::BlockVector;

  constexpr unsigned int N    = 6;
  const double           a[N] = {1.0, 1.02, 1.04, 3.0, 4.0, 5.0};

  /** The trivial branch's eigenvalue g_i at @p lambda, and its derivative in lambda. */
  double
  g(const unsigned int i, const double lambda)
  {
    return (a[i] - lambda) + 2 * (a[i] - lambda) * (a[i] - lambda);
  }
  double
  dg(const unsigned int i, const double lambda)
  {
    return -1 - 4 * (a[i] - lambda);
  }

  /** The diagonal equations, solved exactly; eigenpairs are the unit vectors. */
  class Pitchforks : public buckle::NonlinearSystem, public buckle::BranchFollower::Problem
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
      double norm = 0;
      for (unsigned int i = 0; i < N; ++i)
        {
          residual[i] = g(i, lambda) * x(i) + std::pow(x(i), 3);
          diagonal[i] = g(i, lambda) + 3 * x(i) * x(i);
          norm += residual[i] * residual[i];
        }
      Evaluation e;
      e.residual_norm = std::sqrt(norm);
      return e;
    }
    unsigned int
    solve_for_update(BlockVector &dx) override
    {
      for (unsigned int i = 0; i < N; ++i)
        dx(i) = -residual[i] / diagonal[i];
      dx.compress(dealii::VectorOperation::insert);
      return 1;
    }
    unsigned int
    solve_linear(const BlockVector &b, BlockVector &x) override
    {
      for (unsigned int i = 0; i < N; ++i)
        x(i) = b(i) / diagonal[i];
      x.compress(dealii::VectorOperation::insert);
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
        dF(i) = dg(i, lambda) * x(i);
      dF.compress(dealii::VectorOperation::insert);
    }
    double
    inner(const BlockVector &u, const BlockVector &v) const override
    {
      return (u * v) / N;
    }
    buckle::Stability::Result
    stability(const BlockVector &x) override
    {
      evaluate(x, 1, true);
      std::vector<unsigned int> order(N);
      std::iota(order.begin(), order.end(), 0);
      std::sort(order.begin(), order.end(), [&](auto i, auto j) {
        return diagonal[i] < diagonal[j];
      });
      buckle::Stability::Result r;
      r.computed = true;
      r.index    = std::count_if(diagonal, diagonal + N, [](double d) { return d < 0; });
      for (const unsigned int i : order)
        {
          r.eigenvalues.push_back(diagonal[i]);
          r.residuals.push_back(0);
          r.modes.push_back(make_vector());
          r.modes.back()(i) = 1;
          r.modes.back().compress(dealii::VectorOperation::insert);
          r.negative_eigenvalues += diagonal[i] < 0;
        }
      return r;
    }
    buckle::BranchFollower::Measures
    measure(const BlockVector &x) override
    {
      // The component that moved most: which pitchfork a state is on.
      buckle::BranchFollower::Measures m;
      m.ripples = 0;
      for (unsigned int i = 1; i < N; ++i)
        if (std::abs(x(i)) > std::abs(x(m.ripples)))
          m.ripples = i;
      m.ripple_amplitude = x(m.ripples);
      // The size of all the others (central_deflection: a field this test reuses).
      for (unsigned int i = 0; i < N; ++i)
        if (i != m.ripples)
          m.central_deflection += x(i) * x(i);
      m.central_deflection = std::sqrt(m.central_deflection);
      return m;
    }
    double
    tolerance() const override
    {
      return 1e-10;
    }

  private:
    double lambda = 0;
    double residual[N], diagonal[N];
  };

  /** The follower's settings of every run: from 0.9 by steps of 0.2 (three crossings in the first).
   */
  buckle::BranchFollower::Parameters
  settings(const bool both_halves, const unsigned int branches)
  {
    buckle::BranchFollower::Parameters parameters;
    parameters.parameter        = "lambda";
    parameters.step             = 0.2;
    parameters.maximum_step     = 0.2;
    parameters.parameter_weight = 1;
    parameters.minimum          = 0.5;
    parameters.maximum          = 1.15;
    parameters.max_points       = 20;
    parameters.switch_amplitude = 0.02;
    parameters.both_halves      = both_halves;
    parameters.max_branches     = branches;
    return parameters;
  }

  /** The special points and branches of a run with @p halves and @p branches. */
  void
  report(std::ostream      &out,
         const bool         both_halves,
         const unsigned int branches,
         const bool         stop_at_first    = false,
         const double       locate_tolerance = 0)
  {
    buckle::BranchFollower::Parameters parameters = settings(both_halves, branches);
    parameters.stop_at_first_bifurcation          = stop_at_first;
    if (locate_tolerance > 0)
      parameters.locate_tolerance = locate_tolerance;
    const dealii::ConditionalOStream quiet(std::cout, false);
    const buckle::BranchFollower     follower(parameters, quiet);
    Pitchforks                       problem;
    const auto                       result = follower.run(problem, problem.make_vector(), 0.9);

    unsigned int on_branch0 = 0;
    for (const auto &p : result.points)
      on_branch0 += p.branch == 0;
    out << "Switched halves " << (both_halves ? "both" : "one") << ", Maximum branches " << branches
        << (stop_at_first ? ", Stop at first bifurcation" : "")
        << (locate_tolerance > 0 ? ", Locate tolerance " + std::to_string(locate_tolerance) : "")
        << ": " << result.n_branches << " followed, " << on_branch0 << " point(s) on branch 0"
        << std::endl;
    for (const auto &p : result.special_points)
      if (p.branch == 0 || stop_at_first)
        {
          out << "  branch " << p.branch << ": ";
          out << (p.located ? "located" : "unlocated") << " bifurcation, index " << p.index_before
              << " -> " << p.index_after;
          const auto [low, high] =
            std::minmax(p.parameter_bracket.first, p.parameter_bracket.second);
          // The index turns from k to k + 1 at a_k on the trivial branch, at
          // a_(k+1) on the pitchfork of u_0 (whose own direction is stable).
          const unsigned int i = p.index_before + (p.branch > 0 ? 1 : 0);
          const double       c = a[i];
          // An unlocated bracket starts past the bifurcation located before.
          const double tolerance = std::max(1e-3, locate_tolerance);
          const bool   near      = p.located ? std::abs(p.parameter - c) <= tolerance * c :
                                               low <= c && c <= high && (i == 0 || low > a[i - 1]);
          out << (p.located ? ", at a_" : ", in its bracket a_") << i << ": "
              << (near ? "yes" : "NO") << std::endl;
        }
    // Each switched branch moves one unknown only: the critical mode's;
    // no two move the same one the same way.
    std::set<std::pair<double, bool>> moves;
    for (unsigned int b = 1; b < result.n_branches; ++b)
      {
        double moved = -1, amplitude = 0;
        bool   one = true;
        for (const auto &p : result.points)
          if (p.branch == b && p.number > 0)
            {
              one = one && (moved < 0 || moved == p.measures.ripples) &&
                    p.measures.central_deflection < 1e-8;
              moved     = p.measures.ripples;
              amplitude = p.measures.ripple_amplitude;
            }
        out << "  branch " << b << ": u_" << moved << " alone, sign " << (amplitude > 0 ? "+" : "-")
            << ": " << (one ? "yes" : "NO") << std::endl;
        moves.insert({moved, amplitude > 0});
      }
    out << "  each switched branch along its own mode: "
        << (moves.size() + 1 == result.n_branches ? "yes" : "NO") << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  report(out, false, 3);
  report(out, true, 3);
  report(out, true, 5);
  // Each branch to its first bifurcation: the trivial one to a_0, the
  // pitchfork u_0 switched onto there to a_1, where its index changes.
  report(out, false, 2, true);
  // A tolerance wider than the crossings lie apart: the brackets are
  // narrowed only until each holds one crossing, so the second and the
  // third are located at the same state (the second's upper end, where
  // u_1's eigenvalue is nearer zero than u_2's), and each must still be
  // switched along its own mode (u_1, then u_2).
  report(out, false, 4, false, 0.1);

  // 'Start at': the trivial state given at lambda = 1.1 (beyond the three
  // bifurcations) is carried down to 0.9 and followed from there; the
  // pitchfork of u_0 switched onto at a_0 passes the given 1.1 with
  // u_0^2 = -g_0(1.1): that state is kept.
  buckle::BranchFollower::Parameters parameters = settings(false, 2);
  parameters.start_at                           = 0.9;
  const dealii::ConditionalOStream quiet(std::cout, false);
  const buckle::BranchFollower     follower(parameters, quiet);
  Pitchforks                       problem;
  const auto                       result = follower.run(problem, problem.make_vector(), 1.1);
  out << "Start at 0.9, given 1.1: branch 0 starts at " << result.points.front().parameter << "; "
      << result.crossings.size() << " state(s) kept at 1.1";
  for (const auto &c : result.crossings)
    out << ", branch " << c.branch << " with u_0 = sqrt(-g_0(1.1)): "
        << (std::abs(std::abs(c.state(0)) - std::sqrt(-g(0, 1.1))) < 1e-8 ? "yes" : "NO");
  out << std::endl;
}
