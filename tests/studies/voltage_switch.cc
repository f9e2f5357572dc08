// SPDX-License-Identifier: LGPL-2.1-or-later
// 'Leave unstable states' in a voltage series: the flat small annulus without
// gravity at its reference traction (0.4 at V_ref = 3, far beyond its
// buckling load: many unstable directions) is the state of V = 3 before any
// switch; the series must leave it along its most unstable mode for a
// buckled state of lower energy and smaller index, switching at most
// 'Maximum switches' times, go on with the fixed point from there (the
// state it reports satisfies the law to its tolerance), and carry that branch
// on to V = 3.2. Without the option the series stays on the flat branch.
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out    = buckle_test::output();
  const std::string                        series = R"(
subsection Deflation
  set Enabled = false
end
subsection Stability
  set Unstable eigenpairs = 2
end
subsection Voltage
  set Voltages          = 3, 3.2
  set Reference voltage = 3
  set Tolerance         = 1e-6
  set Maximum switches  = 2
)";
  const auto stay  = buckle_test::run(buckle_test::buckling_annulus(series + "end\n"));
  const auto leave = buckle_test::run(
    buckle_test::buckling_annulus(series + "  set Leave unstable states = true\nend\n"));

  const auto &flat = stay.voltage_series[0];
  out << "without the option: V = 3 is the flat first solution (index "
      << (flat.measures.index > 0 ? "> 0" : "0, NOT UNSTABLE") << "), no switch: "
      << (flat.point.switches == 0 && stay.voltage_series[1].point.switches == 0 ? "yes" : "NO")
      << std::endl;
  const auto &left = leave.voltage_series[0];
  out << "with it, V = 3: switched " << (left.point.switches >= 1 ? "at least once" : "NEVER")
      << ", at most twice: " << (left.point.switches <= 2 ? "yes" : "NO") << "; lower energy: "
      << (left.measures.energy.total() < flat.measures.energy.total() ? "yes" : "NO")
      << "; smaller index: " << (left.measures.index < flat.measures.index ? "yes" : "NO")
      << "; buckled (|max deflection| > 0.5): "
      << (std::abs(left.measures.max_deflection) > 0.5 ? "yes" : "NO") << std::endl;
  // The law at the reported state: tau_n = 0.4 (D_ref / D)^3 with D_ref the
  // flat first solution's thickness.
  const double D_ref = flat.point.thickness;
  bool         law   = true;
  for (const auto &v : leave.voltage_series)
    law = law && std::abs(v.point.tau_n / (0.4 * std::pow(v.point.voltage / 3, 2) *
                                           std::pow(D_ref / v.point.thickness, 3)) -
                          1) < 1e-5;
  out << "every voltage on the law to 1e-5: " << (law ? "yes" : "NO") << std::endl;
  const auto &next = leave.voltage_series[1];
  out << "V = 3.2 goes on from the buckled branch (|max deflection| > 0.5, below the flat "
         "branch's energy): "
      << (std::abs(next.measures.max_deflection) > 0.5 &&
              next.measures.energy.total() < stay.voltage_series[1].measures.energy.total() ?
            "yes" :
            "NO")
      << std::endl;
}
