#pragma once

#include <buckle/electrode_loads.h>
#include <buckle/mesh_generators/polar_sheet.h>
#include <buckle/scene.h>

#include <memory>

namespace buckle
{
  /**
   * The paper's annular electrode: a clamped disc of diameter L with an
   * electrode r0 <= r <= R0 (width l0 = R0 - r0) on both faces and a fringe
   * band at each edge, the inner one pointing radially inward. Quarter disc by
   * default, half disc for long wavelengths. The polar mesh resolves the
   * electrode with in-plane size h_a along the arc and across the annulus;
   * both edges and both bands are element faces.
   */
  class AnnulusScene : public Scene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    AnnulusScene(dealii::ParameterHandler &prm, const ElectrodeLoads &loads);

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

    /** Ripples are counted along r = r0 + l0/2 over the simulated sector. */
    bool
    ripple_circle(double &radius, double &sector_angle) const override;

    double
    ripple_radius() const
    {
      return 0.5 * (inner_radius + outer_electrode_radius);
    }

  private:
    /** Signed distance to the nearest electrode edge and the outward normal there. */
    double
    edge_distance(const dealii::Point<3> &X, dealii::Tensor<1, 3> &normal) const;

    const ElectrodeLoads &      loads;
    double                      outer_radius;
    double                      inner_radius;           // r0
    double                      outer_electrode_radius; // R0
    std::string                 domain;
    double                      active_size;
    double                      inner_size;
    double                      clamp_size;
    double                      growth_ratio;
    unsigned int                fringe_elements;
    unsigned int                layers;
    std::unique_ptr<PolarSheet> sheet;
    unsigned int                band_elements = 0; // fewest radial elements in one band
  };
} // namespace buckle
