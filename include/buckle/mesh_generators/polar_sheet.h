// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/mesh_generators/grading.h>

#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <string>
#include <vector>

namespace buckle
{
  /**
   * The coarse mesh shared by the circular scenes (disc, annulus): a thin
   * sheet 0 <= z <= D0 over a quarter, half or full disc, with a square core
   * of n x n cells (n = half the cells along a quarter arc), rings that blend
   * the square into the first circle, then polar rings at prescribed radii.
   * Each ring radius is an element face, so electrode edges and fringe bands
   * can be mesh-aligned. Polar cells carry manifold id 1 (a cylinder about
   * the z axis). Boundary ids: 0 clamp (outer cylinder), 1 plane x = 0,
   * 2 plane y = 0, 3 bottom, 4 top.
   *
   * A 'sector' of angle pi/k (symmetry order k) is the quarter's mesh with
   * its arc cells counted on the sector's arc, every vertex turned to the
   * polar angle theta (pi/k) / (pi/2): the rings stay circles with the
   * quarter's element sizes, the square core becomes a kite of angle pi/k
   * at the apex (its cells narrowed by the same factor). Its radial faces
   * are theta = 0 (id 2) and theta = pi/k (id 1); k = 2 is the quarter.
   */
  class PolarSheet
  {
  public:
    enum BoundaryId : dealii::types::boundary_id
    {
      clamp      = 0,
      symmetry_x = 1,
      symmetry_y = 2,
      bottom     = 3,
      top        = 4,
      axis       = 5 // the meridian mesh's R = 0
    };

    /**
     * @p domain is quarter, half, full or sector (of angle pi /
     * @p symmetry_order); @p arc_cells the cells along a quarter arc, or
     * along the sector's arc (rounded up to even); the core blends into the
     * circle of radius @p first_circle with transition rings of radial size
     * about @p core_size.
     */
    PolarSheet(double             outer_radius,
               const std::string &domain,
               unsigned int       layers,
               unsigned int       arc_cells,
               double             first_circle,
               double             core_size,
               unsigned int       symmetry_order = 2);

    /** The polar angle the mesh spans: pi/2, pi, 2 pi, or pi/k for a sector. */
    double
    angle() const;

    /**
     * The ring radii, from the first circle outwards: the scene adds its
     * rings here (electrode, fringe band, growth to the clamp).
     */
    Grading &
    rings()
    {
      return ring_radii;
    }

    const std::vector<double> &
    radii() const
    {
      return ring_radii.faces();
    }

    /**
     * Add rings to the clamp, growing from @p h_first by @p ratio up to
     * @p h_max, scaled so that the last ring is the clamp. InputError naming
     * @p subsection's 'Radial growth ratio' if that takes more than
     * ParameterTools::max_elements_per_direction rings.
     */
    void
    grow_to_clamp(double h_first, double ratio, double h_max, const std::string &subsection);

    void
    create(dealii::Triangulation<3> &tria) const;

    /**
     * The meridian (R, Z) mesh of the same sheet, for the axisymmetric model:
     * the element faces of create()'s mesh along the ray y = 0 (core,
     * transition rings, polar rings) by the same layers, so that both models
     * have the same radial resolution. Boundary ids: clamp, bottom and top
     * as in create(), axis on R = 0.
     */
    void
    create_meridian(dealii::Triangulation<2> &tria) const;

    std::string
    description() const;

    /** The number of cells create() makes. */
    double
    n_cells() const;

  private:
    double       outer_radius;
    std::string  domain;
    unsigned int symmetry_order;
    unsigned int layers;
    unsigned int n_angular;
    double       core_side;
    unsigned int n_transition;
    Grading      ring_radii;
  };
} // namespace buckle
