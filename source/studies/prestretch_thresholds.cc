// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/studies/prestretch_thresholds.h>

#include <deal.II/base/patterns.h>
#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Prestretch thresholds";

    /** The points of branch @p b, in the order followed. */
    std::vector<const BranchPoint *>
    points_of(const BranchResult &branches, const unsigned int b)
    {
      std::vector<const BranchPoint *> points;
      for (const auto &p : branches.points)
        if (p.branch == b)
          points.push_back(&p);
      return points;
    }

    /**
     * The thickness at parameter @p tau on branch @p b: linear between the
     * last two neighbouring points that bracket it (a branch that folds
     * passes a parameter more than once; its bifurcation is where the
     * branch was stopped, at its end), the nearest point's if none does.
     */
    double
    thickness_at(const BranchResult &branches, const unsigned int b, const double tau)
    {
      const auto points = points_of(branches, b);
      for (unsigned int i = points.size() - 1; i-- > 0;)
        {
          const double t0 = points[i]->parameter, t1 = points[i + 1]->parameter;
          if ((t0 - tau) * (t1 - tau) <= 0 && t0 != t1)
            return points[i]->measures.thickness +
                   (tau - t0) / (t1 - t0) *
                     (points[i + 1]->measures.thickness - points[i]->measures.thickness);
        }
      const BranchPoint *nearest = nullptr;
      for (const auto *p : points)
        if (nearest == nullptr || std::abs(p->parameter - tau) < std::abs(nearest->parameter - tau))
          nearest = p;
      return nearest != nullptr ? nearest->measures.thickness : 0.0;
    }

    /** The first bifurcation (located or not) of branch @p b, or nullptr. */
    const BranchSpecialPoint *
    first_bifurcation(const BranchResult &branches, const unsigned int b)
    {
      for (const auto &s : branches.special_points)
        if (s.branch == b && s.type == "bifurcation")
          return &s;
      return nullptr;
    }

    /**
     * Along branch 0 (which ends at its first bifurcation): a maximum of V,
     * the electromechanical snap under voltage control, where |w(0)|
     * against V rises without bound; failing that, with gravity (@p sagging),
     * the steepest rise of |w(0)| against V. Sets the row's primary
     * threshold if either is found, or says why not.
     */
    void
    voltage_maximum_or_steepest_rise(const BranchResult                     &branches,
                                     const PrestretchThresholds::VoltageLaw &law,
                                     const bool                              sagging,
                                     ThresholdRow                           &row,
                                     std::ostringstream                     &notes)
    {
      const auto          points = points_of(branches, 0);
      std::vector<double> V, w, tau, D;
      bool                turns = false;
      for (const auto *p : points)
        {
          const double v = law.voltage(p->parameter, p->measures.thickness);
          if (!V.empty() && !(v > V.back()))
            {
              turns = true;
              break;
            }
          V.push_back(v);
          w.push_back(std::abs(p->measures.central_deflection));
          tau.push_back(p->parameter);
          D.push_back(p->measures.thickness);
        }
      if (turns && V.size() >= 2)
        {
          // The voltage has a maximum along the branch (the electromechanical
          // snap): |w(0)| against V rises without bound there.
          row.primary = "voltage maximum";
          row.V_c     = V.back();
          row.tau_c   = tau.back();
          row.D_c     = D.back();
          row.w_c     = w.back();
          notes << "V has a maximum along the branch (at the last point before it turns back, "
                   "tau_n "
                << tau.back() << "); ";
          return;
        }
      if (!sagging)
        return;
      if (V.size() < 3)
        {
          notes << "too few points for the steepest rise; ";
          return;
        }
      unsigned int steepest = 0;
      for (unsigned int i = 1; i + 1 < V.size(); ++i)
        if ((w[i + 1] - w[i]) / (V[i + 1] - V[i]) >
            (w[steepest + 1] - w[steepest]) / (V[steepest + 1] - V[steepest]))
          steepest = i;
      if (steepest + 2 == V.size())
        notes << "the rise of |w(0)| is still steepening at the end of the range; ";
      row.primary = "steepest rise";
      row.V_c     = 0.5 * (V[steepest] + V[steepest + 1]);
      row.tau_c   = 0.5 * (tau[steepest] + tau[steepest + 1]);
      row.D_c     = 0.5 * (D[steepest] + D[steepest + 1]);
      row.w_c     = 0.5 * (w[steepest] + w[steepest + 1]);
    }
  } // namespace

  /** The defaults: those the entries declare. */
  PrestretchThresholds::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  PrestretchThresholds::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section entries(prm, section);
    entries.add(
      "Enabled",
      enabled,
      "false",
      Patterns::Bool(),
      "true: the run becomes the study of the disc's two thresholds against the "
      "prestretch (the disc scene, the axisymmetric model): for each lambda_p of "
      "'Prestretches' the branch of tau_n from 'Start voltage' up, each branch "
      "stopped at its first bifurcation and an axisymmetric one switched onto. "
      "The primary threshold V_c: a maximum of the voltage along the first "
      "branch (the electromechanical snap under voltage control) if there is "
      "one before its first bifurcation; else without gravity the flat state's "
      "m = 0 bifurcation (the bulge), with gravity the steepest rise of |w(0)| "
      "against V. The secondary V_w and its wavenumber m_w: the first m > 0 "
      "Fourier mode to go unstable on the buckled branch (subsection "
      "'Stability', its 'Maximum wavenumber'). Voltages by the law of subsection 'Voltage' "
      "with each state's thickness; D_ref is 'Voltage/Reference thickness' or, "
      "if empty, that of an unstretched run at the reference traction. Writes "
      "thresholds.csv, each run in lambda-X.XXX/, calibration/.");
    entries.add("Prestretches",
                prestretch_list,
                "1, 1.05, 1.1, 1.2, 1.3, 1.5, 2",
                Patterns::Anything(),
                "The equibiaxial prestretches lambda_p (at least 1, increasing).");
    entries.add("Start voltage",
                start_voltage,
                "0.3",
                Patterns::Double(0.0),
                "The branches start at the traction of this voltage on the flat, "
                "prestretched sheet (in the unit of 'Voltage/Reference voltage').");
    entries.add("Maximum voltage",
                maximum_voltage,
                "10",
                Patterns::Double(0.0),
                "Thresholds above this voltage are not sought (the branches end a little "
                "beyond the traction it takes on the flat sheet).");
  }

  void
  PrestretchThresholds::Parameters::check()
  {
    prestretches.clear();
    for (const std::string &item : Utilities::split_string_list(prestretch_list, ','))
      {
        std::istringstream in(item);
        double             lambda;
        in >> lambda;
        ParameterTools::require(!in.fail() && (in >> std::ws).eof() && std::isfinite(lambda) &&
                                  lambda >= 1,
                                section,
                                "Prestretches",
                                "'" + item + "' is not a stretch of at least 1");
        ParameterTools::require(prestretches.empty() || lambda > prestretches.back(),
                                section,
                                "Prestretches",
                                "the list must increase");
        prestretches.push_back(lambda);
      }
    ParameterTools::require(!enabled || !prestretches.empty(),
                            section,
                            "Prestretches",
                            "give at least one prestretch");
    ParameterTools::require(maximum_voltage > start_voltage && start_voltage > 0,
                            section,
                            "Maximum voltage",
                            "must exceed 'Start voltage', which must be positive");
  }

  double
  PrestretchThresholds::VoltageLaw::voltage(const double tau, const double D) const
  {
    return V_ref * std::sqrt(std::max(tau, 0.0) / tau_ref) * std::pow(D / D_ref, 1.5);
  }

  double
  PrestretchThresholds::VoltageLaw::traction(const double V, const double D) const
  {
    return tau_ref * std::pow(V / V_ref, 2) * std::pow(D_ref / D, 3);
  }

  ThresholdRow
  PrestretchThresholds::read_run(const double      lambda,
                                 const RunSummary &run,
                                 const VoltageLaw &law,
                                 const double      rho_g,
                                 const double      maximum_voltage)
  {
    ThresholdRow row;
    row.lambda    = lambda;
    row.wall_time = run.wall_time;
    if (!run.branches)
      {
        row.status = "no branches followed";
        return row;
      }
    const BranchResult &branches = *run.branches;
    std::ostringstream  notes;
    notes << std::setprecision(5);
    voltage_maximum_or_steepest_rise(branches, law, rho_g > 0, row, notes);

    // Along branch 0, then (past an m = 0 bifurcation) along the branch
    // switched onto there: the first bifurcation with m > 0 is the wrinkling.
    unsigned int b = 0;
    for (const BranchSpecialPoint *s = first_bifurcation(branches, 0); s != nullptr;)
      {
        const long   m = std::lround(s->wavenumber);
        const double D = thickness_at(branches, b, s->parameter);
        const double V = law.voltage(s->parameter, D);
        if (!s->located)
          {
            // No mode kept, no branch switched onto: what crossed is not known.
            notes << "an index change near tau_n " << s->parameter << " (" << V << " kV) on branch "
                  << b << " not located; ";
            break;
          }
        if (m == 0 && b == 0)
          {
            if (rho_g == 0 && row.primary == "none")
              {
                row.primary = "bifurcation";
                row.tau_c   = s->parameter;
                row.V_c     = V;
                row.D_c     = D;
              }
            else
              notes << "an axisymmetric bifurcation at " << V << " kV (tau_n " << s->parameter
                    << "); ";
            b = 1;
            s = first_bifurcation(branches, 1);
            if (s == nullptr)
              notes << "the bulged branch has no bifurcation in the range; ";
            continue;
          }
        if (m > 0)
          {
            if (b == 0 && rho_g == 0)
              notes << "the flat state wrinkles first (m = " << m << "); ";
            row.tau_w = s->parameter;
            row.V_w   = V;
            row.D_w   = D;
            row.m_w   = m;
          }
        else
          notes << "a second axisymmetric bifurcation at " << V << " kV; ";
        break;
      }
    if (row.primary == "none" && rho_g == 0 && row.m_w == 0)
      notes << "the flat state stays stable in the range; ";
    if (row.V_c > maximum_voltage)
      {
        notes << "the primary threshold lies above the maximum voltage (" << row.V_c << "); ";
        row.primary = "none";
        row.V_c = row.tau_c = row.D_c = row.w_c = 0;
      }
    if (row.V_w > maximum_voltage)
      {
        notes << "the wrinkles' onset lies above the maximum voltage (" << row.V_w << "); ";
        row.V_w = row.tau_w = row.D_w = row.m_w = 0;
      }
    if (const auto first = points_of(branches, 0); !first.empty())
      notes << "branch 0 ends at tau_n " << first.back()->parameter << " ("
            << law.voltage(first.back()->parameter, first.back()->measures.thickness) << " kV, "
            << first.back()->type << "); ";
    for (const auto &s : branches.special_points)
      if (s.type == "fold")
        notes << "fold on branch " << s.branch << " at tau_n " << s.parameter << "; ";
    row.status = notes.str().empty() ? "ok" : notes.str().substr(0, notes.str().size() - 2);
    return row;
  }

  std::string
  PrestretchThresholds::csv(const std::vector<ThresholdRow> &rows)
  {
    std::ostringstream s;
    s << std::setprecision(10)
      << "lambda_p,primary,tau_c,V_c,D_c,w_c,tau_w,V_w,D_w,m_w,status,wall_time\n";
    for (const auto &r : rows)
      s << r.lambda << ',' << r.primary << ',' << r.tau_c << ',' << r.V_c << ',' << r.D_c << ','
        << r.w_c << ',' << r.tau_w << ',' << r.V_w << ',' << r.D_w << ',' << r.m_w << ",\""
        << r.status << "\"," << r.wall_time << '\n';
    return s.str();
  }
} // namespace buckle
