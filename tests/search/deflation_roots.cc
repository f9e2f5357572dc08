// SPDX-License-Identifier: LGPL-2.1-or-later
// Deflation on small systems with known roots: the deflated Newton step
// equals a finite-difference Newton step on G = m F, and the alpha sweep of
// the paper finds every root of F(x, y) = (x^2 - 1, y^2 - 4) and of a quintic,
// never returning a known root.
#include "test_tools.h"

#include <buckle/search/deflation.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <functional>

using Roots = dealii::Vector<double>;

namespace
{
  struct System
  {
    std::function<Roots(const Roots &)>                      residual;
    std::function<dealii::FullMatrix<double>(const Roots &)> jacobian;
  };

  Roots
  newton_step(const System &s, const Roots &x)
  {
    dealii::FullMatrix<double> J = s.jacobian(x);
    J.gauss_jordan();
    Roots F = s.residual(x), dx(x.size());
    J.vmult(dx, F);
    dx *= -1.0;
    return dx;
  }

  // Deflated Newton from x; true if converged (|F| < 1e-12) in 100 steps.
  bool
  deflated_newton(const System &s, const buckle::Deflation<Roots> &deflation, Roots &x)
  {
    for (unsigned int it = 0; it < 100; ++it)
      {
        if (s.residual(x).l2_norm() < 1e-12)
          return true;
        Roots dx = newton_step(s, x);
        dx *= deflation.step_scaling(x, dx);
        x += dx;
        if (!std::isfinite(x.l2_norm()) || x.l2_norm() > 1e6)
          return false;
      }
    return false;
  }

  std::vector<Roots>
  sweep(const System &s, const Roots &start)
  {
    buckle::Deflation<Roots> deflation(
      1.5,
      1.0,
      [](const Roots &a, const Roots &b) { return a * b; },
      [](const Roots &a, Roots &b) { b = a; });
    std::vector<Roots> found;
    for (double alpha = 1.0; alpha >= 5e-3; alpha *= 2.0 / 3.0)
      {
        deflation.set_shift(alpha);
        Roots guess = found.empty() ? start : found.back();
        bool  reset = false; // SPEC: on failure, once from the first root, fresh perturbation
        while (true)
          {
            Roots x = guess;
            if (!found.empty())
              for (unsigned int i = 0; i < x.size(); ++i)
                x[i] += (i % 2 ? -0.05 : 0.05) * (i + 1) * (reset ? -1 : 1);
            if (!deflated_newton(s, deflation, x))
              {
                if (reset || found.empty())
                  break;
                reset = true;
                guess = found.front();
                continue;
              }
            for (const double d : deflation.distances(x))
              if (d < 1e-6)
                return {}; // a known root returned: deflation failed
            found.push_back(x);
            deflation.add_known_solution(x);
            guess = x;
          }
      }
    return found;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  const System quadratic{[](const Roots &x) {
                           Roots F(2);
                           F[0] = x[0] * x[0] - 1;
                           F[1] = x[1] * x[1] - 4;
                           return F;
                         },
                         [](const Roots &x) {
                           dealii::FullMatrix<double> J(2, 2);
                           J(0, 0) = 2 * x[0];
                           J(1, 1) = 2 * x[1];
                           return J;
                         }};

  // The deflated step against a finite-difference Newton step on G = m F.
  {
    buckle::Deflation<Roots> deflation(
      1.5,
      0.3,
      [](const Roots &a, const Roots &b) { return a * b; },
      [](const Roots &a, Roots &b) { b = a; });
    Roots k(2);
    k[0] = 1;
    k[1] = 2;
    deflation.add_known_solution(k);
    k[0] = -1;
    deflation.add_known_solution(k);
    Roots x(2);
    x[0]   = 0.7;
    x[1]   = 1.3;
    auto G = [&](const Roots &y) {
      Roots g = quadratic.residual(y);
      g *= deflation.factor(y);
      return g;
    };
    dealii::FullMatrix<double> JG(2, 2);
    const double               h = 1e-7;
    for (unsigned int j = 0; j < 2; ++j)
      {
        Roots xp = x, xm = x;
        xp[j] += h;
        xm[j] -= h;
        const Roots gp = G(xp), gm = G(xm);
        for (unsigned int i = 0; i < 2; ++i)
          JG(i, j) = (gp[i] - gm[i]) / (2 * h);
      }
    JG.gauss_jordan();
    Roots fd(2), g = G(x);
    JG.vmult(fd, g);
    fd *= -1.0;
    Roots step = newton_step(quadratic, x);
    step *= deflation.step_scaling(x, step);
    Roots diff = step;
    diff -= fd;
    out << "deflated step vs finite-difference Newton step on G: relative difference "
        << (diff.l2_norm() < 1e-6 * fd.l2_norm() ? "< 1e-6" : "TOO LARGE") << std::endl;
  }

  auto print = [&](const std::string &name, std::vector<Roots> roots) {
    std::sort(roots.begin(), roots.end(), [](const Roots &a, const Roots &b) {
      return a[0] < b[0] || (a[0] == b[0] && a.size() > 1 && a[1] < b[1]);
    });
    out << name << ": " << roots.size() << " roots:";
    for (const auto &r : roots)
      {
        out << " (";
        for (unsigned int i = 0; i < r.size(); ++i)
          out << (i ? ", " : "") << buckle_test::round(r[i], 8);
        out << ")";
      }
    out << std::endl;
  };

  Roots start(2);
  start[0] = 0.3;
  start[1] = 0.2;
  print("x^2 = 1, y^2 = 4", sweep(quadratic, start));

  // (x+2)(x+1)x(x-1)(x-3): five roots.
  const System quintic{[](const Roots &x) {
                         Roots        F(1);
                         const double t = x[0];
                         F[0]           = (t + 2) * (t + 1) * t * (t - 1) * (t - 3);
                         return F;
                       },
                       [](const Roots &x) {
                         dealii::FullMatrix<double> J(1, 1);
                         const double               t = x[0], h = 1e-7;
                         auto                       f = [](double s) {
                           return (s + 2) * (s + 1) * s * (s - 1) * (s - 3);
                         };
                         J(0, 0) = (f(t + h) - f(t - h)) / (2 * h);
                         return J;
                       }};
  Roots        s1(1);
  s1[0] = 0.4;
  print("quintic", sweep(quintic, s1));
}
