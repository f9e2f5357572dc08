// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/app/sub_run.h>
#include <buckle/app/wavenumber_study.h>
#include <buckle/core/atomic_file.h>
#include <buckle/core/input_error.h>
#include <buckle/studies/wavenumber_selection.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;


  WavenumberStudy::WavenumberStudy(const Configuration &config, const ConditionalOStream &log)
    : config(config)
    , log(log)
    , parameters(parameter_text(config))
    , load(config.loads.tau_n)
  {}

  RunSummary
  WavenumberStudy::sub_run(const std::string &folder, const std::vector<Setting> &settings) const
  {
    std::vector<Setting> all = {{"Wavenumber selection/Enabled", "false"},
                                {"Prestretch thresholds/Enabled", "false"}};
    append(all, loads);
    append(all, settings);
    return buckle::sub_run(config, parameters, folder, all);
  }

  std::vector<Setting>
  WavenumberStudy::no_search()
  {
    return {{"Deflation/Enabled", "false"},
            {"Deflation/Start from branches", "false"},
            {"Deflation/Start from unstable modes", "0"}};
  }

  std::vector<Setting>
  WavenumberStudy::branches_up(const double start_load, const double maximum)
  {
    return {{"Branches/Enabled", "true"},
            {"Branches/Parameter", "tau_n"},
            {"Branches/Direction", "up"},
            {"Branches/Start at", entry_value(start_load)},
            {"Branches/Minimum", entry_value(0.5 * start_load)},
            {"Branches/Maximum", entry_value(maximum)}};
  }

  RunSummary
  WavenumberStudy::onset_run(const double start_load) const
  {
    // The axisymmetric model on the full circle (every m admitted): the
    // axisymmetric branch from the start load up to the load, stopped at its
    // first bifurcation.
    std::vector<Setting> settings = {{"Model", "axisymmetric"},
                                     {config.scene().subsection() + "/Domain", "full"},
                                     {"Branches/Stop at first bifurcation", "true"},
                                     {"Branches/Switch branches", "false"}};
    append(settings, no_search());
    append(settings, branches_up(start_load, load));
    return sub_run("onset", settings);
  }

  void
  WavenumberStudy::load_from_voltage(const double voltage)
  {
    std::vector<Setting> settings = {{"Model", "axisymmetric"},
                                     {config.scene().subsection() + "/Domain", "full"},
                                     {"Branches/Enabled", "false"},
                                     {"Voltage/Voltages", entry_value(voltage)}};
    append(settings, no_search());
    const RunSummary s = sub_run("voltage", settings);
    AssertThrow(!s.voltage_series.empty(),
                ExcMessage("the voltage run gave no point of the voltage law"));
    load  = s.voltage_series.back().point.tau_n;
    loads = {{"Loads/Normal traction", entry_value(load)}};
    if (config.loads.tau_t > 0)
      append(loads,
             {{"Loads/Tangential traction", ""},
              {"Loads/Fringing strength", entry_value(config.loads.kappa)},
              {"Loads/Fringe width", entry_value(config.loads.fringe_width)}});
  }

  WavenumberRow
  WavenumberStudy::sector_row(const unsigned int k, const double start_load) const
  {
    std::ostringstream folder;
    folder << "k-" << std::setw(2) << std::setfill('0') << k;
    const std::string    scene    = config.scene().subsection();
    std::vector<Setting> settings = {{"Model", "3d"},
                                     {scene + "/Domain", "sector"},
                                     {scene + "/Symmetry order", std::to_string(k)},
                                     // The branches on the final mesh (with nested iteration they
                                     // would be followed on the coarse one).
                                     {"Discretisation/Nested iteration", "false"},
                                     {"Discretisation/Start from axisymmetric", "false"},
                                     {"Branches/Stop at first bifurcation", "false"},
                                     {"Branches/Switch branches", "true"},
                                     {"Branches/Switched halves", "one"},
                                     {"Branches/Maximum branches", "2"}};
    append(settings, no_search());
    settings.push_back({"Deflation/Start from branches", "true"}); // after no_search()
    append(settings, branches_up(start_load, 1.05 * load));
    const auto not_done = [k](const std::string &why) {
      WavenumberRow row;
      row.k      = k;
      row.status = why;
      return row;
    };
    try
      {
        return WavenumberSelection::read_sector_run(k, sub_run(folder.str(), settings));
      }
    catch (const InputError &e)
      {
        return not_done(std::string("not run: ") + e.what());
      }
    catch (const ConvergenceFailure &e)
      {
        return not_done(std::string("failed: ") + e.what());
      }
  }

  RunSummary
  WavenumberStudy::run()
  {
    const WavenumberSelection::Parameters &p = config.wavenumber_selection;
    if (p.voltage.given())
      {
        load_from_voltage(p.voltage.value());
        log << "wavenumber selection at the voltage " << p.voltage.value()
            << ": the law gives tau_n = " << load << " (axisymmetric state; voltage/log.txt)"
            << std::endl;
      }
    const double start_load = p.start_load.given() ? p.start_load.value() : 0.5 * load;
    ParameterTools::require(start_load < load,
                            "Wavenumber selection",
                            "Start load",
                            "must lie below the load (" + entry_value(load) + ")");
    RunSummary summary;
    summary.scene   = config.run.scene;
    summary.model   = "3d";
    summary.domain  = "sectors";
    summary.n_ranks = Utilities::MPI::n_mpi_processes(config.comm);
    RunSummary::WavenumberSelection selection;
    selection.load = load;

    log << "wavenumber selection: " << config.scene().description() << "\n  at tau_n = " << load
        << ", branches from tau_n = " << start_load << "; each run's log in "
        << config.run.output_directory << "/{onset,k-NN}/log.txt" << std::endl;
    if (Utilities::MPI::this_mpi_process(config.comm) == 0)
      {
        std::filesystem::create_directories(config.run.output_directory);
        write_atomically(config.run.output_directory + "/parameters.prm", parameters);
      }
    Timer                     timer;
    const RunSummary          onset = onset_run(start_load);
    const BranchSpecialPoint *first = nullptr;
    if (onset.branches)
      for (const auto &s : onset.branches->special_points)
        if (s.type == "bifurcation" && s.located)
          {
            first = &s;
            break;
          }
    if (first != nullptr && std::lround(first->wavenumber) > 0)
      {
        selection.onset               = first->parameter;
        selection.critical_wavenumber = first->wavenumber;
      }
    log << "  onset (axisymmetric model): ";
    if (selection.critical_wavenumber > 0)
      log << "tau_n = " << selection.onset
          << ", critical wavenumber m_c = " << selection.critical_wavenumber;
    else if (first != nullptr)
      log << "the first bifurcation, at tau_n = " << first->parameter
          << ", is axisymmetric (m = 0: the sheet bulges first; the ripples come later on the "
             "bulged branch, which this selection does not follow): give 'Wavenumbers' to run "
             "sectors all the same";
    else
      log << "no bifurcation between " << start_load << " and the load";
    log << " (" << std::setprecision(3) << timer.wall_time() << " s)" << std::setprecision(6)
        << std::endl;

    const bool has_band = selection.critical_wavenumber > 0 || !p.wavenumbers.empty();
    if (has_band)
      for (const unsigned int k :
           WavenumberSelection::wavenumbers(p, std::lround(selection.critical_wavenumber)))
        {
          selection.rows.push_back(sector_row(k, start_load));
          if (Utilities::MPI::this_mpi_process(config.comm) == 0) // the rows so far
            write_atomically(config.run.output_directory + "/wavenumbers.csv",
                             WavenumberSelection::csv(selection.rows));
          const WavenumberRow &r = selection.rows.back();
          log << "  k = " << std::setw(3) << k << ": " << r.status;
          if (r.status == "crossed")
            log << ", gain " << std::setprecision(5) << r.gain << ", amplitude "
                << r.ripple_amplitude << ", index " << r.index << std::setprecision(6);
          log << " (" << std::setprecision(3) << r.wall_time << " s)" << std::setprecision(6)
              << std::endl;
        }
    selection.selected   = WavenumberSelection::select(selection.rows);
    selection.band_edges = p.wavenumbers.empty() && !selection.rows.empty() ?
                             std::make_pair(selection.rows.front().k, selection.rows.back().k) :
                             std::make_pair(0u, 0u);
    if (Utilities::MPI::this_mpi_process(config.comm) == 0)
      write_atomically(config.run.output_directory + "/wavenumbers.csv",
                       WavenumberSelection::csv(selection.rows));
    report(selection);
    summary.wavenumber_selection = selection;
    return summary;
  }

  void
  WavenumberStudy::report(const RunSummary::WavenumberSelection &selection) const
  {
    log << "Results (full disc; gain = Pi_k - Pi_axisymmetric on the sector's mesh):\n"
        << "     k  wavelength  onset tau_n        gain  amplitude  index  status\n";
    for (const auto &r : selection.rows)
      {
        log << (r.selected ? "  * " : "    ") << std::setw(2) << r.k << std::fixed
            << std::setprecision(2) << std::setw(12) << r.wavelength << std::setprecision(5)
            << std::setw(13) << r.onset;
        if (r.status == "crossed")
          log << std::setprecision(4) << std::setw(12) << r.gain << std::setw(11)
              << r.ripple_amplitude << std::setw(7) << r.index << "  " << r.branch_notes;
        else
          log << "  " << r.status;
        log << std::defaultfloat << std::setprecision(6) << "\n";
      }
    if (selection.selected >= 0)
      {
        const WavenumberRow &s = selection.rows[selection.selected];
        log << "  selected: k = " << s.k << " (wavelength " << s.wavelength << ", gain " << s.gain
            << (s.index < 0  ? ", stability not analysed" :
                s.index == 0 ? ", stable on its sector" :
                               ", unstable on its sector")
            << ")";
        const auto [low, high] = selection.band_edges;
        if ((s.k == low && low > 2) || s.k == high)
          log << "; at the band's edge: the minimum may lie beyond it (widen 'Band')";
        log << "\n";
      }
    else if (std::any_of(selection.rows.begin(), selection.rows.end(), [](const auto &r) {
               return r.status == "crossed";
             }))
      log << "  selected: the axisymmetric state (no rippled state below it at the load)\n";
    else
      log << "  selected: none (no k's branch reached the load)\n";
    log << std::flush;
  }
} // namespace buckle
