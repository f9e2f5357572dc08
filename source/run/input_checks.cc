// SPDX-License-Identifier: LGPL-2.1-or-later
// The rules that join two subsections of a parameter file, one message each.
// A component checks its own entries (its check()); what only a model
// requires is the model's check().
#include <buckle/fe/load_parameter.h>
#include <buckle/run/configuration.h>
#include <buckle/scenes/circular_scene.h>

#include <sstream>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

namespace buckle
{
  namespace
  {
    /** kappa can be changed (@p how: "changed", "stepped", "followed") only with tau_n > 0 and s0 >
     * 0. */
    void
    require_fringe(const ElectrodeLoads &loads,
                   const std::string    &subsection,
                   const std::string    &entry,
                   const std::string    &how)
    {
      ParameterTools::require(loads.tau_n > 0 && loads.fringe_width > 0,
                              subsection,
                              entry,
                              "kappa can only be " + how +
                                " with a normal traction and a fringe width (Loads: tau_n > 0, "
                                "s0 > 0)");
    }

    /** The scene applies electrode loads, or "Subsection/Entry: the scene '...' has no ..." */
    void
    require_electrode_loads(const Configuration &c,
                            const std::string   &subsection,
                            const std::string   &entry,
                            const std::string   &why)
    {
      ParameterTools::require(c.scene().electrode_loads() != nullptr,
                              subsection,
                              entry,
                              "the scene '" + c.run.scene + "' has no electrode loads" + why);
    }

    void
    check_search(const Configuration &c)
    {
      const auto &search = c.search;
      if (search.search_kappa_entry.given())
        require_fringe(c.loads, "Deflation", "Search at fringing strength", "changed");
      const auto &continuation = search.continuation;
      if (!continuation.enabled)
        return;
      const bool   in_kappa = continuation.parameter == "kappa";
      const double value0   = in_kappa ? c.loads.kappa : c.loads.rho_g;
      if (in_kappa)
        require_fringe(c.loads, "Continuation", "Parameter", "stepped");
      std::ostringstream range;
      range << "the starting value " << continuation.parameter << " = " << value0
            << " (subsection 'Loads') lies outside [Minimum, Maximum] = [" << continuation.minimum
            << ", " << continuation.maximum << "]";
      ParameterTools::require(value0 >= continuation.minimum && value0 <= continuation.maximum,
                              "Continuation",
                              value0 < continuation.minimum ? "Minimum" : "Maximum",
                              range.str());
      require_electrode_loads(c, "Continuation", "Enabled", " to follow");
    }

    void
    check_branches(const Configuration &c)
    {
      const auto &branches = c.branches;
      if (!branches.enabled)
        return;
      const bool factor = branches.parameter == "load factor";
      if (!factor)
        require_electrode_loads(c, "Branches", "Parameter", "; follow its 'load factor'");
      const double value =
        factor ? 1.0 : LoadParameter(branches.parameter, c.scene(), c.loads).given_value();
      ParameterTools::require(value >= branches.minimum && value <= branches.maximum,
                              "Branches",
                              "Minimum",
                              "the starting value " + branches.parameter + " = " +
                                std::to_string(value) +
                                " (subsection 'Loads') lies outside [Minimum, Maximum]");
      if (branches.parameter == "kappa")
        require_fringe(c.loads, "Branches", "Parameter", "followed");
    }

    /** The stages asked for that the model must offer, with the words of its message. */
    void
    check_model_features(const Configuration &c)
    {
      const std::vector<std::tuple<bool, Model::Feature, std::string>> asked = {
        {c.search.enabled(), Model::Feature::search, "Deflation/Continuation"},
        {c.voltage.enabled() && c.voltage.leave_unstable,
         Model::Feature::leave_unstable_states,
         "stability analysis for Voltage/Leave unstable states"},
        {c.fit.enabled(), Model::Feature::fit, "Fit"}};
      for (const auto &[on, feature, what] : asked)
        ParameterTools::require(!on || c.model().supports(feature),
                                "",
                                "Model",
                                "the " + c.run.model + " model has no " + what +
                                  " yet: run it with Model = 3d");
    }

    void
    check_wavenumber_selection(const Configuration &c)
    {
      const auto &selection = c.wavenumber_selection;
      if (!selection.enabled)
        return;
      ParameterTools::require(c.scene().circular() != nullptr && c.run.model == "3d",
                              "Wavenumber selection",
                              "Enabled",
                              "needs a circular scene (disc or annulus; the sectors pi/k) in the "
                              "3d model");
      ParameterTools::require(c.loads.tau_n > 0,
                              "Wavenumber selection",
                              "Enabled",
                              "needs a normal traction (Loads/Normal traction > 0): the load "
                              "the branches are followed to");
      ParameterTools::require(!selection.start_load.given() || selection.voltage.given() ||
                                selection.start_load.value() < c.loads.tau_n,
                              "Wavenumber selection",
                              "Start load",
                              "must lie below the load (Loads/Normal traction)");
      ParameterTools::require(!c.voltage.enabled() && !c.fit.enabled(),
                              "Wavenumber selection",
                              "Enabled",
                              "not with a voltage series or a fit in the same run");
    }

    /** Where the matrix-free solver's displacement multigrid can run. */
    void
    check_matrix_free(const Configuration &c)
    {
      if (!c.linear_solver.is_matrix_free())
        return;
      const auto *circular = c.scene().circular();
      ParameterTools::require(c.discretisation.degree == 2 &&
                                (circular == nullptr || circular->symmetry_order() == 2),
                              "Linear solver",
                              "Type",
                              "'matrix-free' needs 'Discretisation/Polynomial degree' = 2 and "
                              "coordinate-aligned mirror planes (no sector other than pi/2)");
#ifdef BUCKLE_USE_PETSC
      ParameterTools::require(false,
                              "Linear solver",
                              "Type",
                              "'matrix-free' needs the Trilinos back end");
#endif
      ParameterTools::require(c.linear_solver.displacement_block_solve == "AMG cycle" &&
                                c.linear_solver.schur_complement == "pressure mass",
                              "Linear solver",
                              "Type",
                              "'matrix-free' has no 'Displacement block solve' = inner CG or "
                              "'Schur complement' = exact");
    }

    void
    check_prestretch(const Configuration &c)
    {
      ParameterTools::require(c.scene().circular() == nullptr ||
                                c.scene().prestretch().is_equibiaxial(),
                              "Prestretch",
                              "Stretch x",
                              "the disc and the annulus take only an equibiaxial prestretch "
                              "(leave 'Stretch x' and 'Stretch y' empty)");
      ParameterTools::require(!c.fit.enabled() || c.scene().prestretch().is_identity(),
                              "Fit",
                              "Gravity profile",
                              "fitting profiles of a prestretched sheet is not supported yet");
      ParameterTools::require(c.scene().exact_solution() == nullptr ||
                                c.scene().prestretch().is_identity(),
                              "Box",
                              "Compare with exact solution",
                              "not with a prestretch (the unknown is then the displacement from "
                              "the prestretched state)");
      ParameterTools::require(!c.voltage.enabled() || c.scene().prestretch().is_identity() ||
                                c.voltage.reference_thickness.given(),
                              "Voltage",
                              "Reference thickness",
                              "a prestretched sheet's voltage law needs the unstretched "
                              "calibration's D_ref (its first solution is thinned by the "
                              "prestretch)");
    }

    void
    check_thresholds(const Configuration &c)
    {
      if (!c.prestretch_thresholds.enabled)
        return;
      const std::string section = "Prestretch thresholds";
      ParameterTools::require(c.run.scene == "disc",
                              section,
                              "Enabled",
                              "the study is of the disc (Scene = disc)");
      ParameterTools::require(c.loads.tau_n > 0 && c.voltage.reference_voltage > 0,
                              section,
                              "Enabled",
                              "needs the voltage law's reference: Loads/Normal traction > 0 at "
                              "Voltage/Reference voltage");
      ParameterTools::require(c.scene().prestretch().is_identity(),
                              section,
                              "Enabled",
                              "the study sets the prestretch itself ('Prestretches'): leave "
                              "subsection 'Prestretch' at 1");
      ParameterTools::require(!c.wavenumber_selection.enabled && !c.voltage.enabled() &&
                                !c.fit.enabled(),
                              section,
                              "Enabled",
                              "not with a wavenumber selection, a voltage series or a fit in "
                              "the same run");
    }
  } // namespace

  void
  Configuration::check_across_subsections() const
  {
    check_prestretch(*this);
    check_matrix_free(*this);
    check_thresholds(*this);
    check_search(*this);
    check_branches(*this);
    ParameterTools::require(!voltage.enabled() ||
                              (scene().electrode_loads() != nullptr && loads.tau_n > 0),
                            "Voltage",
                            "Voltages",
                            "a voltage series needs electrode loads with a normal traction "
                            "(Loads/Normal traction > 0: the reference voltage's)");
    ParameterTools::require(!fit.enabled() ||
                              (scene().electrode_loads() != nullptr && loads.tau_n > 0 &&
                               loads.tau_t > 0 && loads.rho_g > 0),
                            "Fit",
                            "Gravity profile",
                            "a fit needs electrode loads whose rho_g, tau_n and tau_t (the "
                            "starting guesses, subsection 'Loads') are positive");
    ParameterTools::require(!search.start_from_branches || branches.enabled,
                            "Deflation",
                            "Start from branches",
                            "needs subsection 'Branches' enabled (its parameter and range)");
    model().check(*this);
    check_model_features(*this);
    if (discretisation.start_from_axisymmetric)
      {
        ParameterTools::require(scene().circular() != nullptr &&
                                  model().supports(Model::Feature::start_from_axisymmetric),
                                "Discretisation",
                                "Start from axisymmetric",
                                "needs a circular scene (disc or annulus) in the 3d model");
        ParameterTools::require(!search.enabled() && !fit.enabled(),
                                "Discretisation",
                                "Start from axisymmetric",
                                "not with a deflation sweep, continuation or fit, which need the "
                                "load path's coarse mesh");
      }
    check_wavenumber_selection(*this);
    scene().check_resolution(discretisation.global_refinements);
  }
} // namespace buckle
