#pragma once

#include <buckle/scene.h>

#include <deal.II/base/parsed_function.h>

#include <array>
#include <memory>
#include <string>

namespace buckle
{
  /**
   * Verification scene: the block [0,Lx] x [0,Ly] x [0,Lz] on a uniform mesh,
   * each face clamped, a symmetry plane (normal displacement zero), free, or
   * loaded by a traction given as an expression of the reference coordinates;
   * a body force expression; and optionally the exact (u, p) for error norms.
   * Boundary ids 0..5 are the faces xmin, xmax, ymin, ymax, zmin, zmax.
   */
  class BoxScene : public Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    explicit BoxScene(dealii::ParameterHandler &prm);

    std::string
    description() const override;
    void
    create_coarse_mesh(dealii::Triangulation<3> &tria) const override;
    double
    n_coarse_cells() const override;
    std::string
    subsection() const override;
    std::vector<DirichletCondition>
    dirichlet_conditions() const override;
    bool
    is_loaded_boundary(dealii::types::boundary_id id) const override;
    dealii::Tensor<1, 3>
    body_force(const dealii::Point<3> &X) const override;
    dealii::Tensor<1, 3>
    surface_traction(const dealii::Point<3> &X, dealii::types::boundary_id id) const override;
    unsigned int
    region(const dealii::Point<3> &X) const override;
    dealii::Point<3>
    central_point() const override;
    bool
    on_midline(const dealii::Point<3> &X, double &coordinate) const override;
    void
    check_resolution(unsigned int global_refinements) const override;
    const dealii::Function<3> *
    exact_solution() const override;

  private:
    dealii::Point<3>                                                 size;
    std::array<unsigned int, 3>                                      subdivisions;
    std::array<std::string, 6>                                       condition;
    std::array<std::unique_ptr<dealii::Functions::ParsedFunction<3>>, 6> traction;
    std::unique_ptr<dealii::Functions::ParsedFunction<3>>            body;
    std::unique_ptr<dealii::Functions::ParsedFunction<3>>            exact;
  };
} // namespace buckle
