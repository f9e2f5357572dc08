// SPDX-License-Identifier: LGPL-2.1-or-later
// The voltage law tau_n = tau_n_ref (V/V_ref)^2 (D_ref/D)^3 on a small disc:
// a series 0, 1, 2, 3, 4 from the reference tau_n = 0.1 at V_ref = 3. Each
// voltage's state must satisfy the law to the fixed point's tolerance, V = 0
// must carry no traction, V = V_ref must give back the reference state, the
// sheet must thin as the voltage rises, tau_t must follow kappa, and the
// state the series reaches at 4 must be the one a load path straight to its
// tau_n reaches (the same equilibrium, so the continuation stays on the
// branch).
#include "test_tools.h"

int
main(int argc, char **argv)
{
  dealii::Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                            &out = buckle_test::output();

  const buckle::RunSummary s       = buckle_test::run(buckle_test::small_disc(R"(
subsection Voltage
  set Voltages          = 0, 1, 2, 3, 4
  set Reference voltage = 3
  set Tolerance         = 1e-6
end
)"));
  const double             tau_ref = 0.1, D_ref = s.voltage_series[3].point.thickness;
  const double             E_ref = s.solution.energy.total();
  bool                     law = true, thinning = true, follows_kappa = true;
  for (unsigned int i = 0; i < s.voltage_series.size(); ++i)
    {
      const auto  &v = s.voltage_series[i];
      const double V = v.point.voltage;
      out << "V = " << V << ": tau_n " << buckle_test::round(v.point.tau_n, 4) << ", D "
          << buckle_test::round(v.point.thickness, 5) << ", fixed-point iterations "
          << (v.point.iterations > 0 ? "> 0" : "0") << std::endl;
      if (V > 0)
        {
          // The law with the reference's thickness (V = 3's D is D_ref).
          const double implied =
            tau_ref * std::pow(V / 3.0, 2) * std::pow(D_ref / v.point.thickness, 3);
          law = law && std::abs(v.point.tau_n / implied - 1) < 1e-5;
        }
      if (i > 0)
        thinning = thinning && v.point.thickness < s.voltage_series[i - 1].point.thickness;
      // kappa = (s0/D0)(tau_t/tau_n) = 0.6 with s0 = 4.
      follows_kappa = follows_kappa && std::abs(v.point.tau_t - 0.6 * v.point.tau_n / 4) < 1e-12;
    }
  const auto &zero = s.voltage_series[0];
  out << "V = 0 carries no traction: "
      << (zero.point.tau_n == 0 && zero.point.tau_t == 0 ? "yes" : "NO") << std::endl;
  out << "every voltage on the law to 1e-5: " << (law ? "yes" : "NO") << std::endl;
  out << "the sheet thins as V rises: " << (thinning ? "yes" : "NO") << std::endl;
  out << "tau_t follows at fixed kappa: " << (follows_kappa ? "yes" : "NO") << std::endl;
  const auto &back = s.voltage_series[3];
  out << "V = V_ref gives back the reference: tau_n "
      << (std::abs(back.point.tau_n / tau_ref - 1) < 1e-6 ? "yes" : "NO") << ", energy "
      << (std::abs(back.measures.energy.total() / E_ref - 1) < 1e-7 ? "yes" : "NO") << std::endl;

  // The load path straight to V = 4's traction reaches the same state.
  const auto        &four = s.voltage_series[4];
  std::ostringstream direct_loads;
  direct_loads << std::setprecision(17)
               << "subsection Loads\n  set Normal traction = " << four.point.tau_n << "\nend\n";
  const buckle::RunSummary d  = buckle_test::run(buckle_test::small_disc(direct_loads.str()));
  const double             E4 = four.measures.energy.total(), Ed = d.solution.energy.total();
  out << "V = 4 as the load path reaches it: energy to 1e-8 "
      << (std::abs(E4 / Ed - 1) < 1e-8 ? "yes" : "NO") << ", central deflection to 1e-6 "
      << (std::abs(four.measures.central_deflection - d.solution.central_deflection) <
              1e-6 * std::abs(d.solution.central_deflection) ?
            "yes" :
            "NO")
      << std::endl;
}
