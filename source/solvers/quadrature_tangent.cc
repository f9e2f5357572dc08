// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/solvers/quadrature_tangent.h>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    using Number = QuadratureTangent::Number;

    /**
     * The tangent as the symmetric 9 x 9 matrix M(a, b) = A[i][I][k][K] with
     * a = 3 i + I, b = 3 k + K (A_iIkL = A_kKiI for a hyperelastic solid):
     * its upper triangle row by row.
     */
    void
    pack(const Tensor<4, 3> &A, const unsigned int lane, Tensor<1, 45, Number> &packed)
    {
      unsigned int n = 0;
      for (unsigned int a = 0; a < 9; ++a)
        for (unsigned int b = a; b < 9; ++b, ++n)
          packed[n][lane] = A[a / 3][a % 3][b / 3][b % 3];
    }

    /** sum_{d,L} A[k][K][d][L] G[d][L], the packed tangent applied to a displacement gradient. */
    Tensor<2, 3, Number>
    contract(const Tensor<1, 45, Number> &packed, const Tensor<2, 3, Number> &G)
    {
      Number g[9], r[9];
      for (unsigned int a = 0; a < 9; ++a)
        {
          g[a] = G[a / 3][a % 3];
          r[a] = 0.0;
        }
      const Number *m = &packed[0];
      for (unsigned int a = 0; a < 9; ++a)
        {
          r[a] += *m++ * g[a];
          for (unsigned int b = a + 1; b < 9; ++b, ++m)
            {
              r[a] += *m * g[b];
              r[b] += *m * g[a];
            }
        }
      Tensor<2, 3, Number> A_G;
      for (unsigned int a = 0; a < 9; ++a)
        A_G[a / 3][a % 3] = r[a];
      return A_G;
    }
  } // namespace

  QuadratureTangent::QuadratureTangent(const MooneyRivlin &material,
                                       const Tensor<2, 3> &prestretch_gradient)
    : material(material)
    , F_p(unit_symmetric_tensor<3>() + prestretch_gradient)
  {
    // MooneyRivlin shows c1 and c2 through mu = 2 (c1 + c2) and p0 = 2 c1 + 4 c2.
    c2 = 0.5 * (material.reference_pressure() - material.shear_modulus());
    c1 = 0.5 * material.shear_modulus() - c2;
  }

  void
  QuadratureTangent::reinit(const std::size_t n_points, const Storage storage)
  {
    kept_storage      = storage;
    const bool cached = storage == Storage::cached;
    cached_tangent.resize(cached ? n_points : 0);
    cached_JH.resize(cached ? n_points : 0);
    stored_F.resize(cached ? 0 : n_points);
    stored_p.resize(cached ? 0 : n_points);
  }

  void
  QuadratureTangent::set(const std::size_t           index,
                         const Tensor<2, 3, Number> &grad_w,
                         const Number               &p_q,
                         const unsigned int          n_lanes)
  {
    Tensor<2, 3, Number> F;
    Number               p = 0.0;
    for (unsigned int v = 0; v < Number::size(); ++v)
      {
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            F[i][j][v] = F_p[i][j] + (v < n_lanes ? grad_w[i][j][v] : 0.0);
        p[v] = v < n_lanes ? p_q[v] : 0.0;
      }

    if (kept_storage == Storage::recomputed)
      {
        stored_F[index] = F;
        stored_p[index] = p;
        return;
      }
    cached_JH[index] = determinant(F) * transpose(invert(F));
    for (unsigned int v = 0; v < Number::size(); ++v)
      {
        Tensor<2, 3> F_v;
        for (unsigned int i = 0; i < 3; ++i)
          for (unsigned int j = 0; j < 3; ++j)
            F_v[i][j] = F[i][j][v];
        pack(material.tangent(F_v, p[v]), v, cached_tangent[index]);
      }
  }

  void
  QuadratureTangent::apply(const std::size_t           index,
                           const bool                  with_tangent,
                           const Tensor<2, 3, Number> &G,
                           Tensor<2, 3, Number>       &A_G,
                           Tensor<2, 3, Number>       &JH) const
  {
    if (kept_storage == Storage::cached)
      {
        JH = cached_JH[index];
        if (with_tangent)
          A_G = contract(cached_tangent[index], G);
        return;
      }

    // MooneyRivlin::tangent's A applied to G, as the directional derivative of
    //   P = 2 c1 F + 2 c2 (I1 F - F C) - p J F^-T:
    // A : G = 2 c1 G + 2 c2 (2 (F : G) F + I1 G - G C - F G^T F - F F^T G)
    //         - p J ((H : G) H - H G^T H),  H = F^-T.
    const Tensor<2, 3, Number> &F = stored_F[index];
    const Number                J = determinant(F);
    const Tensor<2, 3, Number>  H = transpose(invert(F));
    JH                            = J * H;
    if (!with_tangent)
      return;
    const Tensor<2, 3, Number> Ft = transpose(F);
    const Tensor<2, 3, Number> Gt = transpose(G);
    const Tensor<2, 3, Number> C  = Ft * F;
    const Number               I1 = trace(C);
    const Number               FG = scalar_product(F, G);
    const Number               HG = scalar_product(H, G);
    A_G                           = (2.0 * c1) * G +
          (2.0 * c2) * (2.0 * FG * F + I1 * G - G * C - F * Gt * F - F * (Ft * G)) -
          (stored_p[index] * J) * (HG * H - H * Gt * H);
  }

  Tensor<2, 3, QuadratureTangent::Number>
  QuadratureTangent::apply(const std::size_t index, const Tensor<2, 3, Number> &G) const
  {
    if (kept_storage == Storage::cached)
      return contract(cached_tangent[index], G);
    Tensor<2, 3, Number> A_G, JH;
    apply(index, true, G, A_G, JH);
    return A_G;
  }

  std::size_t
  QuadratureTangent::memory_consumption() const
  {
    return cached_tangent.memory_consumption() + cached_JH.memory_consumption() +
           stored_F.memory_consumption() + stored_p.memory_consumption();
  }
} // namespace buckle
