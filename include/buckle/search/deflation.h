// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <cmath>
#include <functional>
#include <vector>

namespace buckle
{
  /**
   * Shifted deflation of known solutions (Farrell et al.; the paper's eq. for
   * G): zeros of G(u) = m(u) F(u) with
   *   m(u) = alpha + sum_i 1 / |u - u_i|^q
   * are the zeros of F less the known u_i. Since m is a scalar, Newton's step
   * for G is the undeflated step du scaled (Sherman-Morrison):
   *   du_G = du / (1 - (grad m . du) / m),
   * so no dense matrix is ever formed. The norm is |v|^2 = (v, v) for the
   * inner product given at construction (Euclidean, L2, H1, ... on the
   * displacement). Works for any vector type with add() and copy.
   */
  template <typename VectorType>
  class Deflation
  {
  public:
    /** (a, b), and the Riesz representer v -> M v of the inner product. */
    using InnerProduct = std::function<double(const VectorType &, const VectorType &)>;
    using Riesz        = std::function<void(const VectorType &, VectorType &)>;

    Deflation(const double power, const double shift, InnerProduct inner, Riesz riesz)
      : power(power)
      , shift(shift)
      , inner(std::move(inner))
      , riesz(std::move(riesz))
    {}

    void
    set_shift(const double alpha)
    {
      shift = alpha;
    }

    double
    get_shift() const
    {
      return shift;
    }

    void
    add_known_solution(const VectorType &u)
    {
      known.push_back(u);
    }

    const std::vector<VectorType> &
    known_solutions() const
    {
      return known;
    }

    /** |v| in the deflation norm. */
    double
    norm(const VectorType &v) const
    {
      return std::sqrt(std::max(inner(v, v), 0.0));
    }

    /** b = M a, the Riesz map of the inner product. */
    void
    riesz_map(const VectorType &a, VectorType &b) const
    {
      riesz(a, b);
    }

    /** |u - u_i| for every known solution. */
    std::vector<double>
    distances(const VectorType &u) const
    {
      std::vector<double> d;
      VectorType          diff(u);
      for (const auto &k : known)
        {
          diff = u;
          diff.add(-1.0, k);
          d.push_back(std::sqrt(std::max(inner(diff, diff), 0.0)));
        }
      return d;
    }

    /** The deflation factor m(u). */
    double
    factor(const VectorType &u) const
    {
      double m = shift;
      for (const double d : distances(u))
        m += std::pow(d, -power);
      return m;
    }

    /**
     * grad m(u) . du, with grad of |v|^{-q} = -q |v|^{-q-2} M v.
     */
    double
    derivative(const VectorType &u, const VectorType &du) const
    {
      double     g = 0;
      VectorType diff(u), Mdiff(u);
      for (const auto &k : known)
        {
          diff = u;
          diff.add(-1.0, k);
          const double d2 = inner(diff, diff);
          riesz(diff, Mdiff);
          g += -power * std::pow(d2, -0.5 * power - 1.0) * inner_euclid(Mdiff, du);
        }
      return g;
    }

    /** The factor 1 / (1 - (grad m . du)/m) that turns du into the deflated step. */
    double
    step_scaling(const VectorType &u, const VectorType &du) const
    {
      return 1.0 / (1.0 - derivative(u, du) / factor(u));
    }

  private:
    // (M v) . du in coefficient space: the derivative of (v, v)^{1/2} in the
    // direction du is (M v) . du / |v|.
    static double
    inner_euclid(const VectorType &a, const VectorType &b)
    {
      return a * b;
    }

    double                  power;
    double                  shift;
    InnerProduct            inner;
    Riesz                   riesz;
    std::vector<VectorType> known;
  };
} // namespace buckle
