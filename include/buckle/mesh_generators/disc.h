#pragma once

#include <buckle/electrode_loads.h>
#include <buckle/scene.h>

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
    enum BoundaryId : dealii::types::boundary_id
    {
      clamp      = 0,
      symmetry_x = 1,
      symmetry_y = 2,
      bottom     = 3,
      top        = 4
    };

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

    /** Radii of the ring nodes outside the square core, innermost first. */
    const std::vector<double> &
    ring_radii() const
    {
      return radii;
    }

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

    // The mesh plan, fixed by the constructor.
    unsigned int        n_angular;       // cells along the quarter arc
    double              core_side;       // side of the square core
    unsigned int        n_transition;    // rings from the square to the first circle
    std::vector<double> radii;           // polar ring radii
    unsigned int        band_elements;   // radial elements across the fringe band
  };
} // namespace buckle
