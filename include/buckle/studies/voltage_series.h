// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/fe/solution_measures.h>
#include <buckle/records/voltage_point.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <vector>

namespace buckle
{
  class Scene;

  /**
   * The paper's voltage law and a series of voltages (SPEC 7). The normal
   * traction follows the voltage V as
   *
   *   tau_n(V) = tau_n_ref (V / V_ref)^2 (D_ref / D(V))^3,
   *
   * D the deformed thickness at the centre, solved at each voltage by the
   * paper's fixed-point iteration (each iterate's tau_n from the previous
   * iterate's D, each iterate Newton-solved from the last); tau_t follows at
   * fixed kappa and s0. The reference is the run's first solution: the normal
   * traction of subsection 'Loads' belongs to 'Reference voltage', and its
   * thickness is D_ref. The voltages are taken in the given (increasing)
   * order, each started from the previous voltage's solution (the first from
   * the reference's), in halving steps of tau_n where a full step fails.
   */
  class VoltageSeries
  {
  public:
    struct Parameters
    {
      Parameters();

      std::vector<double> voltages;     // empty: no series
      std::string         voltage_list; // 'Voltages' as given
      double              reference_voltage;
      /** D_ref; empty: the first solution's thickness. */
      ParameterTools::OptionalNumber reference_thickness;
      double                         tolerance;
      unsigned int                   max_iterations;
      bool                           leave_unstable;
      unsigned int                   max_switches;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check();

      bool
      enabled() const
      {
        return !voltages.empty();
      }
    };

    /** One voltage's equilibrium (records/voltage_point.h). */
    using Point = VoltagePoint;

    /**
     * Given an equilibrium, replace it by a more stable one at the same loads
     * and return true, or return false (it is stable, or nothing better was
     * found).
     */
    using Switch = std::function<bool(BlockVector &)>;

    /** The deformed thickness D at the scene's centre of a state. */
    using Thickness = std::function<double(const BlockVector &)>;

    /** Solves on @p system (3D or axisymmetric), measuring D with @p thickness. */
    VoltageSeries(const Parameters                 &parameters,
                  NonlinearSystem                  &system,
                  const Thickness                  &thickness,
                  Scene                            &scene,
                  const ElectrodeLoads             &given,
                  const NewtonSolver               &newton,
                  const dealii::ConditionalOStream &log);

    /**
     * Every voltage in turn from the reference state @p reference (the
     * first solution, at the given loads, on the system's mesh); @p on_point
     * receives each voltage's point and state as it is done. With
     * @p leave_unstable (and 'Leave unstable states'), each voltage's
     * converged state is handed to it, and where it switches to another
     * state the fixed point goes on from there (up to 'Maximum switches'
     * times a voltage). Throws ConvergenceFailure (the points done kept by
     * @p on_point) where Newton or the fixed point fails. The scene's loads
     * are the given ones again on return.
     */
    std::vector<Point>
    run(const BlockVector                                             &reference,
        const std::function<void(const Point &, const BlockVector &)> &on_point,
        const Switch                                                  &leave_unstable = Switch());

    /** The header line of voltage_series.csv. */
    static std::string
    csv_header();

    /** The row of voltage_series.csv of point @p p, whose state measures @p r. */
    static std::string
    csv_row(const Point &p, const SolutionRecord &r);

    /** The log's line of point @p p, whose state measures @p r. */
    static std::string
    describe(const Point &p, const SolutionRecord &r);

  private:
    /**
     * The fixed point at voltage @p V from @p x at @p tau and @p D (both
     * updated), counting into @p p. Throws ConvergenceFailure.
     */
    void
    fixed_point(double V, BlockVector &x, double &tau, double &D, Point &p) const;

    /** The normal traction of voltage @p V at thickness @p D. */
    double
    traction(double V, double D) const;

    /** Apply tau_n = @p tau (tau_t following) to the scene and the system. */
    void
    set_traction(double tau) const;

    /**
     * Newton at tau_n = @p tau from @p x (an equilibrium at @p from), halving
     * the step in tau_n where one fails; adds the iterations to
     * @p iterations. False if a step fails below 1/64 of the whole.
     */
    bool
    solve_at(BlockVector &x, double from, double tau, unsigned int &iterations) const;

    const Parameters                 &parameters;
    NonlinearSystem                  &system;
    const Thickness                   thickness_of;
    Scene                            &scene;
    const ElectrodeLoads              given;
    const NewtonSolver               &newton;
    const dealii::ConditionalOStream &log;
    double                            reference_thickness = 0;
  };
} // namespace buckle
