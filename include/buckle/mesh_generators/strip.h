#pragma once

#include <buckle/electrode_loads.h>
#include <buckle/scene.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * The paper's long rectangular strip: the half width 0 <= x <= L0/2 of a
   * sheet held by a frame at x = L0/2 (clamped), with the electrode
   * 0 <= x <= l0/2 over the whole height 0 <= y <= H0. The plane x = 0 is a
   * symmetry plane (u_x = 0); the ends y = 0 and y = H0 hold u_y = 0 (the
   * paper's periodic symmetry), so the sheet is a portion of a longer one. The
   * single electrode edge x = l0/2 carries the fringe band, its traction
   * pointing in +x, towards the frame. The coarse mesh is a tensor product:
   * uniform along y (symmetric under y -> H0 - y, an even number of cells so
   * that y = H0/2 is an element face), in x uniform over the electrode, the
   * band's edges and the electrode edge at element faces, then graded to the
   * clamp. Boundary ids: 0 clamp, 1 plane x = 0, 2 both ends y = 0 and
   * y = H0, 3 bottom, 4 top.
   */
  class StripScene : public Scene
  {
  public:
    enum BoundaryId : dealii::types::boundary_id
    {
      clamp      = 0,
      symmetry_x = 1,
      ends_y     = 2,
      bottom     = 3,
      top        = 4
    };

    static void
    declare_parameters(dealii::ParameterHandler &prm);

    StripScene(dealii::ParameterHandler &prm, const ElectrodeLoads &loads);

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

    /** The mid-surface point x = 0, y = H0/2. */
    dealii::Point<3>
    central_point() const override;

    /** The line y = H0/2 of the mid-surface, across the strip's width (x). */
    bool
    on_midline(const dealii::Point<3> &X, double &coordinate) const override;
    void
    check_resolution(unsigned int global_refinements) const override;
    /** y -> H0 - y and, without gravity, the mid-plane, with their product. */
    std::vector<Symmetry>
    symmetries() const override;

    /** Ripples are counted along the electrode: x = 0 on the mid-surface, 0 <= y <= H0. */
    bool
    ripple_path(unsigned int                   samples,
                std::vector<dealii::Point<3>> &points,
                double &                       length) const override;

    /** Element faces across the width (x), from 0 to L0/2. */
    const std::vector<double> &
    x_faces() const
    {
      return x_coordinates;
    }

  private:
    /** Signed distance of @p X to the electrode edge x = l0/2 (negative on it). */
    double
    edge_distance(const dealii::Point<3> &X) const;

    /** Extend the x plan to @p to in @p n equal steps. */
    void
    add_uniform(double to, unsigned int n);

    /**
     * Extend the x plan to the clamp, growing from @p h_first by @p ratio up
     * to @p h_max, scaled so that the last face is the clamp; InputError
     * naming 'Growth ratio' if that takes more than
     * ParameterTools::max_elements_per_direction cells.
     */
    void
    grow_to_clamp(double h_first, double ratio, double h_max);

    const ElectrodeLoads &loads;
    double                half_width;           // L0/2
    double                height;               // H0
    double                electrode_half_width; // l0/2
    double                size_along;           // h_y, along the electrode
    double                size_across;          // h_x, across the active region
    double                clamp_size;
    double                growth_ratio;
    unsigned int          fringe_elements;
    unsigned int          layers;
    unsigned int          y_cells       = 0;
    unsigned int          band_elements = 0; // coarse elements across the fringe band
    std::vector<double>   x_coordinates;     // element faces in x, 0 ... L0/2
  };
} // namespace buckle
