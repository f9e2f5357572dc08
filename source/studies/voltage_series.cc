// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/core/scene.h>
#include <buckle/fe/load_parameter.h>
#include <buckle/fe/solution_measures.h>
#include <buckle/studies/voltage_series.h>

#include <deal.II/base/utilities.h>

#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    /** @p x with six significant digits, for messages. */
    std::string
    text(const double x)
    {
      std::ostringstream s;
      s << std::setprecision(6) << x;
      return s.str();
    }
  } // namespace

  /** The defaults: those the entries declare. */
  VoltageSeries::Parameters::Parameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  VoltageSeries::Parameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section section(prm, "Voltage");
    section.add("Voltages",
                voltage_list,
                "",
                Patterns::Anything(),
                "A comma-separated, increasing list of voltages (in the unit of "
                "'Reference voltage', e.g. kV). Empty: no voltage series. Otherwise, "
                "after the first solution, the normal traction of each voltage V is "
                "tau_n = tau_n_ref (V/V_ref)^2 (D_ref/D)^3 (the paper's law), D the "
                "deformed thickness at the centre, solved by fixed-point iteration; "
                "tau_n_ref is subsection 'Loads' normal traction, D_ref the first "
                "solution's thickness, and tau_t follows at fixed kappa and s0. Each "
                "voltage starts from the previous one's solution. Writes "
                "voltage_series.csv (a row a voltage) and a profile and VTU a "
                "voltage.");
    section.add("Reference voltage",
                reference_voltage,
                "3",
                Patterns::Double(0.0),
                "V_ref, the voltage at which the normal traction of subsection 'Loads' "
                "was calibrated (the paper's disc fit: 3 kV, 0.18).");
    section.add("Reference thickness",
                reference_thickness,
                "",
                Patterns::Anything(),
                "D_ref of the law, in units of D0. Empty: the thickness at the centre of "
                "the run's first solution (the reference traction, unstretched: the "
                "calibration itself). A prestretched sheet needs the unstretched "
                "calibration's D_ref here (the log of a run without prestretch at the "
                "reference traction prints it), since its own first solution is thinned "
                "by the prestretch.");
    section.add("Tolerance",
                tolerance,
                "1e-4",
                Patterns::Double(0.0, 1.0),
                "The fixed point has converged when tau_n changes by less than this, "
                "relative, from one iterate to the next.");
    section.add("Maximum iterations",
                max_iterations,
                "30",
                Patterns::Integer(1),
                "Most fixed-point iterations at one voltage; more, and the run stops "
                "there (near the electromechanical instability the iteration stops "
                "contracting).");
    section.add("Leave unstable states",
                leave_unstable,
                "false",
                Patterns::Bool(),
                "true: where a voltage's equilibrium is unstable (index > 0: the "
                "axisymmetric annulus past the onset of ripples), deflated Newton from it "
                "plus and minus its most unstable mode (subsection 'Deflation': 'Unstable "
                "mode amplitude', norm, shift), deflating it, and the voltage's fixed "
                "point goes on from the lowest-energy state found below its energy; the "
                "series then follows that branch. false: the series stays on the branch "
                "it is on and reports its index.");
    section.add("Maximum switches",
                max_switches,
                "3",
                Patterns::Integer(1),
                "With 'Leave unstable states': most switches at one voltage (each "
                "switched-to state that is unstable again is left again).");
  }

  void
  VoltageSeries::Parameters::check()
  {
    voltages.clear();
    for (const std::string &item : Utilities::split_string_list(voltage_list, ','))
      {
        std::istringstream in(item);
        double             V;
        in >> V;
        ParameterTools::require(!in.fail() && (in >> std::ws).eof() && std::isfinite(V) && V >= 0,
                                "Voltage",
                                "Voltages",
                                "'" + item + "' is not a finite, non-negative number");
        ParameterTools::require(voltages.empty() || V > voltages.back(),
                                "Voltage",
                                "Voltages",
                                "the list must increase, but " + item + " follows " +
                                  text(voltages.empty() ? 0.0 : voltages.back()));
        voltages.push_back(V);
      }
    ParameterTools::require(!reference_thickness.given() ||
                              (reference_thickness.value() > 0 && reference_thickness.value() <= 1),
                            "Voltage",
                            "Reference thickness",
                            "must lie in (0, 1] (a thickness in units of D0)");
    ParameterTools::require(voltages.empty() || reference_voltage > 0,
                            "Voltage",
                            "Reference voltage",
                            "must be positive for a voltage series");
  }

  VoltageSeries::VoltageSeries(const Parameters         &parameters,
                               NonlinearSystem          &system,
                               const Thickness          &thickness,
                               Scene                    &scene,
                               const ElectrodeLoads     &given,
                               const NewtonSolver       &newton,
                               const ConditionalOStream &log)
    : parameters(parameters)
    , system(system)
    , thickness_of(thickness)
    , scene(scene)
    , given(given)
    , newton(newton)
    , log(log)
  {}

  std::string
  VoltageSeries::csv_header()
  {
    return "voltage,tau_n,tau_t,thickness,iterations,newton_iterations,switches,energy,"
           "central_deflection,max_deflection,ripples,wavelength,index,smallest_eigenvalue\n";
  }

  std::string
  VoltageSeries::csv_row(const Point &p, const SolutionRecord &r)
  {
    std::ostringstream row;
    row << std::setprecision(10) << p.voltage << ',' << p.tau_n << ',' << p.tau_t << ','
        << p.thickness << ',' << p.iterations << ',' << p.newton_iterations << ',' << p.switches
        << ',' << r.energy.total() << ',' << r.central_deflection << ',' << r.max_deflection << ',';
    if (r.ripples >= 0)
      row << r.ripples << ',' << r.wavelength;
    else
      row << ',';
    row << ',' << (r.index < 0 ? std::string() : std::to_string(r.index)) << ',';
    if (!r.eigenvalues.empty())
      row << r.eigenvalues[0];
    row << '\n';
    return row.str();
  }

  std::string
  VoltageSeries::describe(const Point &p, const SolutionRecord &r)
  {
    std::ostringstream line;
    line << "  V = " << p.voltage << ": tau_n = " << std::setprecision(6) << p.tau_n
         << ", tau_t = " << p.tau_t << ", D = " << p.thickness << ", Pi = " << std::setprecision(10)
         << r.energy.total() << ", central deflection " << r.central_deflection;
    if (r.ripples >= 0)
      line << ", ripples " << r.ripples;
    if (r.index >= 0)
      line << ", index " << r.index;
    line << " (" << p.iterations << " fixed-point iterations, " << p.newton_iterations
         << " Newton, " << p.switches << " switches)";
    return line.str();
  }

  double
  VoltageSeries::traction(const double V, const double D) const
  {
    return given.tau_n * std::pow(V / parameters.reference_voltage, 2) *
           std::pow(reference_thickness / D, 3);
  }

  void
  VoltageSeries::set_traction(const double tau) const
  {
    LoadParameter("tau_n", scene, given).set(tau, system);
  }

  bool
  VoltageSeries::solve_at(BlockVector  &x,
                          const double  from,
                          const double  tau,
                          unsigned int &iterations) const
  {
    const LoadParameter traction("tau_n", scene, given);
    ElectrodeLoads      at     = traction.loads_at(from);
    unsigned int        solves = 0;
    return solve_along_loads(
      system, scene, newton, log, x, at, traction.loads_at(tau), iterations, solves);
  }

  void
  VoltageSeries::fixed_point(const double V, BlockVector &x, double &tau, double &D, Point &p) const
  {
    for (double next = traction(V, D);; next = traction(V, D))
      {
        if (p.iterations > 0 &&
            std::abs(next - tau) <= parameters.tolerance * std::max(std::abs(next), 1e-300))
          return;
        if (p.iterations == parameters.max_iterations)
          {
            set_traction(given.tau_n);
            throw ConvergenceFailure("the voltage law's fixed point did not converge at V = " +
                                     text(V) + " in " + text(parameters.max_iterations) +
                                     " iterations (tau_n " + text(tau) + " -> " + text(next) + ")");
          }
        if (!solve_at(x, tau, next, p.newton_iterations))
          {
            set_traction(given.tau_n);
            throw ConvergenceFailure("Newton failed at V = " + text(V) +
                                     " on the way from tau_n = " + text(tau) + " to " + text(next));
          }
        const double change = next - tau;
        tau                 = next;
        D                   = thickness_of(x);
        ++p.iterations;
        log << "    iteration " << p.iterations << ": tau_n = " << std::setprecision(8) << tau
            << " (change " << std::setprecision(3) << change << "), D = " << std::setprecision(8)
            << D << ", Newton iterations " << p.newton_iterations << std::endl;
        if (V == 0)
          return; // tau_n = 0 whatever D is
      }
  }

  std::vector<VoltageSeries::Point>
  VoltageSeries::run(const BlockVector                                             &reference,
                     const std::function<void(const Point &, const BlockVector &)> &on_point,
                     const Switch                                                  &leave_unstable)
  {
    const double own_thickness = thickness_of(reference);
    if (parameters.reference_thickness.given())
      {
        reference_thickness = parameters.reference_thickness.value();
        log << "Voltage series: D_ref = " << std::setprecision(8) << reference_thickness
            << " as given at tau_n = " << given.tau_n << ", V = " << parameters.reference_voltage
            << " (this run's first solution has thickness " << own_thickness << ")" << std::endl;
      }
    else
      {
        reference_thickness = own_thickness;
        log << "Voltage series: the reference, tau_n = " << given.tau_n
            << " at V = " << parameters.reference_voltage
            << ", has thickness D_ref = " << std::setprecision(8) << reference_thickness
            << " at the centre" << std::endl;
      }
    std::vector<Point> points;
    BlockVector        x   = reference;
    double             tau = given.tau_n, D = own_thickness; // the state it starts from
    for (const double V : parameters.voltages)
      {
        Point p;
        p.voltage = V;
        log << "  V = " << V << ":" << std::endl;
        fixed_point(V, x, tau, D, p);
        while (parameters.leave_unstable && leave_unstable &&
               p.switches < parameters.max_switches && leave_unstable(x))
          {
            ++p.switches;
            D = thickness_of(x);
            log << "    left the unstable state (switch " << p.switches << "), D = " << D
                << "; the fixed point goes on from there" << std::endl;
            fixed_point(V, x, tau, D, p);
          }
        p.tau_n     = tau;
        p.tau_t     = scene.electrode_loads()->tau_t;
        p.thickness = D;
        points.push_back(p);
        on_point(p, x);
      }
    set_traction(given.tau_n);
    return points;
  }
} // namespace buckle
