// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/deflation_norm.h>
#include <buckle/fe/nonlinear_system.h>
#include <buckle/fe/problem.h>
#include <buckle/records/search_statistics.h>
#include <buckle/search/deflation.h>
#include <buckle/search/sweep_checkpoint.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <functional>
#include <string>
#include <vector>

namespace buckle
{
  /**
   * The paper's search for many equilibria: starting from a known solution,
   * solve the deflated system G = m F by Newton's method (the deflated step is
   * the undeflated one scaled), restart from every new solution plus a small
   * perturbation, and when the solver fails (iteration limit, or the
   * undeflated residual above a cap, which also resets the guess to the first
   * solution) lower the shift alpha by a fixed ratio until it falls below a
   * minimum. Decides nothing about what a solution means: the caller's
   * callback says whether a converged state is new.
   */
  class DeflationSweep
  {
  public:
    struct Parameters
    {
      Parameters();

      bool                      enabled;
      double                    power;
      double                    initial_shift;
      double                    shift_ratio;
      double                    minimum_shift;
      unsigned int              max_iterations;
      double                    residual_cap;
      double                    perturbation;
      double                    minimum_step;
      unsigned int              inverse_iterations;
      unsigned int              restart_modes;
      unsigned int              max_solutions;
      double                    time_limit;
      double                    maximum_step;
      bool                      log_iterations;
      double                    jacobian_reuse; // modified Newton's contraction bound
      DeflationNorm::Parameters norm;

      /**
       * Entries of subsection 'Deflation', in the subsection @p prm is in
       * (its owner, SolutionSearch, enters it).
       */
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(ParameterTools::Section &section);
      /** The entries of the restarts, the step limits and the sweep's bounds. */
      void
      add_restart_parameters(ParameterTools::Section &section);
      /** After parsing: check the entries (InputError) and derive what follows from them. */
      void
      check() const;
    };

    /** What the caller says of a converged state. */
    enum class Verdict
    {
      new_solution, // keep it and deflate it
      known         // a known solution or its image: deflate it, do not report it
    };

    /** How a deflated solve found a state. */
    struct Found
    {
      double       shift;
      unsigned int iterations;
      double       residual;
      unsigned int kept_jacobians = 0; // steps with an earlier Jacobian (modified Newton)
    };

    DeflationSweep(const Parameters                 &parameters,
                   double                            absolute_tolerance,
                   double                            relative_tolerance,
                   const dealii::ConditionalOStream &log);

    /** What a sweep did (records/search_statistics.h). */
    using Statistics = SweepStatistics;

    /**
     * Says what a converged state is; may add further states to deflate
     * (e.g. the mirror images of a new solution) to its third argument.
     */
    using Classifier =
      std::function<Verdict(const BlockVector &, const Found &, std::vector<BlockVector> &)>;

    /**
     * Sweep from @p first (a converged solution at full load), deflating
     * @p first and @p also_deflate from the start. @p classify is called with
     * every converged state. With a @p checkpoint, first replays its journal
     * (the outcomes and states of a stopped run's solves, without solving),
     * then journals every solve that ends (not one cut short by the time
     * limit). With @p starts (known solutions, e.g. the states the branches
     * reach, deflated through @p also_deflate), the alpha schedule runs once
     * from each of them in turn, then from @p first.
     */
    Statistics
    run(NonlinearSystem                &system,
        const Problem                  &problem,
        const BlockVector              &first,
        const std::vector<BlockVector> &also_deflate,
        const Classifier               &classify,
        SweepCheckpoint                *checkpoint = nullptr,
        const std::vector<BlockVector> &starts     = {}) const;

    /**
     * One deflated Newton solve outside the sweep: from @p x at shift
     * @p alpha, deflating @p known (the sweep's norm and power); true if
     * |F| converged. Not journaled.
     */
    bool
    solve_deflated(NonlinearSystem                &system,
                   const Problem                  &problem,
                   const std::vector<BlockVector> &known,
                   double                          alpha,
                   BlockVector                    &x,
                   Found                          &found) const;

    /**
     * solve_deflated() from @p x0 plus @p sign times @p amplitude along
     * @p mode (scaled to length @p amplitude in the sweep's norm); where
     * Newton takes no step from the start (strained past the residual cap,
     * or inverted) the amplitude is halved, up to three times. @p x is the
     * state reached and @p amplitude the one used; true if |F| converged.
     */
    bool
    solve_along_mode(NonlinearSystem                &system,
                     const Problem                  &problem,
                     const std::vector<BlockVector> &known,
                     double                          alpha,
                     const BlockVector              &x0,
                     const BlockVector              &mode,
                     int                             sign,
                     double                         &amplitude,
                     BlockVector                    &x,
                     Found                          &found) const;

  private:
    /** Deflated Newton from @p x; returns true if |F| converged. */
    bool
    solve(NonlinearSystem              &system,
          const Deflation<BlockVector> &deflation,
          BlockVector                  &x,
          Found                        &found,
          bool                         &capped) const;

    /** The softest modes at the solution restarts start from. */
    struct SoftModes
    {
      int                      base_id = -1; // which solution they belong to
      std::vector<BlockVector> modes;        // M-orthonormal
      std::vector<double>      eigenvalues;  // Rayleigh quotients
    };

    /** A smooth pseudo-random bending field, the same on any number of ranks. */
    BlockVector
    random_field(const Problem &problem, unsigned int seed) const;

    void
    compute_soft_modes(NonlinearSystem              &system,
                       const Problem                &problem,
                       const Deflation<BlockVector> &deflation,
                       const BlockVector            &x,
                       unsigned int                  seed,
                       SoftModes                    &soft) const;

    /**
     * x plus a perturbation of the set size: a random field, or with inverse
     * iterations a random combination of the soft modes at x (solution
     * @p base_id, computed on first use).
     */
    BlockVector
    perturbed(NonlinearSystem              &system,
              const Problem                &problem,
              const Deflation<BlockVector> &deflation,
              const BlockVector            &x,
              unsigned int                  base_id,
              unsigned int                  seed,
              SoftModes                    &soft) const;

    /**
     * True once the sweep has run longer than its time limit: the same
     * decision on every rank (the slowest rank's clock).
     */
    bool
    out_of_time() const;

    const Parameters                 &parameters;
    double                            absolute_tolerance;
    double                            relative_tolerance;
    const dealii::ConditionalOStream &log;
    mutable dealii::Timer             sweep_timer; // since run() began
    mutable MPI_Comm                  comm = MPI_COMM_WORLD;
  };
} // namespace buckle
