#pragma once

#include <buckle/mesh_generators/circular_scene.h>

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
  class DiscScene : public CircularScene
  {
  public:
    static void
    declare_parameters(dealii::ParameterHandler &prm);

    DiscScene(dealii::ParameterHandler &prm, const ElectrodeLoads &loads);

    std::string
    description() const override;

  private:
    double
    edge_distance(const dealii::Point<3> &X, dealii::Tensor<1, 3> &normal) const override;

    void
    plan_rings();

    double       electrode_radius;
    double       active_size;
    double       clamp_size;
    double       growth_ratio;
    unsigned int fringe_elements;
    unsigned int layers;
  };
} // namespace buckle
