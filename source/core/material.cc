// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/material.h>
#include <buckle/core/parameter_tools.h>

#include <deal.II/base/patterns.h>

namespace buckle
{
  /** The defaults: those the entries declare. */
  MooneyRivlin::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  MooneyRivlin::Parameters::add_parameters(dealii::ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Material");
    section.add("c1",
                c1,
                "1",
                dealii::Patterns::Double(0.0),
                "Mooney-Rivlin constant c1 (the stress unit). Must be positive.");
    section.add("c2",
                c2,
                "1",
                dealii::Patterns::Double(0.0),
                "Mooney-Rivlin constant c2; 0 gives the neo-Hookean solid. "
                "The paper uses c1 = c2 = 1.");
  }

  void
  MooneyRivlin::Parameters::check() const
  {
    ParameterTools::require(c1 > 0, "Material", "c1", "must be positive");
  }

  MooneyRivlin::MooneyRivlin(const Parameters &parameters)
    : c1(parameters.c1)
    , c2(parameters.c2)
  {}

  double
  MooneyRivlin::strain_energy(const Tensor<2, 3> &F) const
  {
    const Tensor<2, 3> C  = dealii::transpose(F) * F;
    const double       I1 = dealii::trace(C);
    const double       I2 = 0.5 * (I1 * I1 - dealii::scalar_product(C, C));
    return c1 * (I1 - 3.0) + c2 * (I2 - 3.0);
  }

  Tensor<2, 3>
  MooneyRivlin::first_piola_kirchhoff(const Tensor<2, 3> &F, const double p) const
  {
    const Tensor<2, 3> C  = dealii::transpose(F) * F;
    const double       I1 = dealii::trace(C);
    const double       J  = dealii::determinant(F);
    const Tensor<2, 3> H  = dealii::transpose(dealii::invert(F));
    return 2.0 * c1 * F + 2.0 * c2 * (I1 * F - F * C) - p * J * H;
  }

  Tensor<4, 3>
  MooneyRivlin::tangent(const Tensor<2, 3> &F, const double p) const
  {
    const Tensor<2, 3> C   = dealii::transpose(F) * F;
    const Tensor<2, 3> FFt = F * dealii::transpose(F);
    const double       I1  = dealii::trace(C);
    const double       J   = dealii::determinant(F);
    const Tensor<2, 3> H   = dealii::transpose(dealii::invert(F));
    const double       pJ  = p * J;

    Tensor<4, 3> A;
    for (unsigned int i = 0; i < 3; ++i)
      for (unsigned int I = 0; I < 3; ++I)
        for (unsigned int k = 0; k < 3; ++k)
          for (unsigned int K = 0; K < 3; ++K)
            {
              const double dik = (i == k) ? 1.0 : 0.0;
              const double dIK = (I == K) ? 1.0 : 0.0;
              A[i][I][k][K]    = 2.0 * c1 * dik * dIK +
                              2.0 * c2 *
                                (2.0 * F[i][I] * F[k][K] + I1 * dik * dIK - dik * C[K][I] -
                                 F[i][K] * F[k][I] - FFt[i][k] * dIK) -
                              pJ * (H[k][K] * H[i][I] - H[i][K] * H[k][I]);
            }
    return A;
  }
} // namespace buckle
