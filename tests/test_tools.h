// SPDX-License-Identifier: LGPL-2.1-or-later
// Helpers shared by the tests: run the program on parameter text, print
// rounded numbers. Tests write their deterministic results to the file
// "output" (rank 0), which the deal.II harness compares.
#pragma once

#include <buckle/app/driver.h>
#include <buckle/core/electrode_loads.h>
#include <buckle/core/input_error.h>
#include <buckle/core/scene.h>
#include <buckle/fe/problem.h>
#include <buckle/run/configuration.h>

#include <deal.II/base/mpi.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <memory>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

namespace buckle_test
{
  /**
   * Run a full simulation described by @p prm_text; the log goes to @p log
   * (rank 0), or nowhere.
   */
  inline buckle::RunSummary
  run(const std::string &prm_text, MPI_Comm comm = MPI_COMM_WORLD, std::ostream *log = nullptr)
  {
    dealii::ParameterHandler prm;
    std::ostringstream       sink;
    buckle::Driver           driver(comm, prm, log ? *log : sink);
    prm.parse_input_from_string(prm_text);
    return driver.run();
  }

  /** The InputError message a run of @p prm_text stops with, or "no error". */
  inline std::string
  input_error(const std::string &prm_text)
  {
    try
      {
        run(prm_text);
      }
    catch (const buckle::InputError &e)
      {
        return e.what();
      }
    return "no error";
  }

  /** @p x rounded to @p digits significant digits, as text. */
  inline std::string
  round(const double x, const int digits)
  {
    std::ostringstream s;
    s << std::setprecision(digits) << (std::abs(x) < 1e-12 ? 0.0 : x);
    return s.str();
  }

  /** The output stream of the test (only rank 0 writes). */
  inline std::ostream &
  output()
  {
    static std::ofstream      file;
    static std::ostringstream sink;
    if (dealii::Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
      return sink;
    if (!file.is_open())
      file.open("output");
    return file;
  }

  /** A small disc that solves in seconds: diameter 60, electrode 24, thickness 1. */
  inline std::string
  small_disc(const std::string &extra = "")
  {
    return R"(
set Scene = disc
set Output directory = out
subsection Loads
  set Gravity             = 0.01
  set Normal traction     = 0.1
  set Fringing strength   = 0.6
  set Fringe width        = 4
end
subsection Disc
  set Diameter                      = 60
  set Electrode diameter            = 24
  set Element size in active region = 4
  set Element size at clamp         = 8
  set Elements across fringe band   = 2
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
)" + extra;
  }

  /**
   * Every entry of a parameter file bound to its component, @p prm_text
   * parsed and checked: the components' parameters and the scene, for tests
   * that use them without a run.
   */
  struct Input
  {
    explicit Input(const std::string &prm_text)
      : config(prm)
    {
      prm.parse_input_from_string(prm_text);
      config.check();
    }

    dealii::ParameterHandler prm;
    buckle::Configuration    config;
  };

  /**
   * The small disc's scene and Q2-Q1 problem on its coarse mesh, set up but
   * not solved, for tests that work on vectors directly.
   */
  struct SmallDiscProblem
  {
    explicit SmallDiscProblem(const std::string &extra = "")
      : input(small_disc(extra))
      , prm(input.prm)
      , loads(input.config.loads)
      , scene(&input.config.scene())
    {
      problem = std::make_unique<buckle::Problem>(MPI_COMM_WORLD, *scene, 2);
      problem->make_mesh(0);
      problem->setup_system();
    }

    Input                            input;
    dealii::ParameterHandler        &prm;
    const buckle::ElectrodeLoads    &loads;
    buckle::Scene                   *scene;
    std::unique_ptr<buckle::Problem> problem;
  };
  /**
   * A small annulus without gravity whose flat first solution is unstable,
   * with a short deflation sweep (alpha = 1 only).
   */
  inline std::string
  buckling_annulus(const std::string &extra = "")
  {
    return R"(
set Scene = annulus
set Output directory = out
subsection Loads
  set Gravity           = 0
  set Normal traction   = 0.4
  set Fringing strength = 0.6
  set Fringe width      = 4
end
subsection Annulus
  set Diameter                      = 120
  set Electrode outer radius        = 40
  set Electrode width               = 20
  set Element size in active region = 4
  set Element size inside           = 8
  set Element size at clamp         = 10
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
subsection Deflation
  set Enabled            = true
  set Maximum iterations = 40
  set Minimum shift      = 0.9
end
)" + extra;
  }

  /**
   * The (Newton step, linear iterations) of each Newton step on mesh level 1
   * (the refined mesh) of the first solution, from the run summary.
   */
  inline std::vector<std::pair<unsigned int, unsigned int>>
  refined_mesh_linear_iterations(const buckle::RunSummary &summary)
  {
    std::vector<std::pair<unsigned int, unsigned int>> steps;
    for (const auto &mesh : summary.meshes)
      if (mesh.level == 1)
        for (unsigned int i = 0; i < mesh.newton_steps.size(); ++i)
          steps.emplace_back(i + 1, mesh.newton_steps[i].linear_iterations);
    return steps;
  }
} // namespace buckle_test
