#pragma once

#include <buckle/electrode_loads.h>
#include <buckle/mesh_generators/polar_sheet.h>
#include <buckle/scene.h>

#include <memory>
#include <vector>

namespace buckle
{
  /**
   * The paper's circular electrode: a clamped disc of diameter L (outer
   * cylinder u = 0) with a centred electrode of diameter l0 on both faces.
   * Simulates a quarter (symmetry planes x = 0 and y = 0), half (y = 0) or the
   * full disc. The coarse mesh is polar outside a square core: uniform
   * in-plane size h_a over the electrode, the fringe band and the electrode
   * edge aligned with element faces, then geometric growth to h_c at the
   * clamp; elements may be much wider than thick.
   */
  class DiscScene : public Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    DiscScene(dealii::ParameterHandler &prm, const ElectrodeLoads &loads);

    std::string
    description() const override;
    void
    create_coarse_mesh(dealii::Triangulation<3> &tria) const override;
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

  private:
    void
    plan_rings();

    const ElectrodeLoads &loads;
    double                outer_radius;
    double                electrode_radius;
    std::string           domain; // quarter | half | full
    double                active_size;
    double                clamp_size;
    double                growth_ratio;
    unsigned int          fringe_elements;
    unsigned int          layers;

    std::unique_ptr<PolarSheet> sheet;         // the mesh plan, fixed by the constructor
    unsigned int                band_elements; // radial elements across the fringe band
  };
} // namespace buckle
