// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/app/threshold_study.h>
#include <buckle/core/atomic_file.h>
#include <buckle/core/input_error.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>

#include <cmath>
#include <filesystem>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** The entries every run of the study shares: the axisymmetric full disc, no search. */
    std::vector<Setting>
    common(const std::string &scene_section)
    {
      return {{"Prestretch thresholds/Enabled", "false"},
              {"Model", "axisymmetric"},
              {scene_section + "/Domain", "full"},
              {"Voltage/Voltages", ""},
              {"Deflation/Enabled", "false"},
              {"Deflation/Start from branches", "false"},
              {"Deflation/Start from unstable modes", "0"}};
    }
  } // namespace

  ThresholdStudy::ThresholdStudy(const Configuration &config, const ConditionalOStream &log)
    : config(config)
    , log(log)
    , parameters(parameter_text(config))
  {}

  double
  ThresholdStudy::reference_thickness() const
  {
    if (config.voltage.reference_thickness.given())
      return config.voltage.reference_thickness.value();
    std::vector<Setting> settings = common(config.scene().subsection());
    // A voltage series of the reference voltage alone: its fixed point is
    // the first solution, whose thickness is D_ref.
    append(settings,
           {{"Prestretch/Stretch", "1"},
            {"Branches/Enabled", "false"},
            {"Voltage/Voltages", entry_value(config.voltage.reference_voltage)},
            {"Voltage/Reference thickness", ""}});
    const RunSummary calibration = sub_run(config, parameters, "calibration", settings);
    AssertThrow(!calibration.voltage_series.empty(),
                ExcMessage("the calibration run gave no point of the voltage law"));
    return calibration.voltage_series.back().point.thickness;
  }

  ThresholdRow
  ThresholdStudy::row(const double lambda, const PrestretchThresholds::VoltageLaw &law) const
  {
    const PrestretchThresholds::Parameters &p = config.prestretch_thresholds;
    // The flat, prestretched sheet's thickness lambda^-2 gives the range of
    // tau_n; the branch thins the sheet, so the range ends a little beyond.
    const double       flat  = 1 / (lambda * lambda);
    const double       start = law.traction(p.start_voltage, flat);
    const double       end   = 1.5 * law.traction(p.maximum_voltage, flat);
    std::ostringstream folder;
    folder << "lambda-" << std::fixed << std::setprecision(3) << lambda;
    std::vector<Setting> settings = common(config.scene().subsection());
    append(settings,
           {{"Prestretch/Stretch", entry_value(lambda)},
            {"Branches/Enabled", "true"},
            {"Branches/Parameter", "tau_n"},
            {"Branches/Direction", "up"},
            {"Branches/Start at", entry_value(start)},
            {"Branches/Minimum", entry_value(0.5 * start)},
            {"Branches/Maximum", entry_value(end)},
            // A change of 1 % of the range counts as much as one thickness of
            // displacement in the arclength.
            {"Branches/Parameter weight", entry_value(std::pow(100 / (end - start), 2))},
            // At most 2 % of the range a step: near the voltage maximum the sag
            // grows fast, and longer steps jump across it to another part of
            // the branch (measured on the paper's disc at lambda_p = 1.2).
            {"Branches/Maximum step", "2"},
            {"Branches/Stop at first bifurcation", "true"},
            {"Branches/Switch branches", "true"},
            {"Branches/Switched halves", "one"},
            {"Branches/Maximum branches", "2"},
            // The load path stays below the thresholds: it ends at the start;
            // the fringe band (kappa, s0) stays that of the file.
            {"Loads/Normal traction", entry_value(start)},
            {"Loads/Tangential traction", ""},
            {"Loads/Fringing strength", entry_value(config.loads.kappa)},
            {"Loads/Fringe width", entry_value(config.loads.fringe_width)}});
    try
      {
        return PrestretchThresholds::read_run(lambda,
                                              sub_run(config, parameters, folder.str(), settings),
                                              law,
                                              config.loads.rho_g,
                                              p.maximum_voltage);
      }
    catch (const InputError &e)
      {
        ThresholdRow r;
        r.lambda = lambda;
        r.status = std::string("not run: ") + e.what();
        return r;
      }
    catch (const ConvergenceFailure &e)
      {
        ThresholdRow r;
        r.lambda = lambda;
        r.status = std::string("failed: ") + e.what();
        return r;
      }
  }

  RunSummary
  ThresholdStudy::run()
  {
    RunSummary summary;
    summary.scene   = config.run.scene;
    summary.model   = "axisymmetric";
    summary.domain  = "full";
    summary.n_ranks = Utilities::MPI::n_mpi_processes(config.comm);
    const bool root = Utilities::MPI::this_mpi_process(config.comm) == 0;
    if (root)
      {
        std::filesystem::create_directories(config.run.output_directory);
        write_atomically(config.run.output_directory + "/parameters.prm", parameters);
      }
    PrestretchThresholds::VoltageLaw law;
    law.tau_ref = config.loads.tau_n;
    law.V_ref   = config.voltage.reference_voltage;
    law.D_ref   = reference_thickness();
    log << "prestretch thresholds: " << config.scene().description() << "\n  voltage law: tau_n "
        << law.tau_ref << " at V_ref = " << law.V_ref << ", D_ref = " << std::setprecision(8)
        << law.D_ref << std::setprecision(6)
        << (config.voltage.reference_thickness.given() ? " (given)" :
                                                         " (calibration/: unstretched)")
        << "; gravity rho_g = " << config.loads.rho_g << "; each run's log in "
        << config.run.output_directory << "/lambda-X.XXX/log.txt" << std::endl;
    std::vector<ThresholdRow> rows;
    for (const double lambda : config.prestretch_thresholds.prestretches)
      {
        rows.push_back(row(lambda, law));
        const ThresholdRow &r = rows.back();
        log << "  lambda_p = " << lambda << ": V_c " << r.V_c << " (" << r.primary << "), V_w "
            << r.V_w << ", m_w " << r.m_w << "; " << r.status << " (" << std::setprecision(3)
            << r.wall_time << " s)" << std::setprecision(6) << std::endl;
        if (root)
          write_atomically(config.run.output_directory + "/thresholds.csv",
                           PrestretchThresholds::csv(rows));
      }
    report(rows);
    summary.thresholds = rows;
    return summary;
  }

  void
  ThresholdStudy::report(const std::vector<ThresholdRow> &rows) const
  {
    log << "Results (voltages in the unit of the reference voltage; 0: not found):\n"
        << "  lambda_p        V_c  primary           tau_c        V_w   m_w        tau_w\n";
    for (const auto &r : rows)
      log << std::fixed << std::setprecision(3) << std::setw(10) << r.lambda << std::setprecision(4)
          << std::setw(11) << r.V_c << "  " << std::left << std::setw(14) << r.primary << std::right
          << std::setprecision(5) << std::setw(10) << r.tau_c << std::setprecision(4)
          << std::setw(11) << r.V_w << std::setprecision(0) << std::setw(6) << r.m_w
          << std::setprecision(5) << std::setw(13) << r.tau_w << std::defaultfloat
          << std::setprecision(6) << "\n";
    log << std::flush;
  }
} // namespace buckle
