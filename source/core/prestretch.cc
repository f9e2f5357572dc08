// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/prestretch.h>

#include <deal.II/base/patterns.h>
#include <deal.II/base/symmetric_tensor.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Prestretch";

    void
    require_stretch(const double lambda, const std::string &entry)
    {
      ParameterTools::require(std::isfinite(lambda) && lambda >= 1.0,
                              section,
                              entry,
                              "must be at least 1 (a pre-compressed sheet is outside this model)");
    }
  } // namespace

  /** The defaults: those the entries declare. */
  Prestretch::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  Prestretch::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section entries(prm, section);
    entries.add("Stretch",
                stretch,
                "1",
                Patterns::Double(),
                "lambda_p, the equibiaxial prestretch of the mounted sheet (1: none; at "
                "least 1). The geometry entries describe the sheet as mounted; its "
                "stress-free reference is that geometry scaled in-plane by 1/lambda_p, "
                "thickness D0 (the length unit stays the unstretched thickness), and "
                "the frame holds the stretched boundary. The load path starts from the "
                "homogeneous prestretched state (stretches lambda_p, lambda_p, "
                "lambda_p^-2), displacements are reported from it and lengths along "
                "profiles and ripples on the mounted sheet. Tractions and gravity are per "
                "reference area and volume.");
    entries.add("Stretch x",
                stretch_x,
                "",
                Patterns::Anything(),
                "lambda_x of the strip and the box (empty: 'Stretch'). The disc and the "
                "annulus take only an equibiaxial prestretch.");
    entries.add("Stretch y",
                stretch_y,
                "",
                Patterns::Anything(),
                "lambda_y of the strip and the box (empty: 'Stretch').");
  }

  void
  Prestretch::Parameters::check() const
  {
    require_stretch(stretch, "Stretch");
    require_stretch(lambda_x(), "Stretch x");
    require_stretch(lambda_y(), "Stretch y");
  }

  double
  Prestretch::Parameters::lambda_x() const
  {
    return stretch_x.given() ? stretch_x.value() : stretch;
  }

  double
  Prestretch::Parameters::lambda_y() const
  {
    return stretch_y.given() ? stretch_y.value() : stretch;
  }

  Prestretch::Prestretch(const double lambda_x, const double lambda_y, const Point<3> &fixed)
    : lambda{lambda_x, lambda_y, 1.0 / (lambda_x * lambda_y)}
    , fixed(fixed)
  {}

  Tensor<2, 3>
  Prestretch::displacement_gradient() const
  {
    Tensor<2, 3> H;
    for (unsigned int d = 0; d < 3; ++d)
      H[d][d] = lambda[d] - 1.0;
    return H;
  }

  Tensor<1, 3>
  Prestretch::displacement(const Point<3> &X) const
  {
    Tensor<1, 3> u;
    for (unsigned int d = 0; d < 3; ++d)
      u[d] = (lambda[d] - 1.0) * (X[d] - fixed[d]);
    return u;
  }

  Point<3>
  Prestretch::mounted(const Point<3> &X) const
  {
    return Point<3>(lambda[0] * X[0], lambda[1] * X[1], X[2]);
  }

  Point<3>
  Prestretch::reference(const Point<3> &Y) const
  {
    return Point<3>(Y[0] / lambda[0], Y[1] / lambda[1], Y[2]);
  }

  double
  Prestretch::pressure(const MooneyRivlin &material) const
  {
    // sigma = P F^T (J = 1); at p = 0 its zz part is the pressure that cancels it.
    const Tensor<2, 3> F = unit_symmetric_tensor<3>() + displacement_gradient();
    return (material.first_piola_kirchhoff(F, 0.0) * transpose(F))[2][2];
  }

  double
  Prestretch::cauchy_stress(const MooneyRivlin &material, const unsigned int direction) const
  {
    const Tensor<2, 3> F = unit_symmetric_tensor<3>() + displacement_gradient();
    return (material.first_piola_kirchhoff(F, pressure(material)) *
            transpose(F))[direction][direction];
  }

  std::string
  Prestretch::description() const
  {
    std::ostringstream s;
    s << std::setprecision(10);
    if (is_identity())
      s << "no prestretch (the mounted sheet is the stress-free reference)";
    else if (is_equibiaxial())
      s << "prestretch lambda_p = " << lambda[0]
        << " (equibiaxial), thickness lambda_p^-2 = " << lambda[2]
        << " D0; reference geometry = mounted / lambda_p in-plane";
    else
      s << "prestretch lambda_x = " << lambda[0] << ", lambda_y = " << lambda[1] << ", thickness "
        << lambda[2] << " D0; reference geometry = mounted / stretch in-plane";
    return s.str();
  }
} // namespace buckle
