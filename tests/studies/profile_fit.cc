// SPDX-License-Identifier: LGPL-2.1-or-later
// Fitting measured profiles (SPEC 7) on synthetic data: the small disc is
// solved at known loads (rho_g 0.002 with no field; then tau_n 0.15, tau_t
// 0.0375, kappa 1), the mid-surface deflection at the midline's nodes (where
// the laser would see them, in the deformed frame) is taken as four scans of
// a diameter, and 1 % Gaussian noise (of each profile's largest deflection,
// a fixed seed) is added to every point. The loads are chosen so that the
// electric part of the 3-kV-like profile is about 15 % of its deflection, as
// on the paper's disc (12 %): with gravity's sag ten times larger, the noise
// hides tau_t. The fit, started 25-30 % away from every value, on the coarse
// mesh and then on the final one, must recover rho_g, tau_n and tau_t within
// 2 %, each within four of its standard errors (each below 2 %; tau_t's is
// about 1 % here), with an rms residual near the noise; on the noise-free
// data it must recover them within 1e-4 (the Jacobian and the deformed-frame
// evaluation are exact, so only the fit's tolerance is left), and so it must
// from the same data in mm with the positions 4.2 % short, fitting the
// stretch factor too (back to 1.042).
#include "test_tools.h"

#include <random>

namespace
{
  /** The midline profile of the run in directory @p dir as rows "x,w" (deformed x, u_z). */
  std::vector<std::pair<double, double>>
  profile_of(const std::string &dir)
  {
    std::ifstream                          in(dir + "/profile-0000.csv");
    std::string                            line;
    std::vector<std::pair<double, double>> rows;
    std::getline(in, line); // header
    while (std::getline(in, line))
      {
        std::istringstream s(line);
        double             X, x, y, z;
        char               c;
        s >> X >> c >> x >> c >> y >> c >> z;
        rows.emplace_back(x, z - 0.5 * buckle::ElectrodeLoads::thickness);
      }
    return rows;
  }

  /**
   * @p rows with noise of @p level times the largest |w|, written to @p file
   * (rank 0); the positions multiplied by @p shrink (a laser path shorter
   * than the diameter), both columns by @p mm (mm per D0).
   */
  void
  write_data(const std::vector<std::pair<double, double>> &rows,
             const double                                  level,
             std::mt19937                                 &random,
             const std::string                            &file,
             const double                                  shrink = 1,
             const double                                  mm     = 1)
  {
    double largest = 0;
    for (const auto &r : rows)
      largest = std::max(largest, std::abs(r.second));
    std::normal_distribution<double> noise(0.0, level * largest);
    std::ostringstream               s;
    s << "# synthetic profile\nposition,deflection\n" << std::setprecision(12);
    // Four whole diameters (the disc is axisymmetric), as four laser scans
    // see them: each with its other half mirrored, each point with its own
    // noise.
    for (unsigned int scan = 0; scan < 4; ++scan)
      {
        for (auto r = rows.rbegin(); r != rows.rend(); ++r)
          if (r->first > 0)
            s << -mm * shrink * r->first << ',' << mm * (r->second + noise(random)) << '\n';
        for (const auto &r : rows)
          s << mm * shrink * r.first << ',' << mm * (r.second + noise(random)) << '\n';
      }
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0)
      std::ofstream(file) << s.str();
    MPI_Barrier(MPI_COMM_WORLD);
  }

  const std::string mesh = R"(
subsection Loads
  set Gravity = 0.002
end
subsection Disc
  set Element size in active region = 4
  set Element size at clamp         = 8
end
subsection Discretisation
  set Global refinements = 1
  set Nested iteration   = true
end
)";

  /** The fit of the files gravity.csv and reference.csv from guesses 25-30 % off. */
  buckle::RunSummary
  fit(const std::string &extra = "")
  {
    return buckle_test::run(buckle_test::small_disc(mesh + R"(
set Output directory = out-fit
subsection Loads
  set Gravity             = 0.0015
  set Normal traction     = 0.11
  set Tangential traction = 0.028
  set Fringing strength   =
  set Fringe width        = 4
end
subsection Fit
  set Gravity profile   = gravity.csv
  set Reference profile = reference.csv
  set Tolerance         = 1e-6
end
)" + extra));
  }

  /**
   * The fitted values against the true ones; @p tight: noise-free data;
   * @p deflection: the central deflection at the true reference loads.
   */
  void
  report(const buckle::RunSummary &s, const bool tight, const double deflection)
  {
    std::ostream                       &out = buckle_test::output();
    const std::map<std::string, double> truth{{"rho_g", 0.002},
                                              {"tau_n", 0.15},
                                              {"tau_t", 0.0375},
                                              {"stretch", 1.042}};
    for (const auto &stage : s.fit->stages)
      for (const auto &e : stage.estimates)
        {
          const double error = std::abs(e.value / truth.at(e.name) - 1);
          if (tight)
            out << "  " << e.name << " within 1e-4: " << (error < 1e-4 ? "yes" : "NO") << std::endl;
          else
            out << "  " << e.name << " within 2 %: " << (error < 0.02 ? "yes" : "NO")
                << ", within 4 standard errors: "
                << (std::abs(e.value - truth.at(e.name)) < 4 * e.standard_error ? "yes" : "NO")
                << ", standard error below 2 %: "
                << (e.standard_error < 0.02 * truth.at(e.name) ? "yes" : "NO") << std::endl;
        }
    for (const auto &stage : s.fit->stages)
      {
        double largest = 0;
        for (const double w : stage.data.deflection)
          largest = std::max(largest, std::abs(w));
        const double relative = stage.rms_residual / largest;
        out << "  " << stage.name << " profile: " << stage.data.position.size()
            << " points, rms residual "
            << (tight ? (relative < 1e-4 ? "below 1e-4" : "ABOVE 1e-4") :
                        (relative > 0.005 && relative < 0.015 ? "near the noise (0.5-1.5 %)" :
                                                                "NOT near the noise"))
            << " of the largest deflection" << std::endl;
      }
    // The first solution is the fitted reference state: its central
    // deflection that of the true loads, to the fit's accuracy.
    const double off = std::abs(s.solution.central_deflection / deflection - 1);
    out << "  the first solution is at the fitted loads: "
        << (s.fit->loads.tau_n == s.fit->stages[1].estimates[0].value &&
                off < (tight ? 1e-5 : 1e-2) ?
              "yes" :
              "NO")
        << std::endl;
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  // The "measurements".
  buckle_test::run(buckle_test::small_disc(mesh + R"(
set Output directory = out-gravity
subsection Loads
  set Normal traction = 0
end
)"));
  const buckle::RunSummary truth = buckle_test::run(buckle_test::small_disc(mesh + R"(
set Output directory = out-reference
subsection Loads
  set Normal traction     = 0.15
  set Tangential traction = 0.0375
  set Fringing strength   =
  set Fringe width        = 4
end
)"));
  const auto   gravity = profile_of("out-gravity"), reference = profile_of("out-reference");
  std::mt19937 random(20261219);

  write_data(gravity, 0, random, "gravity.csv");
  write_data(reference, 0, random, "reference.csv");
  out << "Noise-free data:" << std::endl;
  report(fit(), true, truth.solution.central_deflection);

  write_data(gravity, 0.01, random, "gravity.csv");
  write_data(reference, 0.01, random, "reference.csv");
  out << "1 % noise:" << std::endl;
  report(fit(), false, truth.solution.central_deflection);

  // The noise-free profiles as the paper's laser measured them: the
  // positions 4.2 % short, in mm of a 0.5 mm sheet. Fitting the stretch
  // factor with rho_g must give back 1.042 and the same loads.
  write_data(gravity, 0, random, "gravity.csv", 1 / 1.042, 0.5);
  write_data(reference, 0, random, "reference.csv", 1 / 1.042, 0.5);
  out << "Noise-free data in mm, positions 4.2 % short, the stretch factor fitted:" << std::endl;
  report(fit("subsection Fit\n  set Stretch factor = fit\n  set Units = mm\n"
             "  set Thickness = 0.5\nend\n"),
         true,
         truth.solution.central_deflection);
}
