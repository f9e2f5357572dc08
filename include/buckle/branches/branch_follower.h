// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/nonlinear_system.h>
#include <buckle/records/branch_result.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace buckle
{
  /**
   * Follows branches of equilibria F(u, lambda) = 0 in a load parameter by
   * pseudo-arclength continuation (Keller's bordered corrector, secant
   * predictor, step-size control), so that it passes folds; tracks the index
   * and the softest eigenvalues at every point; locates bifurcations (where
   * the index changes and the parameter does not turn) by regula falsi on the
   * eigenvalue that crosses zero, and folds (where the parameter turns); and
   * switches branches at each located bifurcation (Newton from the critical
   * state plus and minus a multiple of the critical mode, with the
   * arclength constraint along the mode), following every new branch both
   * ways. Knows nothing of meshes: the Problem interface is all it sees.
   */
  class BranchFollower
  {
  public:
    struct Parameters
    {
      Parameters();

      bool         enabled;
      std::string  parameter;
      int          direction = 1;
      double       step;
      double       minimum_step;
      double       maximum_step;
      double       parameter_weight;
      double       minimum;
      double       maximum;
      unsigned int max_points;
      unsigned int max_corrector_iterations;
      double       locate_tolerance;
      bool         stop_at_first_bifurcation;
      bool         switch_branches;
      bool         both_halves = true;
      unsigned int max_branches;
      double       switch_amplitude;
      double       start_at = std::numeric_limits<double>::quiet_NaN();
      /** 'Start at' as given (empty: at the first solution). */
      ParameterTools::OptionalNumber start_at_entry;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** The entries of locating bifurcations and switching branches. */
      void
      add_bifurcation_parameters(ParameterTools::Section &section);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check();
    };

    /** The measures of a point (records/branch_result.h). */
    using Measures = BranchMeasures;

    /** What the follower needs of a parametrised problem. */
    class Problem
    {
    public:
      virtual ~Problem() = default;

      /** The equations at the current parameter (load factor 1). */
      virtual NonlinearSystem &
      system() = 0;

      virtual void
      set_parameter(double lambda) = 0;

      /** The residual (and Jacobian) at @p u and the current parameter. */
      virtual NonlinearSystem::Evaluation
      evaluate(const BlockVector &u, const bool with_jacobian)
      {
        return system().evaluate(u, 1.0, with_jacobian);
      }

      /** dF/dlambda at the current parameter (and state @p x). */
      virtual void
      parameter_derivative(const BlockVector &x, BlockVector &dF) = 0;

      /** The inner product of states in the arclength (displacement, scaled). */
      virtual double
      inner(const BlockVector &a, const BlockVector &b) const = 0;

      /** Index, softest eigenvalues and modes of the equilibrium @p x. */
      virtual Stability::Result
      stability(const BlockVector &x) = 0;

      virtual Measures
      measure(const BlockVector &x) = 0;

      /** Full-circle wavenumber and wavelength of a mode (0 if not counted). */
      virtual std::pair<double, double>
      wavenumber(const BlockVector &mode)
      {
        (void)mode;
        return {0, 0};
      }

      /**
       * The wavelength of full-circle wavenumber @p wavenumber, for an
       * analysis that names its modes' wavenumbers (0 if not known).
       */
      virtual double
      wavelength(double wavenumber) const
      {
        (void)wavenumber;
        return 0;
      }

      /** Residual tolerance of the corrector at the current parameter. */
      virtual double
      tolerance() const = 0;
    };

    /** A branch's points, special points, crossings and all of them (records/branch_result.h). */
    using Point        = BranchPoint;
    using SpecialPoint = BranchSpecialPoint;
    using Crossing     = BranchCrossing;
    using Result       = BranchResult;

    BranchFollower(const Parameters &parameters, const dealii::ConditionalOStream &log);

    /** The header line of branches.csv, the parameter named @p parameter. */
    static std::string
    csv_header(const std::string &parameter);

    /** The line of branches.csv for @p point. */
    static std::string
    csv_row(const Point &point);

    /**
     * Follow the branch through the equilibrium @p x at parameter @p lambda
     * (in 'Direction'; from 'Start at' if given, @p x carried there first),
     * then every branch switched onto; @p on_point is called with every new
     * point (for tables written as the run goes). Where a switched branch
     * passes the parameter @p lambda (the given loads'), its state there is
     * solved for and kept in Result::crossings: the equilibria of the given
     * loads that the branches reach.
     */
    Result
    run(Problem                                                       &problem,
        const BlockVector                                             &x,
        double                                                         lambda,
        const std::function<void(const Point &, const BlockVector &)> &on_point = {}) const;

    /**
     * Pseudo-arclength corrector from (@p u0, @p lambda0) along the tangent
     * (@p tu, @p tlambda) by arclength @p ds: on return (u, lambda) solve
     * F = 0 and <tu, u - u0> + w tlambda (lambda - lambda0) = ds. False if
     * Newton does not converge in 'Maximum corrector iterations' (or meets an
     * inadmissible state or a singular bordered system); why, in words, is
     * then last_corrector_failure().
     */
    bool
    correct(Problem           &problem,
            const BlockVector &u0,
            double             lambda0,
            const BlockVector &tu,
            double             tlambda,
            double             ds,
            BlockVector       &u,
            double            &lambda,
            unsigned int      &iterations) const;

    /** Why the last correct() that failed did, e.g. for the log line ending a branch. */
    const std::string &
    last_corrector_failure() const
    {
      return corrector_failure;
    }

  private:
    mutable std::string corrector_failure;

    struct Start
    {
      BlockVector  x, tangent;
      double       lambda, tangent_lambda;
      unsigned int parent;
    };

    /** Follow one branch from @p start; queue the branches that leave it. */
    void
    follow(Problem                                                       &problem,
           const Start                                                   &start,
           double                                                         target,
           unsigned int                                                   id,
           std::deque<Start>                                             &queue,
           Result                                                        &result,
           const std::function<void(const Point &, const BlockVector &)> &on_point) const;

    /**
     * Newton at the fixed parameter @p lambda from @p x (the corrector with
     * the parameter as its constraint); false if it does not converge.
     */
    bool
    solve_at(Problem &problem, BlockVector &x, double lambda) const;

    /**
     * The step from (@p u0, @p l0) along (@p tu, @p tl) by @p ds, which
     * ended at parameter @p l, passes @p target: keep the branch's state
     * there in Result::crossings (branch @p id).
     */
    void
    keep_crossing(Problem           &problem,
                  const BlockVector &u0,
                  double             l0,
                  const BlockVector &tu,
                  double             tl,
                  double             ds,
                  double             l,
                  double             target,
                  unsigned int       id,
                  Result            &result) const;

    /**
     * Carry the equilibrium @p x along its branch from parameter @p from to
     * @p to by Newton at fixed parameters in steps; false if a step fails
     * down to the smallest.
     */
    bool
    carry(Problem &problem, BlockVector &x, double from, double to) const;

    /** The unit tangent (du/dlambda, 1) at @p x, oriented by @p sign in lambda. */
    void
    initial_tangent(Problem &problem, const BlockVector &x, int sign, BlockVector &tu, double &tl)
      const;

    /**
     * Regula falsi (Illinois) along the step from (@p u0, @p l0) along
     * (@p tu, @p tl), between arclength 0 (where g = @p g0) and @p ds (where
     * g = @p g1), on g(u, lambda), to 'Locate tolerance' in the parameter; g
     * may set the stability result it used in its third argument, and @p at
     * holds the last one.
     */
    SpecialPoint
    locate(Problem                                                                       &problem,
           const BlockVector                                                             &u0,
           double                                                                         l0,
           const BlockVector                                                             &tu,
           double                                                                         tl,
           double                                                                         ds,
           double                                                                         g0,
           double                                                                         g1,
           const std::function<double(const BlockVector &, double, Stability::Result &)> &g,
           Stability::Result                                                             &at) const;

    /** A point of a step (arclength @p s along it) where the stability is known. */
    struct BracketEnd
    {
      double            s;
      Stability::Result stability;
      BlockVector       state;
      double            lambda; // the parameter of the state (the corrector's)
    };

    /**
     * The first bifurcation of the step from (@p u0, @p l0) along (@p tu,
     * @p tl) between @p begin and @p end (their indices differ), its
     * critical mode and the mode's wavenumber; not located (and no mode) if
     * a corrector fails on the way. On return @p begin is the bracket's far
     * end, the first point found past the index change: where the next
     * bifurcation of the same step is looked for.
     */
    SpecialPoint
    locate_bifurcation(Problem           &problem,
                       const BlockVector &u0,
                       double             l0,
                       const BlockVector &tu,
                       double             tl,
                       BracketEnd        &begin,
                       const BracketEnd  &end) const;

    /**
     * The index changes along the step from (@p u0, @p l0), between its
     * points @p start and @p end: locate its bifurcations, each while
     * 'Maximum branches' leaves room for the branches switched onto there
     * (the first only when not switching or stopping there), and queue
     * those branches; an index change left over is listed unlocated.
     */
    void
    bifurcations_in_step(Problem           &problem,
                         const BlockVector &u0,
                         double             l0,
                         const BlockVector &tu,
                         double             tl,
                         const BracketEnd  &start,
                         const BracketEnd  &end,
                         unsigned int       id,
                         std::deque<Start> &queue,
                         Result            &result) const;

    /** The parameter component of the unit tangent at @p u, oriented along (@p tu, @p tl). */
    double
    tangent_lambda(Problem &problem, const BlockVector &u, const BlockVector &tu, double tl) const;

    double
    norm(Problem &problem, const BlockVector &u, double lambda) const;

    const Parameters                 &parameters;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
