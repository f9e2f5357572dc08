// SPDX-License-Identifier: LGPL-2.1-or-later
// Wavenumber selection ('Wavenumber selection/Enabled'): on a small annulus
// under gravity beyond the onset of its ripples, the onset in the
// axisymmetric model gives the critical wavenumber m_c; the sectors pi/k for
// k = m_c - 1 ... m_c + 1 each switch onto the branch born at their first
// bifurcation (the mode k) and follow it to the load. Every branch must reach
// the load with a state below the axisymmetric one (gain < 0), its first
// bifurcation must be the mode k, the onsets near the axisymmetric model's
// (the 3D sector's azimuthal resolution stiffens the higher k), and the
// selected k the one of lowest gain; wavenumbers.csv holds one row a k. At a
// voltage, the load is the voltage law's tau_n. Bad
// input: a scene without rotational symmetry, the axisymmetric model, a
// wavenumber below 2 and a start load above the load get one line each.
#include "test_tools.h"

#include <buckle/core/input_error.h>

#include <algorithm>
#include <fstream>

namespace
{
  // The small annulus of the tests, under gravity (the axisymmetric state
  // sags, and ripples set in near tau_n = 0.615 with m_c = 6).
  const std::string annulus = buckle_test::buckling_annulus(R"(
set Output directory = selection
subsection Loads
  set Gravity         = 3e-4
  set Normal traction = 0.75
end
subsection Deflation
  set Enabled = false
end
subsection Stability
  set Eigenvalues         = 2
  set Unstable eigenpairs = 4
end
subsection Branches
  set Step             = 2
  set Maximum step     = 4
  set Switch amplitude = 0.2
  set Maximum points   = 30
end
subsection Wavenumber selection
  set Enabled    = true
  set Band       = 1
  set Start load = 0.55
end
)");

  void
  selection(std::ostream &out)
  {
    const auto  summary = buckle_test::run(annulus);
    const auto &s       = *summary.wavenumber_selection;
    out << "onset (axisymmetric): m_c " << s.critical_wavenumber << ", tau_n "
        << buckle_test::round(s.onset, 3) << std::endl;
    bool   all_crossed = true, own_modes = true, onsets_near = true;
    double lowest = 0;
    for (const auto &r : s.rows)
      {
        out << "  k " << r.k << ": " << r.status << ", first mode " << r.bifurcation_wavenumber
            << ", onset " << buckle_test::round(r.onset, 3) << ", gain "
            << buckle_test::round(r.gain, 2) << ", index " << r.index
            << (r.selected ? " (selected)" : "") << std::endl;
        all_crossed = all_crossed && r.status == "crossed" && r.gain < 0 && r.crossings >= 1;
        own_modes   = own_modes && std::lround(r.bifurcation_wavenumber) == long(r.k);
        onsets_near = onsets_near && std::abs(r.onset - s.onset) < 0.1 * s.onset;
        lowest      = std::min(lowest, r.gain);
      }
    const bool selected_lowest =
      s.selected >= 0 && s.rows[s.selected].gain == lowest && s.rows[s.selected].selected;
    std::ifstream csv("selection/wavenumbers.csv");
    unsigned int  lines = 0;
    for (std::string line; std::getline(csv, line);)
      ++lines;
    out << "  three rows, each reaching the load below the axisymmetric state: "
        << (s.rows.size() == 3 && all_crossed ? "yes" : "NO") << std::endl
        << "  each sector's first bifurcation its own mode k: " << (own_modes ? "yes" : "NO")
        << std::endl
        << "  onsets within 10 % of the axisymmetric model's: " << (onsets_near ? "yes" : "NO")
        << std::endl
        << "  the selected k has the lowest gain: " << (selected_lowest ? "yes" : "NO") << std::endl
        << "  wavenumbers.csv: header and one row a k: " << (lines == 4 ? "yes" : "NO") << std::endl
        << "  parameters.prm and summary.json written: "
        << (std::ifstream("selection/parameters.prm") && std::ifstream("selection/summary.json") ?
              "yes" :
              "NO")
        << std::endl;
  }

  void
  at_a_voltage(std::ostream &out)
  {
    // 'Voltage' 3.15 against the reference voltage 3 (whose traction is the
    // 0.75 of Loads): the law gives tau_n = 0.75 (3.15/3)^2 (D_ref/D)^3, a
    // little more than 0.75 x 1.1025 as the sheet thins; the one sector run
    // follows its branch to that load.
    const auto summary = buckle_test::run(
      annulus + "subsection Wavenumber selection\n  set Voltage = 3.15\n  set Wavenumbers = 6\n"
                "end\nset Output directory = selection-voltage\n");
    const auto  &s       = *summary.wavenumber_selection;
    const double squared = 0.75 * 1.1025;
    out << "at 3.15 kV: tau_n " << buckle_test::round(s.load, 4)
        << " (the voltage squared alone: " << buckle_test::round(squared, 4) << "), k 6 "
        << s.rows.at(0).status << std::endl
        << "  a little above the voltage squared alone, the branch at that load: "
        << (s.load > squared && s.load < 1.1 * squared && s.rows.at(0).status == "crossed" ? "yes" :
                                                                                             "NO")
        << std::endl;
  }

  void
  bad_input(std::ostream &out, const std::string &what, const std::string &text)
  {
    try
      {
        const buckle_test::Input input(text);
        out << what << ": accepted (WRONG)" << std::endl;
      }
    catch (const buckle::InputError &e)
      {
        out << what << ": " << e.what() << std::endl;
      }
  }
} // namespace

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();
  selection(out);
  at_a_voltage(out);
  const std::string on = "subsection Wavenumber selection\n  set Enabled = true\nend\n";
  bad_input(out, "the strip", "set Scene = strip\n" + on);
  bad_input(out, "axisymmetric model", annulus + "set Model = axisymmetric\n");
  bad_input(out,
            "wavenumber 1",
            annulus + "subsection Wavenumber selection\n  set Wavenumbers = 1, 8\nend\n");
  bad_input(out,
            "start load above the load",
            annulus + "subsection Wavenumber selection\n  set Start load = 0.9\nend\n");
}
