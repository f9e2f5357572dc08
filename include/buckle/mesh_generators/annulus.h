#pragma once

#include <buckle/mesh_generators/circular_scene.h>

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
  class AnnulusScene : public CircularScene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    AnnulusScene(dealii::ParameterHandler &prm, const ElectrodeLoads &loads);

    std::string
    description() const override;

    /** Ripples are counted along r = r0 + l0/2 over the simulated sector. */
    bool
    ripple_path(unsigned int                   samples,
                std::vector<dealii::Point<3>> &points,
                double &                       length) const override;

    double
    ripple_radius() const
    {
      return 0.5 * (inner_radius + outer_electrode_radius);
    }

  private:
    double
    edge_distance(const dealii::Point<3> &X, dealii::Tensor<1, 3> &normal) const override;

    double       inner_radius;           // r0
    double       outer_electrode_radius; // R0
    double       active_size;
    double       inner_size;
    double       clamp_size;
    double       growth_ratio;
    unsigned int fringe_elements;
    unsigned int layers;
  };
} // namespace buckle
