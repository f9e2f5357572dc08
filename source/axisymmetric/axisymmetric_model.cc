// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/axisymmetric/axisymmetric_run.h>
#include <buckle/core/model.h>
#include <buckle/run/configuration.h>
#include <buckle/run/run_context.h>
#include <buckle/scenes/circular_scene.h>

namespace buckle
{
  namespace
  {
    /**
     * The registered model 'axisymmetric': the meridian of an axisymmetric
     * sheet, with its Fourier-mode stability (entry Stability/Maximum
     * wavenumber, its own). Runs an AxisymmetricRun.
     */
    class AxisymmetricModel : public Model
    {
    public:
      bool
      supports(const Feature) const override
      {
        return false;
      }

      void
      add_parameters(dealii::ParameterHandler &prm) override
      {
        fourier.add_parameters(prm);
      }

      void
      check(const Configuration &config) const override
      {
        ParameterTools::require(config.scene().circular() != nullptr,
                                "",
                                "Model",
                                "the axisymmetric model needs a circular scene (disc or annulus), "
                                "not '" +
                                  config.run.scene + "'");
      }

      std::string
      linear_solver(const Configuration &) const override
      {
        return "direct (UMFPACK), every rank";
      }

      void
      run(Configuration &config, RunContext &context) const override
      {
        const AxisymmetricRun run(*config.scene().circular(),
                                  context.material,
                                  config,
                                  fourier,
                                  context.newton,
                                  context.log);
        run.run(context.writer, context.timer, context.summary);
      }

    private:
      FourierStability::Parameters fourier;
    };

    const Model::Registration registration(
      "axisymmetric",
      "'axisymmetric' (disc and annulus only): the meridian (R, Z) of an axisymmetric sheet in "
      "two dimensions with the hoop stretch 1 + u_r/R, the same mesh sizes along the radius and "
      "through the thickness, the same loads and load path, solved on its final mesh with a "
      "direct solver; its Pi is that of the full disc. It finds the axisymmetric state and its "
      "voltage series; no search, branches, fit or stability analysis yet.",
      [] { return std::make_unique<AxisymmetricModel>(); });
  } // namespace
} // namespace buckle
