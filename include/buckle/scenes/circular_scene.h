// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/mesh_generators/polar_sheet.h>
#include <buckle/scenes/electrode_scene.h>

#include <memory>
#include <string>

namespace buckle
{
  /**
   * What the circular-electrode scenes (disc, annulus) share: a clamped disc
   * meshed by a PolarSheet, symmetry planes for the quarter and half domain,
   * the electrode loads on the top and bottom faces, the central point on the
   * axis and the midline y = 0. A subclass plans the rings and says where the
   * electrode is through edge_distance(); it must not touch the loads.
   */
  class CircularScene : public ElectrodeScene
  {
  public:
    const CircularScene *
    circular() const override
    {
      return this;
    }
    CircularScene *
    circular() override
    {
      return this;
    }

    void
    create_coarse_mesh(dealii::Triangulation<3> &tria) const override;
    /**
     * The coarse meridian (R, Z) mesh of the axisymmetric model, with the
     * radial faces of the 3D mesh along y = 0 (PolarSheet::create_meridian).
     */
    void
    create_meridian_mesh(dealii::Triangulation<2> &tria) const;
    double
    n_coarse_cells() const override;
    unsigned int
    coarse_layers() const override
    {
      return layers;
    }
    std::string
    subsection() const override;
    std::vector<DirichletCondition>
    dirichlet_conditions() const override;
    /** Domain = sector: both radial faces are mirror planes (no normal displacement). */
    std::vector<dealii::types::boundary_id>
    mirror_boundaries() const override;
    bool
    is_loaded_boundary(dealii::types::boundary_id id) const override;
    dealii::Tensor<1, 3>
    mounted_body_force(const dealii::Point<3> &X) const override;
    dealii::Tensor<1, 3>
    mounted_surface_traction(const dealii::Point<3>    &X,
                             dealii::types::boundary_id id) const override;
    unsigned int
    mounted_region(const dealii::Point<3> &X) const override;
    dealii::Point<3>
    mounted_central_point() const override;
    bool
    mounted_on_midline(const dealii::Point<3> &X, double &coordinate) const override;
    /**
     * The in-plane mirrors that map the simulated sector onto itself (the
     * diagonal x = y of a quarter disc, x -> -x of a half or full one, y -> -y
     * of a full one) and, without gravity, the mid-plane z -> D0 - z, with
     * all their products.
     */
    std::vector<Symmetry>
    mounted_symmetries() const override;

    /** The polar angle of the simulated domain: pi/2, pi, 2 pi, or pi/k for a sector. */
    double
    sector_angle() const;

    /** k of a sector (2 otherwise): the Fourier modes it admits are m in kZ. */
    unsigned int
    symmetry_order() const
    {
      return domain == "sector" ? sector_order : 2;
    }

    /** The domain for the log: 'quarter', 'half', 'full' or 'sector pi/k'. */
    std::string
    domain_label() const
    {
      return domain == "sector" ? "sector pi/" + std::to_string(sector_order) : domain;
    }

    /**
     * InputError unless a sector's arc at radius @p radius holds at least one
     * coarse element of size @p size (entry @p size_entry).
     */
    void
    check_sector_arc(double radius, double size, const std::string &size_entry) const;

    /** The simulated sector: 'quarter', 'half', 'full' or 'sector'. */
    const std::string &
    simulated_domain() const
    {
      return domain;
    }

  protected:
    /**
     * The entries every circular scene has (disc diameter, domain, clamp
     * size, growth ratio, fringe band elements, layers), bound in the
     * scene's subsection @p entries.
     */
    void
    add_circular_parameters(ParameterTools::Section &entries);

    /** @p section names the scene's subsection in error messages. */
    CircularScene(const ElectrodeLoads &loads, const std::string &section);

    /**
     * Signed distance from @p X to the nearest electrode edge (negative in
     * the active region) and the active region's in-plane outward normal there.
     */
    virtual double
    edge_distance(const dealii::Point<3> &X, dealii::Tensor<1, 3> &normal) const = 0;

    /**
     * Add rings from the last one across a fringe band ending at @p band_end,
     * split at the electrode edge @p edge if it lies inside, with about
     * @p elements across the whole band; records the fewest elements per band.
     */
    void
    add_fringe_band(double edge, double band_end, unsigned int elements);

    /** The polar angle along which a mesh plans its arc cells: a quarter's, or the sector's. */
    double
    sector_arc() const
    {
      return domain == "sector" ? sector_angle() : 0.5 * M_PI;
    }

    /** The radial unit vector at @p X (zero on the axis). */
    static dealii::Tensor<1, 3>
    radial_direction(const dealii::Point<3> &X);

    const std::string           subsection_name;
    double                      outer_radius    = 0;
    std::string                 domain          = "quarter";
    unsigned int                sector_order    = 2; // k of Domain = sector
    double                      clamp_size      = 0;
    double                      growth_ratio    = 1;
    unsigned int                fringe_elements = 2;
    unsigned int                layers          = 1;
    std::unique_ptr<PolarSheet> sheet;
  };
} // namespace buckle
