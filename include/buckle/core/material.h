// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/tensor.h>

namespace buckle
{
  using dealii::Tensor;

  /**
   * The incompressible Mooney-Rivlin solid of the paper,
   *   W(F) = c1 (I1 - 3) + c2 (I2 - 3),
   * with the constraint J = 1 imposed by the hydrostatic pressure p:
   *   P = 2 c1 F + 2 c2 (I1 F - F C) - p J F^{-T}.
   * Evaluates energy, stress and the consistent tangent dP/dF at one material
   * point; it knows nothing of finite elements.
   */
  class MooneyRivlin
  {
  public:
    struct Parameters
    {
      Parameters();

      double c1;
      double c2;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check() const;
    };

    explicit MooneyRivlin(const Parameters &parameters);

    /** Strain energy density W(F) per unit reference volume. */
    double
    strain_energy(const Tensor<2, 3> &F) const;

    /** First Piola-Kirchhoff stress. */
    Tensor<2, 3>
    first_piola_kirchhoff(const Tensor<2, 3> &F, double p) const;

    /**
     * The tangent A_{iJkL} = dP_{iJ}/dF_{kL} at fixed p. The pressure's own
     * contribution dP/dp = -J F^{-T} is not included.
     */
    Tensor<4, 3>
    tangent(const Tensor<2, 3> &F, double p) const;

    /** The pressure that makes the flat, unloaded state stress-free. */
    double
    reference_pressure() const
    {
      return 2.0 * c1 + 4.0 * c2;
    }

    /** Small-strain shear modulus mu = 2 (c1 + c2). */
    double
    shear_modulus() const
    {
      return 2.0 * (c1 + c2);
    }

  private:
    double c1;
    double c2;
  };
} // namespace buckle
