// SPDX-License-Identifier: LGPL-2.1-or-later
// A scene is one file: this test defines a scene of its own (a clamped square
// sheet under gravity, 'test plate', with its subsection), registers it with
// Scene::Registration exactly as scenes/*.cc do, and runs it through the
// program's Driver by name, following doc/contributing.md ("Add a scene").
// Nothing else in the program knows of it: the 'Scene' entry's pattern and
// documentation, the declaration of its subsection and the factory all come
// from the registry.
#include "test_tools.h"

#include <buckle/core/scene.h>

#include <deal.II/grid/grid_generator.h>

#include <cmath>

namespace
{
  using namespace dealii;

  /** A square sheet L x L x D0, clamped on its four sides, under gravity rho_g. */
  class TestPlate : public buckle::Scene
  {
  public:
    /** @p loads: those of subsection 'Loads' (parsed by the time the plate is used). */
    explicit TestPlate(const buckle::ElectrodeLoads &loads)
      : loads(loads)
    {}

    void
    add_parameters(ParameterHandler &prm) override
    {
      buckle::ParameterTools::Section entries(prm, "Test plate");
      entries.add("Side", side, "40", Patterns::Double(0.0), "Side L of the square.");
      entries.add("Cells per side", cells, "6", Patterns::Integer(1), "Coarse cells along a side.");
    }

    std::string
    description() const override
    {
      return "test plate: side " + std::to_string(side);
    }
    void
    create_coarse_mesh(Triangulation<3> &tria) const override
    {
      GridGenerator::subdivided_hyper_rectangle(
        tria, {cells, cells, 1u}, Point<3>(), Point<3>(side, side, 1.0), false);
      for (const auto &cell : tria.active_cell_iterators())
        for (const auto f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const Point<3> c = cell->face(f)->center();
              cell->face(f)->set_boundary_id(c[2] < 1e-9 || c[2] > 1 - 1e-9 ? 1 : 0);
            }
    }
    double
    n_coarse_cells() const override
    {
      return cells * cells;
    }
    std::string
    subsection() const override
    {
      return "Test plate";
    }
    std::vector<buckle::DirichletCondition>
    dirichlet_conditions() const override
    {
      return {{0, {{true, true, true}}}};
    }
    bool
    is_loaded_boundary(types::boundary_id) const override
    {
      return false;
    }
    Tensor<1, 3>
    mounted_body_force(const Point<3> &) const override
    {
      Tensor<1, 3> b;
      b[2] = -loads.rho_g;
      return b;
    }
    Tensor<1, 3>
    mounted_surface_traction(const Point<3> &, types::boundary_id) const override
    {
      return Tensor<1, 3>();
    }
    unsigned int
    mounted_region(const Point<3> &) const override
    {
      return 0;
    }
    Point<3>
    mounted_central_point() const override
    {
      return Point<3>(side / 2, side / 2, 0.5);
    }
    bool
    mounted_on_midline(const Point<3> &X, double &coordinate) const override
    {
      coordinate = X[0];
      return std::abs(X[1] - side / 2) < 1e-9 && std::abs(X[2] - 0.5) < 1e-9;
    }
    void
    check_resolution(unsigned int) const override
    {}

  private:
    const buckle::ElectrodeLoads &loads;
    double                        side;
    unsigned int                  cells;
  };

  const buckle::Scene::Registration registration(
    "test plate",
    "a clamped square sheet, defined and registered by tests/scenes/scene_registration.cc",
    [](const buckle::ElectrodeLoads &loads) { return std::make_unique<TestPlate>(loads); });
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  std::ostream                    &out = buckle_test::output();
  out << "registered scenes: " << buckle::Scene::names() << std::endl;
  const auto s = buckle_test::run(R"(
set Scene = test plate
set Output directory = out
subsection Loads
  set Gravity = 1e-4
end
subsection Test plate
  set Side = 40
end
subsection Discretisation
  set Global refinements = 0
end
subsection Output
  set Write VTU = false
end
)");
  out << "DoFs " << s.n_dofs << ", Pi = " << buckle_test::round(s.solution.energy.total(), 5)
      << ", central deflection " << buckle_test::round(s.solution.central_deflection, 5)
      << std::endl;
  out << "sags (deflection < 0), gravity potential < 0 < strain energy: "
      << (s.solution.central_deflection < 0 && s.solution.energy.gravity < 0 &&
              s.solution.energy.strain > 0 ?
            "yes" :
            "NO")
      << std::endl;
}
