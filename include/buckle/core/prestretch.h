// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/material.h>
#include <buckle/core/parameter_tools.h>

#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>

namespace buckle
{
  /**
   * The homogeneous in-plane prestretch of a mounted sheet (SPEC section 10).
   * The geometry entries describe the sheet as mounted; its stress-free
   * reference is that geometry scaled in-plane by 1/lambda_x, 1/lambda_y
   * (the thickness stays D0). The homogeneous prestretched state is
   *   F_p = diag(lambda_x, lambda_y, 1/(lambda_x lambda_y)),
   *   u_p(X) = (F_p - I)(X - X_0),
   * X_0 a point that stays put (on the mid-surface of a sheet), with the
   * pressure that leaves the faces free of normal stress. The unknown of the
   * finite element problems is the displacement from this state, w = u - u_p:
   * every boundary condition is homogeneous in w, and w = 0 is the exact
   * unloaded state. Without prestretch F_p = I and nothing changes.
   */
  class Prestretch
  {
  public:
    /** The entries of subsection 'Prestretch'. */
    struct Parameters
    {
      Parameters();

      double                         stretch;
      ParameterTools::OptionalNumber stretch_x;
      ParameterTools::OptionalNumber stretch_y;

      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: every stretch at least 1 (InputError otherwise). */
      void
      check() const;
      /** lambda_x, or the equibiaxial stretch if 'Stretch x' is empty. */
      double
      lambda_x() const;
      /** lambda_y, or the equibiaxial stretch if 'Stretch y' is empty. */
      double
      lambda_y() const;
    };

    /** No prestretch. */
    Prestretch() = default;

    /** In-plane stretches @p lambda_x, @p lambda_y about the fixed point @p fixed. */
    Prestretch(double lambda_x, double lambda_y, const dealii::Point<3> &fixed);

    /** True if both in-plane stretches are 1 (the unstretched sheet). */
    bool
    is_identity() const
    {
      return lambda[0] == 1.0 && lambda[1] == 1.0;
    }

    /** True if the two in-plane stretches are equal. */
    bool
    is_equibiaxial() const
    {
      return lambda[0] == lambda[1];
    }

    /** The principal stretch along x (0), y (1) or z (2 = 1/(lambda_x lambda_y)). */
    double
    stretch(const unsigned int direction) const
    {
      return lambda[direction];
    }

    /** F_p - I, the (constant) gradient of u_p. */
    dealii::Tensor<2, 3>
    displacement_gradient() const;

    /** u_p at the reference point @p X. */
    dealii::Tensor<1, 3>
    displacement(const dealii::Point<3> &X) const;

    /** The mounted position of the reference point @p X: in-plane stretched, z unchanged. */
    dealii::Point<3>
    mounted(const dealii::Point<3> &X) const;

    /** The reference point whose mounted position is @p Y (the inverse of mounted()). */
    dealii::Point<3>
    reference(const dealii::Point<3> &Y) const;

    /** The pressure of the homogeneous state (its normal stress sigma_zz zero). */
    double
    pressure(const MooneyRivlin &material) const;

    /** The in-plane Cauchy stress sigma_xx (0) or sigma_yy (1) of the homogeneous state. */
    double
    cauchy_stress(const MooneyRivlin &material, unsigned int direction) const;

    /** One line for the log: "prestretch lambda_x = ..., ..., thickness ...". */
    std::string
    description() const;

  private:
    double           lambda[3] = {1.0, 1.0, 1.0};
    dealii::Point<3> fixed;
  };
} // namespace buckle
