// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/run/configuration.h>

#include <filesystem>

namespace buckle
{
  using namespace dealii;

  RunParameters::RunParameters()
  {
    ParameterTools::take_defaults(*this);
  }

  void
  RunParameters::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section top(prm, "");
    top.add("Scene", scene, "disc", Patterns::Selection(Scene::names()), Scene::documentation());
    top.add("Model", model, "3d", Patterns::Selection(Model::names()), Model::documentation());
    top.add("Output directory",
            output_directory,
            "output/disc",
            Patterns::Anything(),
            "Folder (created if missing) that receives the parameters used, "
            "the solution table, VTU/PVD files and profiles.");
  }

  void
  RunParameters::check() const
  {
    ParameterTools::require(!output_directory.empty(), "", "Output directory", "must not be empty");
    std::error_code error;
    ParameterTools::require(!std::filesystem::exists(output_directory, error) ||
                              std::filesystem::is_directory(output_directory, error),
                            "",
                            "Output directory",
                            "'" + output_directory + "' exists and is not a directory");
  }

  Configuration::Configuration(ParameterHandler &prm, MPI_Comm comm)
    : prm(prm)
    , comm(comm)
  {
    run.add_parameters(prm);
    material.add_parameters(prm);
    prestretch.add_parameters(prm);
    loads.add_parameters(prm);
    discretisation.add_parameters(prm);
    newton.add_parameters(prm);
    load_path.add_parameters(prm);
    linear_solver.add_parameters(prm);
    output.add_parameters(prm);
    search.add_parameters(prm);
    stability.add_parameters(prm);
    branches.add_parameters(prm);
    voltage.add_parameters(prm);
    fit.add_parameters(prm);
    wavenumber_selection.add_parameters(prm);
    prestretch_thresholds.add_parameters(prm);
    scenes = Scene::create_all(loads, prm);
    models = Model::create_all(prm);
  }

  void
  Configuration::check()
  {
    run.check();
    material.check();
    prestretch.check();
    loads.check();
    newton.check();
    load_path.check();
    search.check();
    branches.check();
    voltage.check();
    fit.check();
    wavenumber_selection.check();
    prestretch_thresholds.check();
    scene().set_prestretch(prestretch);
    scene().set_up();
    check_across_subsections();
  }

  Scene &
  Configuration::scene() const
  {
    return *scenes.at(run.scene);
  }

  const Model &
  Configuration::model() const
  {
    return *models.at(run.model);
  }

  unsigned int
  Configuration::path_level() const
  {
    return discretisation.nested_iteration ? 0 : discretisation.global_refinements;
  }

  LinearSolver::Parameters
  Configuration::path_solver() const
  {
    LinearSolver::Parameters path = linear_solver;
    if (path_level() < discretisation.global_refinements && linear_solver.direct_on_coarse_meshes &&
        (linear_solver.type == "iterative" || linear_solver.is_matrix_free()))
      path.type = "direct";
    return path;
  }
} // namespace buckle
