// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/output/run_report.h>

#include <algorithm>
#include <iomanip>
#include <vector>

namespace buckle
{
  void
  report_results(const RunSummary &summary, const dealii::ConditionalOStream &pcout)
  {
    const SolutionRecord &record = summary.solution;
    pcout << std::setprecision(10) << "Results:\n"
          << "  energy Pi               = " << record.energy.total() << "\n"
          << "    strain energy         = " << record.energy.strain << "\n"
          << "    gravity potential     = " << record.energy.gravity << "\n"
          << "    traction potential    = " << record.energy.traction << "\n"
          << "  central deflection      = " << record.central_deflection << "\n"
          << "  max deflection          = " << record.max_deflection << "\n"
          << "  Newton iterations       = " << summary.newton_iterations << " (final mesh "
          << summary.fine_newton_iterations << ")\n"
          << "  final residual          = " << record.residual << "\n";
    if (summary.errors)
      pcout << "  error |u - u_h|_L2      = " << summary.errors->u_L2 << "\n"
            << "  error |u - u_h|_H1      = " << summary.errors->u_H1 << "\n"
            << "  error |p - p_h|_L2      = " << summary.errors->p_L2 << "\n";
    if (summary.solutions.size() > 1 || record.ripples >= 0)
      {
        std::vector<SolutionRecord> ranked = summary.solutions;
        std::sort(ranked.begin(), ranked.end(), [](const auto &a, const auto &b) {
          return a.energy.total() < b.energy.total();
        });
        pcout << "  solutions by energy:\n"
              << "     id           Pi  central defl.  ripples  wavelength   alpha  found by\n";
        for (const auto &r : ranked)
          pcout << "  " << (r.minimum_energy ? '*' : ' ') << std::setw(4) << r.id << std::fixed
                << std::setprecision(4) << std::setw(13) << r.energy.total() << std::setw(15)
                << r.central_deflection << std::setw(9) << std::setprecision(1) << r.ripples
                << std::setw(12) << std::setprecision(2) << r.wavelength << std::setw(8)
                << std::setprecision(4) << r.shift << "  " << r.found_by << std::defaultfloat
                << "\n";
      }
    if (summary.fit)
      for (const auto &stage : summary.fit->stages)
        {
          pcout << "  fit to the " << stage.name << " profile:";
          for (const auto &e : stage.estimates)
            pcout << ' ' << e.name << " = " << std::setprecision(6) << e.value << " +- "
                  << std::setprecision(2) << e.standard_error;
          if (stage.estimates.size() == 2)
            pcout << ", correlation " << std::setprecision(3) << stage.correlation;
          pcout << " (rms residual " << std::setprecision(3) << stage.rms_residual << ", "
                << stage.evaluations << " model solves)\n";
        }
    if (!summary.voltage_series.empty())
      {
        pcout << "  voltage series (V: tau_n, D at the centre, central deflection"
              << "[, ripples][, index]):\n";
        for (const auto &v : summary.voltage_series)
          {
            pcout << "    " << std::setw(8) << v.point.voltage << ": " << std::setprecision(6)
                  << v.point.tau_n << ", " << v.point.thickness << ", "
                  << v.measures.central_deflection;
            if (v.measures.ripples >= 0)
              pcout << ", " << v.measures.ripples;
            if (v.measures.index >= 0)
              pcout << ", " << v.measures.index;
            pcout << "\n";
          }
      }
    pcout << "  DoFs                    = " << summary.n_dofs << "\n"
          << "  peak memory per rank    = " << std::setprecision(4) << summary.peak_memory_mib
          << " MiB\n"
          << "  wall time               = " << summary.wall_time << " s" << std::endl;
  }
} // namespace buckle
