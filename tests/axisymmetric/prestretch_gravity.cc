// SPDX-License-Identifier: LGPL-2.1-or-later
// A prestretched sheet under gravity alone is a taut membrane. (1) The
// paper's disc (frame radius a = 333 1/3 as mounted, rho_g = 3.6e-4) at
// lambda_p = 1.5 in the axisymmetric model against the small-deflection
// membrane formula w(0) = rho_g D a^2 / (4 T): T = sigma D the tension of the
// prestretched sheet (sigma = 2 (lambda^2 - lambda^-4)(c1 + c2 lambda^2)), D =
// lambda^-2 D0 its thickness, rho_g D the weight per current area. The
// formula's error is the bending boundary layer at the clamp, where the
// slope q a / (2 T) must fall to zero over a width l = sqrt(B / T): it lowers
// w(0) by about 2 l / a. With the small-strain plate stiffness at the current
// thickness, B = mu D^3 / 3 (mu = 2 (c1 + c2)), an upper estimate, 2 l / a =
// 8.4e-4 here; the nonlinear terms ((w/a)^2 = 5e-6) are far smaller. The
// model must agree within that. (2) The strip (mirror at x = 0, clamped at
// x = a = L0/2, u_y = 0 at its ends) with lambda_x = 1.3 != lambda_y = 1.1:
// w(0) = rho_g a^2 / (2 sigma_xx), within its 2 l / a (7.0e-3 for a = 100; the
// same estimate, checked on this strip at a = 100 and 300: the gap falls as
// 1 / a). (3) The small disc at lambda_p = 1.2 and 2: the 3D quarter against
// the axisymmetric model on the same element sizes (after two refinements; 0.27 % apart after one)
// within 0.3 % in w(0).
#include "test_tools.h"

#include <cmath>

namespace
{
  double
  tension_stress(const double lambda_x, const double lambda_y)
  {
    const double z = 1 / (lambda_x * lambda_y);
    return 2 * (lambda_x * lambda_x - z * z) * (1 + lambda_y * lambda_y); // c1 = c2 = 1
  }

  /** 2 l / a, the membrane formula's relative error from the bending boundary layer. */
  double
  formula_error(const double lambda_x, const double lambda_y, const double a)
  {
    const double D = 1 / (lambda_x * lambda_y);
    const double B = 4 * D * D * D / 3; // mu D^3 / 3, mu = 2 (c1 + c2) = 4
    const double T = tension_stress(lambda_x, lambda_y) * D;
    return 2 * std::sqrt(B / T) / a;
  }

  const std::string gravity_only = R"(
subsection Loads
  set Gravity             = 3.6e-4
  set Normal traction     = 0
  set Tangential traction = 0
  set Fringing strength   = 0
  set Fringe width        =
end
subsection Output
  set Write VTU = false
end
)";

  void
  paper_disc(std::ostream &out)
  {
    const auto s =
      buckle_test::run("set Scene = disc\nset Model = axisymmetric\n"
                       "set Output directory = out\n" +
                       gravity_only +
                       "subsection Prestretch\n set Stretch = 1.5\nend\n"
                       "subsection Discretisation\n set Global refinements = 3\nend\n");
    const double a = 1000.0 / 3, rho_g = 3.6e-4;
    const double formula = rho_g * a * a / (4 * tension_stress(1.5, 1.5));
    const double gap     = std::abs(-s.solution.central_deflection / formula - 1);
    out << "paper disc, lambda_p = 1.5, gravity alone: w(0) = "
        << buckle_test::round(s.solution.central_deflection, 4) << ", membrane formula -"
        << buckle_test::round(formula, 4)
        << ", within its error 2 l / a = " << buckle_test::round(formula_error(1.5, 1.5, a), 2)
        << ": " << (gap < formula_error(1.5, 1.5, a) ? "yes" : "NO") << std::endl;
  }

  void
  strip(std::ostream &out)
  {
    const auto   s = buckle_test::run(R"(
set Scene = strip
set Output directory = out
subsection Strip
  set Half width                        = 100
  set Height                            = 40
  set Electrode half width              = 50
  set Element size along electrode      = 10
  set Element size across active region = 10
  set Element size at clamp             = 10
end
subsection Prestretch
  set Stretch x = 1.3
  set Stretch y = 1.1
end
subsection Discretisation
  set Global refinements = 1
end
)" + gravity_only);
    const double a = 100, rho_g = 3.6e-4;
    const double formula = rho_g * a * a / (2 * tension_stress(1.3, 1.1));
    const double gap     = std::abs(-s.solution.central_deflection / formula - 1);
    out << "strip, lambda_x = 1.3, lambda_y = 1.1, gravity alone: w(0) = "
        << buckle_test::round(s.solution.central_deflection, 4) << ", membrane formula -"
        << buckle_test::round(formula, 4)
        << ", within its error 2 l / a = " << buckle_test::round(formula_error(1.3, 1.1, a), 2)
        << ": " << (gap < formula_error(1.3, 1.1, a) ? "yes" : "NO") << "; the summary's stretches "
        << s.prestretch[0] << ", " << s.prestretch[1] << ", "
        << buckle_test::round(s.prestretch[2], 6) << std::endl;
  }

  void
  three_d_against_axisymmetric(std::ostream &out)
  {
    for (const std::string lambda : {"1.2", "2"})
      {
        const std::string extra = "subsection Prestretch\n set Stretch = " + lambda +
                                  "\nend\nsubsection Loads\n set Normal traction = 0\n"
                                  " set Fringing strength =\n set Fringe width =\nend\n"
                                  "subsection Discretisation\n set Global refinements = 2\nend\n";
        const auto three_d = buckle_test::run(buckle_test::small_disc(extra));
        const auto axi =
          buckle_test::run(buckle_test::small_disc(extra + "set Model = axisymmetric\n"));
        const double gap =
          std::abs(three_d.solution.central_deflection / axi.solution.central_deflection - 1);
        out << "small disc, lambda_p = " << lambda << ", gravity alone: w(0) 3D "
            << buckle_test::round(three_d.solution.central_deflection, 4) << ", axisymmetric "
            << buckle_test::round(axi.solution.central_deflection, 4)
            << ", within 0.3 %: " << (gap < 3e-3 ? "yes" : "NO") << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  paper_disc(out);
  strip(out);
  three_d_against_axisymmetric(out);
}
