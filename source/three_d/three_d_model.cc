// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/model.h>
#include <buckle/run/configuration.h>
#include <buckle/run/run_context.h>
#include <buckle/three_d/three_d_run.h>

namespace buckle
{
  namespace
  {
    /** The registered model '3d': the sheet in three dimensions, every stage (ThreeDRun). */
    class ThreeDModel : public Model
    {
    public:
      bool
      supports(const Feature) const override
      {
        return true;
      }

      /** The whole mesh must fit in memory (Problem::Parameters::check_size). */
      void
      check(const Configuration &config) const override
      {
        config.discretisation.check_size(config.scene().n_coarse_cells(),
                                         config.scene().subsection(),
                                         config.comm);
      }

      std::string
      linear_solver(const Configuration &config) const override
      {
        return config.linear_solver.description();
      }

      void
      run(Configuration &config, RunContext &context) const override
      {
        ThreeDRun(config, context)
          .run(context.material, context.writer, context.timer, context.summary);
      }
    };

    const Model::Registration registration(
      "3d",
      "'3d': the sheet in three dimensions on the scene's simulated domain (its Pi is that of "
      "the domain: a quarter, half or full disc).",
      [] { return std::make_unique<ThreeDModel>(); });
  } // namespace
} // namespace buckle
