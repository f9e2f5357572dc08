// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/parameter_tools.h>
#include <buckle/fe/load_parameter.h>
#include <buckle/fe/newton_solver.h>
#include <buckle/level/level.h>
#include <buckle/records/search_statistics.h>
#include <buckle/search/deflation_sweep.h>
#include <buckle/search/parameter_continuation.h>
#include <buckle/search/solution_recorder.h>
#include <buckle/search/solution_set.h>
#include <buckle/solvers/linear_solver.h>
#include <buckle/stability/stability.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/timer.h>

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  class MooneyRivlin;
  class Scene;

  /**
   * The search for further equilibria after the first: keeps the known
   * solutions (with their mirror images) on the search mesh and on the final
   * mesh, decides whether a converged state is new, finishes each new one on
   * the final level (nested iteration) and hands it to the recorder; runs the
   * strategies that propose states: the deflation sweep (optionally at
   * another kappa, each new state followed back) and parameter continuation.
   * Owns the subsections 'Deflation' and 'Continuation'. It does not follow
   * the load path or write the results block.
   */
  class SolutionSearch
  {
  public:
    struct Parameters
    {
      Parameters();

      DeflationSweep::Parameters        sweep;
      ParameterContinuation::Parameters continuation;
      double                            distinct_tolerance;
      bool                              deflate_images;
      bool                              search_on_coarse_mesh;
      bool                              resume;
      double                            search_kappa = -1; // negative: the given kappa
      bool                              start_from_branches;
      unsigned int                      unstable_mode_starts;
      double                            unstable_mode_amplitude;
      unsigned int                      unstable_mode_rounds;

      /** True if any strategy is on (the starts find solutions without the sweep too). */
      bool
      enabled() const
      {
        return sweep.enabled || continuation.enabled || start_from_branches ||
               unstable_mode_starts > 0;
      }
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
      /** The entries of the seeded starts (branches, unstable modes) and of images. */
      void
      add_start_parameters(ParameterTools::Section &section);
      /** After parsing: check the entries (InputError) and derive 'Search at fringing strength'. */
      void
      check();

      /** 'Search at fringing strength' as given (empty: the given kappa). */
      ParameterTools::OptionalNumber search_kappa_entry;
    };

    /** What the search works with: the run's components, none owned. */
    struct Context
    {
      MPI_Comm                          comm;
      const dealii::ParameterHandler   &prm; // the checkpoint compares them
      Scene                            &scene;
      const ElectrodeLoads             &given_loads;
      const MooneyRivlin               &material;
      unsigned int                      degree;
      unsigned int                      path_level;  // the load path's mesh
      unsigned int                      final_level; // the final mesh
      const LinearSolver::Parameters   &path_solver;
      const LinearSolver::Parameters   &final_solver;
      const NewtonSolver::Parameters   &newton_parameters;
      const NewtonSolver               &newton; // logged, for finishing
      std::string                       checkpoint_directory;
      dealii::TimerOutput              &timer;
      const dealii::ConditionalOStream &log;
      /**
       * The equilibria at the given loads that the branches out of a
       * solution reach (its branches followed on a level, switching at each
       * bifurcation); for 'Start from branches'. May be empty.
       */
      std::function<std::vector<BlockVector>(Level &, const BlockVector &)> branch_states = {};
      /** The analysis (subsection 'Stability') 'Start from unstable modes' uses. */
      const Stability::Parameters *stability = nullptr;
    };

    /** What a search did besides its solutions (records/search_statistics.h). */
    using Statistics = SearchStatistics;

    SolutionSearch(const Parameters &parameters,
                   const Context    &context,
                   Level            &final_level,
                   SolutionRecorder &recorder);

    /**
     * Search from the first solution: @p first on the final level, and
     * @p first_on_path_mesh, the same state on the load path's mesh (used
     * when the search runs there).
     */
    Statistics
    run(const BlockVector &first, const BlockVector &first_on_path_mesh);

  private:
    /**
     * A converged state on the search mesh: report it if it is known, else
     * keep it, finish it on the final level (nested search), record it, and
     * return its images for deflation.
     */
    std::vector<BlockVector>
    accept(const BlockVector &x, SolutionRecord r);

    /** Finish @p y (a search-mesh state) on the final level; false if Newton fails there. */
    bool
    finish_on_final_level(BlockVector &y, SolutionRecord &r);

    /** The deflation sweep, at the given kappa or at 'Search at fringing strength'. */
    void
    sweep(const BlockVector              &first,
          const std::vector<BlockVector> &known,
          const std::vector<BlockVector> &starts);

    /**
     * The states the branches out of @p first reach, accepted as solutions;
     * the new ones are returned, and they and their images added to @p known.
     */
    std::vector<BlockVector>
    branch_starts(const BlockVector &first, std::vector<BlockVector> &known);

    /**
     * 'Start from unstable modes' in its rounds: modes_of() @p first, then of
     * the new solutions of each round in the next.
     */
    void
    mode_starts(const BlockVector        &first,
                std::vector<BlockVector> &known,
                std::vector<BlockVector> &starts);

    /**
     * The states deflated Newton reaches from @p x0 plus and minus each of
     * its most unstable modes, accepted as solutions (of round @p round);
     * the new ones are appended to @p starts, and they and their images to
     * @p known.
     */
    void
    modes_of(const BlockVector        &x0,
             unsigned int              round,
             std::vector<BlockVector> &known,
             std::vector<BlockVector> &starts);

    /** Accept @p x (found by @p how); if new, add it and its images to @p known. */
    bool
    accept_start(const BlockVector &x, SolutionRecord r, std::vector<BlockVector> &known);

    /**
     * The sweep's verdict on a state converged at kappa_s (the detour): new
     * there? then follow it back to the given kappa and accept it there.
     */
    DeflationSweep::Verdict
    classify_elsewhere(const BlockVector        &x,
                       SolutionRecord            r,
                       std::vector<BlockVector> &also_deflate);

    /** The callbacks that step kappa on the search mesh (the detour's path). */
    ParameterContinuation::Callbacks
    kappa_callbacks();

    /** Parameter continuation from the known solutions. */
    void
    continuation();

    /** The log's name of search-mesh solution @p search_id. */
    std::string
    name_of(unsigned int search_id) const;

    /** Log that a state matched @p m (@p where: "on the coarse mesh " or ""). */
    void
    say_known(const SolutionSet::Match &m, const std::string &where, const std::string &who);

    double
    distance(const BlockVector &a, const BlockVector &b) const;

    const Parameters &parameters;
    const Context    &context;
    Level            &final;
    SolutionRecorder &recorder;
    Statistics        statistics;

    bool                           on_coarse_mesh; // search on the load path's mesh
    std::unique_ptr<Level>         coarse;         // that mesh, if so
    Level                         *search = nullptr;
    std::unique_ptr<SolutionSet>   search_set;
    std::unique_ptr<SolutionSet>   final_set;
    std::unique_ptr<DeflationNorm> search_norm;
    std::vector<int>               record_of; // record id of each search solution (-1: none)
    unsigned int                   n_searched = 1;
    // The detour at kappa_s: its set of states and the kappa path.
    std::unique_ptr<SolutionSet>      elsewhere_set;
    unsigned int                      n_elsewhere = 1;
    std::unique_ptr<LoadParameter>    kappa;
    ParameterContinuation::Parameters kappa_parameters;
    std::unique_ptr<NewtonSolver>     quiet;
    dealii::ConditionalOStream        silent;
  };
} // namespace buckle
