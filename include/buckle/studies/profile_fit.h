// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/level/level.h>
#include <buckle/records/fit_result.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <string>
#include <vector>

namespace buckle
{
  class Scene;

  /**
   * Fitting the model to measured profiles, the paper's procedure automated
   * (SPEC 7): rho_g (and, if asked, the horizontal stretch factor of the
   * measured positions) from the profile at 0 V, with no electric load;
   * then tau_n and tau_t (or tau_n alone at fixed kappa) from the profile at
   * the reference voltage, rho_g and the stretch held. Each is a Levenberg-Marquardt-damped
   * Gauss-Newton least-squares fit of the model's mid-surface deflection at the measured
   * (stretched) positions, in the deformed frame (where the laser sees it),
   * to the measured deflections. The Jacobian is exact: the loads are dead
   * and linear in each parameter, so the state's sensitivity is one linear
   * solve with the equilibrium's Jacobian. Every model evaluation is Newton
   * from the previous state (halving the step in the loads where it fails);
   * a stage runs on the coarse mesh until it has converged and then on the
   * final mesh. Standard errors come from the final Jacobian and residual.
   */
  class ProfileFit
  {
  public:
    struct Parameters
    {
      Parameters();

      std::string  gravity_file;   // empty: no fit
      std::string  reference_file; // the profile at the reference voltage
      std::string  units;
      double       thickness_mm;
      bool         fit_stretch = false;
      bool         fit_tangential;
      double       stretch = 1;
      double       tolerance;
      unsigned int max_iterations;

      /** 'Stretch factor' as given: a number or 'fit'. */
      std::string stretch_entry;

      /** The profiles, read (and checked) by check(). */
      MeasuredProfile gravity;
      MeasuredProfile reference;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check();

      bool
      enabled() const
      {
        return !gravity_file.empty();
      }
    };

    /** A fitted quantity and one stage of the fit (records/fit_result.h). */
    using Estimate = FitEstimate;
    using Stage    = FitStage;

    /** One Gauss-Newton iterate, for the log and fit.csv. */
    struct Iterate
    {
      std::string         stage;
      unsigned int        mesh_level  = 0;
      unsigned int        iteration   = 0;
      unsigned int        evaluations = 0; // so far, this stage
      std::vector<double> values;
      double              rms_residual = 0;
    };

    /** What a fit found (records/fit_result.h). */
    using Result = FitResult;

    /** @p given: the loads of subsection 'Loads', the starting guesses. */
    ProfileFit(const Parameters                 &parameters,
               Scene                            &scene,
               const ElectrodeLoads             &given,
               const NewtonSolver               &newton,
               const dealii::ConditionalOStream &log);

    /**
     * Fit on @p coarse (nullptr: only on @p fine) and then on @p fine; the
     * states are each level's equilibrium at the given loads on entry, and
     * the fitted reference-voltage equilibrium on return (the scene then
     * carries the fitted loads). @p on_iterate receives every accepted
     * iterate. Throws ConvergenceFailure where Newton fails at every damping.
     */
    Result
    run(Level                                      *coarse,
        BlockVector                                &coarse_state,
        Level                                      &fine,
        BlockVector                                &fine_state,
        const std::function<void(const Iterate &)> &on_iterate);

  private:
    /** What a stage fits and to what. */
    struct Unknowns;
    /** A level with its state and the loads that state is in equilibrium with. */
    struct Model;

    /** Gauss-Newton of one stage on one level, from @p theta (updated). */
    void
    fit(const Unknowns                             &unknowns,
        Model                                      &model,
        std::vector<double>                        &theta,
        Stage                                      &stage,
        const std::function<void(const Iterate &)> &on_iterate) const;

    /** The model's equilibrium at @p loads from the model's state; false if Newton fails. */
    bool
    solve(Model &model, const ElectrodeLoads &loads) const;

    /**
     * The model's deflection at each data position of @p unknowns (stretched),
     * in its state at the values @p theta, and with @p jacobian its
     * derivative by each unknown (a row a point).
     */
    std::vector<double>
    deflections(const Unknowns                   &unknowns,
                Model                            &model,
                const std::vector<double>        &theta,
                std::vector<std::vector<double>> *jacobian) const;

    const Parameters                 &parameters;
    Scene                            &scene;
    const ElectrodeLoads              given;
    const NewtonSolver               &newton;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
