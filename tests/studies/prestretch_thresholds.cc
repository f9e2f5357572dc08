// SPDX-License-Identifier: LGPL-2.1-or-later
// The disc's thresholds against the prestretch ('Prestretch thresholds'):
// on the small disc without gravity, for lambda_p = 1 and 1.1, the flat
// state's m = 0 bifurcation is the primary threshold: the study's tau_c must
// be the bifurcation a plain branch run of the same prestretched disc finds
// (to the locate tolerance), its V_c the voltage law of (tau_c, D_c) (the law
// written out here), D_c below the flat thickness lambda^-2, and tau_c must
// grow with the stretch (the prestress resists the compression); the bulged
// branch is then followed to its first m > 0 mode. thresholds.csv holds a row
// a stretch. Bad input: the annulus, a prestretch set beside the study, a
// list that does not increase, one line each.
#include "test_tools.h"

#include <buckle/core/input_error.h>

#include <cmath>
#include <fstream>

namespace
{
  const std::string disc = buckle_test::small_disc(R"(
set Output directory = thresholds
set Model = axisymmetric
subsection Loads
  set Gravity = 0
end
subsection Stability
  set Enabled            = true
  set Maximum wavenumber = 12
  set Eigenvalues        = 2
end
subsection Prestretch thresholds
  set Enabled         = true
  set Prestretches    = 1, 1.1
  set Start voltage   = 0.2
  set Maximum voltage = 12
end
)");

  /** The first bifurcation of the plain branch run of the flat, prestretched disc. */
  double
  plain_onset(const double lambda, const double start)
  {
    const auto s = buckle_test::run(buckle_test::small_disc(
      "set Output directory = plain\nset Model = axisymmetric\n"
      "subsection Loads\n set Gravity = 0\n set Normal traction = " +
      std::to_string(start) +
      "\n set Tangential traction =\n set Fringe width = 4\nend\n"
      "subsection Stability\n set Enabled = true\n set Maximum wavenumber = 12\n"
      " set Eigenvalues = 2\nend\n"
      "subsection Prestretch\n set Stretch = " +
      std::to_string(lambda) +
      "\nend\nsubsection Branches\n set Enabled = true\n set Parameter = tau_n\n"
      " set Start at = " +
      std::to_string(start) +
      "\n set Maximum = 100\n set Stop at first bifurcation = true\n"
      " set Switch branches = false\nend\n"));
    for (const auto &p : s.branches->special_points)
      if (p.type == "bifurcation")
        return p.parameter;
    return 0;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  const auto study = buckle_test::run(disc);
  // The law with the calibration's D_ref, from the calibration run's own summary.
  double D_ref = 0;
  {
    std::ifstream csv("thresholds/calibration/voltage_series.csv");
    std::string   header, row;
    std::getline(csv, header);
    std::getline(csv, row);
    std::stringstream fields(row);
    std::string       field;
    for (unsigned int k = 0; k < 4 && std::getline(fields, field, ','); ++k)
      if (k == 3)
        D_ref = std::stod(field);
  }
  out << "calibration D_ref in (0.9, 1): " << (D_ref > 0.9 && D_ref < 1 ? "yes" : "NO")
      << std::endl;
  double previous_tau = 0;
  for (const auto &r : study.thresholds)
    {
      const double law  = 3 * std::sqrt(r.tau_c / 0.1) * std::pow(r.D_c / D_ref, 1.5);
      const double flat = 1 / (r.lambda * r.lambda);
      // The start of the study's branch: the traction of 0.2 kV on the flat sheet.
      const double start = 0.1 * std::pow(0.2 / 3, 2) * std::pow(D_ref / flat, 3);
      const double plain = plain_onset(r.lambda, start);
      out << "lambda_p = " << r.lambda << ": primary '" << r.primary
          << "', V_c the law of (tau_c, D_c): "
          << (std::abs(r.V_c / law - 1) < 1e-10 ? "yes" : "NO")
          << ", tau_c the plain branch's bifurcation (1e-3): "
          << (std::abs(r.tau_c / plain - 1) < 1e-3 ? "yes" : "NO")
          << ", D_c below the flat sheet's lambda^-2 (thinned by the traction): "
          << (r.D_c < flat && r.D_c > 0.5 * flat ? "yes" : "NO")
          << ", tau_c above the smaller stretch's: " << (r.tau_c > previous_tau ? "yes" : "NO")
          << "; wrinkles m_w = " << r.m_w << (r.V_w > 0 ? " found" : " not found") << std::endl;
      previous_tau = r.tau_c;
    }
  std::ifstream csv("thresholds/thresholds.csv");
  unsigned int  lines = 0;
  for (std::string line; std::getline(csv, line);)
    ++lines;
  out << "thresholds.csv: a header and " << lines - 1 << " rows" << std::endl;

  out << buckle_test::input_error(disc + "set Scene = annulus\n") << std::endl;
  out << buckle_test::input_error(disc + "subsection Prestretch\n set Stretch = 1.2\nend\n")
      << std::endl;
  out << buckle_test::input_error(
           disc + "subsection Prestretch thresholds\n set Prestretches = 1.2, 1.1\nend\n")
      << std::endl;
}
