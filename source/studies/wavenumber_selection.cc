// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/input_error.h>
#include <buckle/studies/wavenumber_selection.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  WavenumberSelection::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  WavenumberSelection::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Wavenumber selection");
    section.add("Enabled",
                enabled,
                "false",
                Patterns::Bool(),
                "Instead of one run: which ripple wavenumber the disc or annulus selects at "
                "the load of subsection 'Loads' (the 3D model). First the onset in the "
                "axisymmetric model (the axisymmetric branch from 'Start load' up to the "
                "load, its first bifurcation located: the critical wavenumber m_c); then, "
                "for each k of 'Wavenumbers', a run on the sector pi/k (Domain = sector, "
                "Symmetry order k): the axisymmetric branch from 'Start load' up, its first "
                "bifurcation (the mode k, unless a multiple of k comes first: the table "
                "says) switched onto, one half of the new branch followed past the load "
                "(subsection 'Branches' gives the steps, 'Stability' the index), and the "
                "state where it passes the load kept. Writes wavenumbers.csv (per k: the "
                "onset, the energy gain Pi_k - Pi_axisymmetric of the full disc, the ripple "
                "amplitude, the index on the sector, what the branch did), the k of lowest "
                "gain (if below 0) marked as selected, and each run's own output in the "
                "folders onset/, k-NN/ (and voltage/, see 'Voltage'). Picture: "
                "postprocess/wavenumber_selection.py.");
    section.add("Wavenumbers",
                wavenumber_list,
                "",
                Patterns::Anything(),
                "Empty: the onset's critical wavenumber m_c plus and minus 'Band'. Otherwise "
                "the k to run, comma-separated (each at least 2).");
    section.add("Band",
                band,
                "4",
                Patterns::Integer(0),
                "With 'Wavenumbers' empty: the k from m_c - Band to m_c + Band. Near the "
                "onset the energy gain of a wavenumber falls off with its distance from m_c "
                "roughly as its onset rises; far above the onset the minimum can move away "
                "from m_c, and a minimum at the band's edge is reported as such (widen it).");
    section.add("Start load",
                start_load,
                "",
                Patterns::Anything(),
                "The normal traction tau_n where every branch is picked up: below the "
                "onsets of all k (the first bifurcation on the sector must lie above it). "
                "Empty: half the load.");
    section.add("Voltage",
                voltage,
                "",
                Patterns::Anything(),
                "Empty: the load is subsection 'Loads' (its normal traction). A voltage (in "
                "the unit of 'Voltage/Reference voltage'): the load is the tau_n the "
                "voltage law gives there (subsection 'Voltage'; Loads/Normal traction is "
                "then the reference voltage's traction), solved for the axisymmetric state "
                "in the axisymmetric model (its centre thickness); tau_t follows at fixed "
                "kappa and s0. Written to the log and summary.json as the load.");
  }

  void
  WavenumberSelection::Parameters::check()
  {
    wavenumbers.clear();
    for (const std::string &item : Utilities::split_string_list(wavenumber_list, ','))
      {
        char      *end = nullptr;
        const long k   = std::strtol(item.c_str(), &end, 10);
        const bool ok  = end != item.c_str() && *end == '\0' && k >= 2 && k <= 1000;
        ParameterTools::require(ok,
                                "Wavenumber selection",
                                "Wavenumbers",
                                "'" + item + "' is not a wavenumber from 2 to 1000");
        wavenumbers.push_back(k);
      }
    if (voltage.given())
      ParameterTools::require(voltage.value() > 0,
                              "Wavenumber selection",
                              "Voltage",
                              "must be positive");
    if (start_load.given())
      ParameterTools::require(start_load.value() > 0,
                              "Wavenumber selection",
                              "Start load",
                              "must be positive");
  }

  std::vector<unsigned int>
  WavenumberSelection::wavenumbers(const Parameters &parameters, const unsigned int critical)
  {
    if (!parameters.wavenumbers.empty())
      return parameters.wavenumbers;
    std::vector<unsigned int> ks;
    for (int k = int(critical) - int(parameters.band); k <= int(critical + parameters.band); ++k)
      if (k >= 2)
        ks.push_back(k);
    return ks;
  }

  namespace
  {
    /** What branch 1 (the switched one) did, in words. */
    std::string
    branch_notes(const BranchResult &branches, const double onset)
    {
      std::ostringstream notes;
      notes << std::setprecision(5);
      std::vector<const BranchPoint *> points;
      for (const auto &p : branches.points)
        if (p.branch == 1)
          points.push_back(&p);
      if (points.size() >= 2 && points[1]->parameter < onset)
        notes << "subcritical; ";
      for (const auto &s : branches.special_points)
        if (s.branch == 1)
          notes << s.type << " at tau_n " << s.parameter << " (index " << s.index_before << " -> "
                << s.index_after << "); ";
      if (!points.empty())
        notes << "ends at tau_n " << points.back()->parameter << " (" << points.back()->type
              << ", index " << points.back()->index << ")";
      return notes.str();
    }
  } // namespace

  WavenumberRow
  WavenumberSelection::read_sector_run(const unsigned int k, const RunSummary &sector)
  {
    WavenumberRow row;
    row.k                           = k;
    row.dofs                        = sector.n_dofs;
    row.wall_time                   = sector.wall_time;
    const double factor             = sector.full_disc_factor;
    row.energy_axisymmetric         = factor * sector.solution.energy.total();
    const BranchSpecialPoint *onset = nullptr;
    if (sector.branches)
      for (const auto &s : sector.branches->special_points)
        if (s.branch == 0 && s.type == "bifurcation" && s.located)
          {
            onset = &s;
            break;
          }
    if (onset == nullptr)
      {
        row.status = "no bifurcation below the load";
        return row;
      }
    row.onset                  = onset->parameter;
    row.bifurcation_wavenumber = onset->wavenumber;
    const long m               = std::lround(onset->wavenumber);
    if (m == 0 || m % long(k) != 0)
      {
        // A bulge (m = 0) first, or a mode the sector cannot hold (a
        // counting artefact): its branch is not the ripples of k.
        row.status = "the first bifurcation is m = " + std::to_string(m) + ", not k or a multiple";
        return row;
      }
    if (onset->wavenumber > 0)
      row.wavelength = onset->wavelength * onset->wavenumber / k;
    row.branch_notes           = branch_notes(*sector.branches, onset->parameter);
    const SolutionRecord *best = nullptr;
    for (const auto &r : sector.solutions)
      if (r.found_by.rfind("branch switching", 0) == 0) // also "... + nested iteration"
        {
          ++row.crossings;
          if (best == nullptr || r.energy.total() < best->energy.total())
            best = &r;
        }
    if (best == nullptr)
      {
        row.status = "the branch does not reach the load";
        return row;
      }
    row.status           = "crossed";
    row.energy           = factor * best->energy.total();
    row.gain             = row.energy - row.energy_axisymmetric;
    row.ripple_amplitude = best->ripple_amplitude;
    row.index            = best->index;
    if (best->ripples > 0)
      row.wavelength = best->wavelength * best->ripples * factor / k;
    return row;
  }

  int
  WavenumberSelection::select(std::vector<WavenumberRow> &rows)
  {
    int best = -1;
    for (unsigned int i = 0; i < rows.size(); ++i)
      {
        rows[i].selected = false;
        // By the gain: each k's energies are on its own sector's mesh, whose
        // axisymmetric state differs from the next one's by more than the
        // gains differ.
        if (rows[i].status == "crossed" && (best < 0 || rows[i].gain < rows[best].gain))
          best = i;
      }
    // The axisymmetric state wins where no rippled state lies below it.
    if (best >= 0 && rows[best].gain < 0)
      rows[best].selected = true;
    else
      best = -1;
    return best;
  }

  std::string
  WavenumberSelection::csv(const std::vector<WavenumberRow> &rows)
  {
    std::ostringstream s;
    s << "k,wavelength,onset_tau_n,bifurcation_wavenumber,energy_axisymmetric,energy,gain,"
         "ripple_amplitude,index,crossings,status,branch,dofs,wall_time,selected\n"
      << std::setprecision(12);
    const auto quoted = [](const std::string &text) { return '"' + text + '"'; };
    for (const auto &r : rows)
      {
        const bool crossed = r.status == "crossed";
        s << r.k << ',' << r.wavelength << ',' << r.onset << ',' << r.bifurcation_wavenumber << ','
          << r.energy_axisymmetric << ',';
        if (crossed)
          s << r.energy << ',' << r.gain << ',' << r.ripple_amplitude << ','
            << (r.index < 0 ? std::string() : std::to_string(r.index));
        else
          s << ",,,";
        s << ',' << r.crossings << ',' << quoted(r.status) << ',' << quoted(r.branch_notes) << ','
          << r.dofs << ',' << r.wall_time << ',' << (r.selected ? 1 : 0) << '\n';
      }
    return s.str();
  }
} // namespace buckle
