// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <cstddef>
#include <vector>

namespace buckle
{
  /**
   * Modified Gram-Schmidt for any vector type, the inner product and the
   * vector update given as callables: @p inner(a, b) and
   * @p subtract(v, c, b) (v -= c b). Used for the M-orthonormal soft modes of
   * the deflation restarts, PETSc's near-null space, and the columns of the
   * PETSc column level's prolongator.
   */
  namespace GramSchmidt
  {
    /**
     * Remove from @p v its components along @p basis[0], ..., @p basis[n-1]
     * (orthonormal), @p passes times; adds each coefficient to
     * (*@p coefficients)[l] if given.
     */
    template <typename Vector, typename Inner, typename Subtract>
    void
    orthogonalise(Vector                    &v,
                  const std::vector<Vector> &basis,
                  const std::size_t          n,
                  const Inner               &inner,
                  const Subtract            &subtract,
                  const unsigned int         passes       = 1,
                  std::vector<double>       *coefficients = nullptr)
    {
      for (unsigned int pass = 0; pass < passes; ++pass)
        for (std::size_t l = 0; l < n; ++l)
          {
            const double c = inner(v, basis[l]);
            subtract(v, c, basis[l]);
            if (coefficients)
              (*coefficients)[l] += c;
          }
    }

    /** Orthonormalise @p vectors in turn; @p normalise(v) scales v to unit norm. */
    template <typename Vector, typename Inner, typename Subtract, typename Normalise>
    void
    orthonormalise(std::vector<Vector> &vectors,
                   const Inner         &inner,
                   const Subtract      &subtract,
                   const Normalise     &normalise)
    {
      for (std::size_t k = 0; k < vectors.size(); ++k)
        {
          orthogonalise(vectors[k], vectors, k, inner, subtract);
          normalise(vectors[k]);
        }
    }
  } // namespace GramSchmidt
} // namespace buckle
