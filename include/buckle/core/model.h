// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <deal.II/base/parameter_handler.h>

#include <functional>
#include <map>
#include <memory>
#include <string>

namespace buckle
{
  class Configuration;
  struct RunContext;

  /**
   * A model of the sheet ('Model' entry): the run's stages on its own
   * discretisation. Each model is one folder whose file registers it with a
   * static Model::Registration (name, documentation, factory), says which of
   * the optional stages it offers, checks what only it requires of the
   * configuration, and runs. The driver knows models only through this
   * interface; a model must not write outside the RunContext's writer.
   */
  class Model
  {
  public:
    /** The stages a parameter file may ask for that a model may lack. */
    enum class Feature
    {
      search,                  // Deflation, Continuation, seeded searches
      fit,                     // subsection 'Fit'
      leave_unstable_states,   // Voltage/Leave unstable states (a 3D stability analysis)
      start_from_axisymmetric, // Discretisation/Start from axisymmetric
    };

    virtual ~Model() = default;

    /** Whether the model offers @p feature. */
    virtual bool
    supports(Feature feature) const = 0;

    /** Declare the entries only this model uses, each bound (ParameterTools::Section). */
    virtual void
    add_parameters(dealii::ParameterHandler &)
    {}

    /** After the configuration is checked: what only this model requires of it (InputError). */
    virtual void
    check(const Configuration &) const
    {}

    /** The linear solver of the final mesh, for the log and the summary. */
    virtual std::string
    linear_solver(const Configuration &configuration) const = 0;

    /** Solve, write the outputs and fill the summary; throws ConvergenceFailure. */
    virtual void
    run(Configuration &configuration, RunContext &context) const = 0;

    /**
     * Made once per model, at static initialisation: enters the model in
     * the registry that the 'Model' entry and create_all() use.
     */
    struct Registration
    {
      using Create = std::function<std::unique_ptr<Model>()>;
      /** @p documentation: the 'Model' entry's words on it, starting with its quoted name. */
      Registration(const std::string &name, const std::string &documentation, const Create &create);
    };

    /** The registered names, as a Patterns::Selection list ("3d|axisymmetric"). */
    static std::string
    names();

    /** The documentation of the 'Model' entry: each model's words. */
    static std::string
    documentation();

    /** One object of every registered model, by name, each with its entries bound to @p prm. */
    static std::map<std::string, std::unique_ptr<Model>>
    create_all(dealii::ParameterHandler &prm);
  };
} // namespace buckle
