// SPDX-License-Identifier: LGPL-2.1-or-later
// Domain = sector: the sector 0 <= theta <= pi/k with mirror planes (zero
// normal displacement, compute_no_normal_flux_constraints) on both radial
// faces. (1) k = 2 is the quarter: the same mesh and, with the mirror
// conditions in place of u_x = 0 and u_y = 0, the same Pi and deflection to
// solver tolerance. (2) k = 4 on the small disc under gravity and the
// electrode loads (an axisymmetric state): the full disc's energy (2k times
// the sector's, 4 times the quarter's) and the central deflection agree with
// the quarter's to the discretisation's accuracy (the meshes differ), the
// gap shrinking as O(h^2) under refinement. (3) The stability of a sector, k = 4, on the small
// annulus: the lowest 3D eigenvalues are the axisymmetric model's Fourier eigenvalues of the modes
// m in 4Z (what the sector admits), within the 3D mesh's azimuthal resolution. (4) Rippled states
// (from the sector's unstable modes): the same 8-fold state on the sectors pi/4 and pi/8, the same
// full-disc energy and amplitude to solver tolerance. (5) A k whose sector
// holds less than one element along the electrode's arc is an input error naming 'Symmetry order'.
#include "test_tools.h"

#include <algorithm>
#include <cmath>

namespace
{
  std::string
  sector(const std::string &scene, const unsigned int k)
  {
    return "subsection " + scene +
           "\n  set Domain = sector\n  set Symmetry order = " + std::to_string(k) + "\nend\n";
  }

  double
  relative_gap(const double a, const double b)
  {
    return std::abs(a - b) / std::abs(b);
  }

  void
  quarter_and_sector_2(std::ostream &out)
  {
    const auto quarter = buckle_test::run(buckle_test::small_disc());
    const auto k2      = buckle_test::run(buckle_test::small_disc(sector("Disc", 2)));
    out << "small disc, quarter: DoFs " << quarter.n_dofs << ", Pi "
        << buckle_test::round(quarter.solution.energy.total(), 7) << "; sector pi/2: DoFs "
        << k2.n_dofs << ", Pi " << buckle_test::round(k2.solution.energy.total(), 7) << std::endl;
    const bool same =
      quarter.n_dofs == k2.n_dofs &&
      relative_gap(k2.solution.energy.total(), quarter.solution.energy.total()) < 1e-8 &&
      relative_gap(k2.solution.central_deflection, quarter.solution.central_deflection) < 1e-7;
    out << "  the same to solver tolerance: " << (same ? "yes" : "NO") << std::endl;
  }

  void
  sector_4_against_quarter(std::ostream &out)
  {
    // The meshes differ (the sector's arc cells and its kite at the apex), so
    // the gap is the discretisation's: it must shrink as O(h^2) under
    // refinement.
    std::vector<double> energy_gap, deflection_gap;
    for (const unsigned int level : {0u, 1u})
      {
        const std::string refine =
          "subsection Discretisation\n  set Global refinements = " + std::to_string(level) +
          "\nend\n";
        const auto quarter = buckle_test::run(buckle_test::small_disc(refine));
        const auto k4      = buckle_test::run(buckle_test::small_disc(sector("Disc", 4) + refine));
        // The summary's factor to the full disc: 4 for the quarter, 2k = 8 here.
        const double full_quarter = quarter.full_disc_factor * quarter.solution.energy.total();
        const double full_sector  = k4.full_disc_factor * k4.solution.energy.total();
        if (level == 0)
          out << "summary: domain '" << k4.domain << "', full-disc factor " << k4.full_disc_factor
              << " (quarter: '" << quarter.domain << "', " << quarter.full_disc_factor << ")"
              << std::endl;
        energy_gap.push_back(relative_gap(full_sector, full_quarter));
        deflection_gap.push_back(
          relative_gap(k4.solution.central_deflection, quarter.solution.central_deflection));
        out << "small disc, refinement " << level << ", sector pi/4: DoFs " << k4.n_dofs
            << " (quarter " << quarter.n_dofs << "), full-disc Pi "
            << buckle_test::round(full_sector, 4) << " (quarter's "
            << buckle_test::round(full_quarter, 4) << "), central deflection "
            << buckle_test::round(k4.solution.central_deflection, 4) << " ("
            << buckle_test::round(quarter.solution.central_deflection, 4) << ")" << std::endl;
      }
    out << "  gaps within 2 % and 0.5 % after one refinement, shrinking at least 3x: "
        << (energy_gap[0] < 0.02 && deflection_gap[0] < 0.02 && energy_gap[1] < 5e-3 &&
                deflection_gap[1] < 5e-3 && energy_gap[1] < energy_gap[0] / 3 &&
                deflection_gap[1] < deflection_gap[0] / 3 ?
              "yes" :
              "NO")
        << std::endl;
  }

  void
  sector_stability_against_fourier(std::ostream &out)
  {
    const std::string annulus = buckle_test::buckling_annulus(R"(
subsection Loads
  set Gravity         = 0.01
  set Normal traction = 0.1
end
subsection Deflation
  set Enabled = false
end
subsection Stability
  set Eigenvalues        = 4
  set Maximum wavenumber = 16
end
)" + sector("Annulus", 4));
    const auto        three_d = buckle_test::run(annulus);
    const auto        axi     = buckle_test::run(annulus + "set Model = axisymmetric\n");
    std::vector<std::pair<double, unsigned int>> fourier; // admitted: m in 4Z
    for (const auto &m : axi.fourier_modes)
      for (const double lambda : m.eigenvalues)
        if (m.weight > 0)
          fourier.emplace_back(lambda, m.wavenumber);
    std::sort(fourier.begin(), fourier.end());
    const auto &lowest = three_d.solution.eigenvalues;
    out << "small annulus, sector pi/4: 3D index " << three_d.solution.index << ", Fourier index "
        << axi.solution.index << std::endl;
    double worst = 0;
    bool   in_4z = true;
    for (unsigned int k = 0; k < lowest.size(); ++k)
      {
        worst = std::max(worst, relative_gap(lowest[k], fourier.at(k).first));
        in_4z = in_4z && fourier[k].second % 4 == 0;
        out << "  eigenvalue " << k << ": 3D " << buckle_test::round(lowest[k], 3) << ", Fourier "
            << buckle_test::round(fourier[k].first, 3) << " (m " << fourier[k].second << ")"
            << std::endl;
      }
    out << "  the lowest " << lowest.size() << " agree within 1 %, all m in 4Z: "
        << (lowest.size() == 4 && worst < 0.01 && in_4z ? "yes" : "NO") << std::endl;
  }

  void
  rippled_states_on_two_sectors(std::ostream &out)
  {
    // The flat small annulus beyond its buckling load, deflated Newton along
    // the sector's two most unstable modes. A state of 8-fold mirror
    // symmetry lives on both sectors pi/4 and pi/8: the full-disc energy and
    // the ripple amplitude must agree to solver tolerance. A mode or start
    // that breaks the mirror condition u . n = 0 on the face theta = pi/k
    // gives converged states of another problem, which disagree (and which
    // the solution recorder refuses).
    const std::string modes = buckle_test::buckling_annulus(R"(
subsection Deflation
  set Enabled                   = false
  set Start from unstable modes = 2
end
)");
    const auto        k4    = buckle_test::run(modes + sector("Annulus", 4));
    const auto        k8    = buckle_test::run(modes + sector("Annulus", 8));
    bool              found = false;
    for (const auto &a : k4.solutions)
      if (a.ripples == 1.0) // one ripple on pi/4: 8 around the disc
        for (const auto &b : k8.solutions)
          if (b.ripples == 0.5 &&
              relative_gap(k8.full_disc_factor * b.energy.total(),
                           k4.full_disc_factor * a.energy.total()) < 1e-7 &&
              relative_gap(b.ripple_amplitude, a.ripple_amplitude) < 1e-6)
            {
              out << "8-fold state: full-disc Pi "
                  << buckle_test::round(k4.full_disc_factor * a.energy.total(), 6)
                  << ", ripple amplitude " << buckle_test::round(a.ripple_amplitude, 5)
                  << " on pi/4 (" << a.found_by << ") and on pi/8" << std::endl;
              found = true;
            }
    out << "  an 8-fold state of the sector pi/4 found on pi/8 with the same energy: "
        << (found ? "yes" : "NO") << std::endl;
  }

  void
  too_narrow_a_sector(std::ostream &out)
  {
    try
      {
        const buckle_test::Input input(buckle_test::small_disc(sector("Disc", 40)));
        out << "sector pi/40 of the small disc: accepted (WRONG)" << std::endl;
      }
    catch (const buckle::InputError &e)
      {
        out << "sector pi/40 of the small disc: " << e.what() << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  quarter_and_sector_2(out);
  sector_4_against_quarter(out);
  sector_stability_against_fourier(out);
  rippled_states_on_two_sectors(out);
  too_narrow_a_sector(out);
}
