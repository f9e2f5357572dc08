// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/prestretch.h>

#include <deal.II/base/function.h>
#include <deal.II/base/parameter_handler.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>
#include <deal.II/base/types.h>
#include <deal.II/grid/tria.h>

#include <array>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

namespace buckle
{
  class CircularScene;
  class ElectrodeLoads;

  /** Displacement components held at zero on one boundary part. */
  struct DirichletCondition
  {
    dealii::types::boundary_id id;
    std::array<bool, 3>        fixed_components;
  };

  /**
   * A mirror symmetry of a scene: the map X -> S X + b (S a reflection, so
   * S = S^T = S^-1) takes the simulated domain, its conditions and its loads
   * onto themselves, and so takes every solution u to another, its image
   *   u'(X) = S u(S X + b),  p'(X) = p(S X + b).
   */
  struct Symmetry
  {
    std::string          name;
    dealii::Tensor<2, 3> reflection;
    dealii::Tensor<1, 3> shift;
  };

  /**
   * What the rest of the program needs to know about a geometry: its coarse
   * hexahedral mesh with boundary ids, which boundary parts are held and which
   * are loaded, the loads at full strength, where the electrodes are (for the
   * region marker), and where the central point and midline lie. A new scene
   * is one file in scenes/ that defines its class (its entries bound in
   * add_parameters(), checked in set_up()) and registers it with a static
   * Scene::Registration (name, documentation, factory); the 'Scene' entry
   * and create_all() come from the registry.
   */
  class Scene
  {
  public:
    virtual ~Scene() = default;

    /** Declare the scene's subsection, each entry bound to its member (ParameterTools::Section). */
    virtual void
    add_parameters(dealii::ParameterHandler &prm) = 0;

    /**
     * After parsing (and after subsection 'Loads' is checked): check the
     * entries against each other (InputError) and plan the coarse mesh.
     */
    virtual void
    set_up()
    {}

    /** The scene as a circular one (disc, annulus), or nullptr if it is not. */
    virtual const CircularScene *
    circular() const
    {
      return nullptr;
    }
    virtual CircularScene *
    circular()
    {
      return nullptr;
    }

    /**
     * Boundaries on which the normal displacement vanishes (mirror planes at
     * any angle, VectorTools::compute_no_normal_flux_constraints), besides
     * the component conditions of dirichlet_conditions().
     */
    virtual std::vector<dealii::types::boundary_id>
    mirror_boundaries() const
    {
      return {};
    }

    /** Several lines for the log: geometry, mesh sizes, boundary conditions. */
    virtual std::string
    description() const = 0;

    /** Build the coarse (level 0) mesh into @p tria, with boundary and manifold ids. */
    virtual void
    create_coarse_mesh(dealii::Triangulation<3> &tria) const = 0;

    /**
     * The number of cells create_coarse_mesh() will make, from the plan alone
     * (nothing is allocated), so that a mesh too large for memory is rejected
     * before it is built.
     */
    virtual double
    n_coarse_cells() const = 0;

    /**
     * Element layers through the sheet's thickness on the coarse mesh (each
     * refinement doubles them), for the automatic choice of the linear
     * solver; 0 if the scene is not a thin sheet.
     */
    virtual unsigned int
    coarse_layers() const
    {
      return 0;
    }

    /** The prm subsection with the scene's geometry and mesh entries. */
    virtual std::string
    subsection() const = 0;

    virtual std::vector<DirichletCondition>
    dirichlet_conditions() const = 0;

    /** True if surface_traction() may be nonzero on boundary part @p id. */
    virtual bool
    is_loaded_boundary(dealii::types::boundary_id id) const = 0;

    /**
     * The scene's loads and measuring points at points of the stress-free
     * reference, the coordinates of the finite element meshes: those of the
     * mounted geometry (the mounted_...() functions a scene defines) mapped
     * back by the prestretch; without one the two are the same.
     */
    /** Body force per unit reference volume at full load. */
    dealii::Tensor<1, 3>
    body_force(const dealii::Point<3> &X) const
    {
      return mounted_body_force(stretch.mounted(X));
    }

    /** Traction per unit reference area at full load at point @p X of boundary part @p id. */
    dealii::Tensor<1, 3>
    surface_traction(const dealii::Point<3> &X, const dealii::types::boundary_id id) const
    {
      return mounted_surface_traction(stretch.mounted(X), id);
    }

    /** Region marker for output: 0 inactive, 1 active, 2 fringe band. */
    unsigned int
    region(const dealii::Point<3> &X) const
    {
      return mounted_region(stretch.mounted(X));
    }

    /** The reference point whose u_z is the "central deflection". */
    dealii::Point<3>
    central_point() const
    {
      return stretch.reference(mounted_central_point());
    }

    /**
     * If the reference point @p X lies on the midline used for profiles,
     * return true and set @p coordinate to its position along the line on
     * the mounted sheet.
     */
    bool
    on_midline(const dealii::Point<3> &X, double &coordinate) const
    {
      return mounted_on_midline(stretch.mounted(X), coordinate);
    }

    /**
     * If the scene has ripples to count along a path on the mid-surface,
     * return true, set @p points to @p samples + 1 equally spaced reference
     * points of it, both ends included, and @p length to its length on the
     * mounted sheet (mounted_ripple_path()).
     */
    bool
    ripple_path(unsigned int samples, std::vector<dealii::Point<3>> &points, double &length) const;

    /**
     * The mirror symmetries whose images of a solution are equivalent
     * solutions, not new shapes (e.g. the mid-plane reflection when there is
     * no gravity), as maps of reference points.
     */
    std::vector<Symmetry>
    symmetries() const;

    /**
     * Build the coarse mesh of the stress-free reference into @p tria: the
     * mounted one (create_coarse_mesh()) scaled back in-plane by the
     * prestretch.
     */
    void
    create_reference_mesh(dealii::Triangulation<3> &tria) const;

    /** The prestretch the scene is mounted with (none unless set_prestretch() was called). */
    const Prestretch &
    prestretch() const
    {
      return stretch;
    }

    /**
     * Mount the sheet with the in-plane stretches of @p parameters about
     * prestretch_fixed_point(); before set_up().
     */
    void
    set_prestretch(const Prestretch::Parameters &parameters);

    /**
     * Throw InputError if the mesh after @p global_refinements refinements
     * cannot represent the loads (e.g. a fringe band narrower than two
     * elements).
     */
    virtual void
    check_resolution(unsigned int global_refinements) const = 0;

    /** Exact (u_x, u_y, u_z, p), if the scene has one; nullptr otherwise. */
    virtual const dealii::Function<3> *
    exact_solution() const
    {
      return nullptr;
    }

    /** All products of distinct generators (mirrors that commute). */
    static std::vector<Symmetry>
    all_products(const std::vector<Symmetry> &generators);

    /** The mirror X -> S X + b with S = diag(@p diagonal). */
    static Symmetry
    axis_mirror(const std::string           &name,
                const std::array<double, 3> &diagonal,
                const dealii::Tensor<1, 3>  &shift);

    /**
     * The electrode loads the scene applies, or nullptr if it has none (the
     * box takes its loads from expressions).
     */
    virtual const ElectrodeLoads *
    electrode_loads() const
    {
      return nullptr;
    }

    /**
     * Apply @p loads from now on (a load parameter being followed). Only
     * their strengths (tau_n, tau_t, kappa, rho_g) may differ from the loads
     * the scene was built with, not the fringe band the mesh resolves.
     */
    virtual void
    set_electrode_loads(const ElectrodeLoads &loads);

    /**
     * Made once per scene file, at static initialisation: enters the scene
     * in the registry that create_all() and the 'Scene'
     * entry use.
     */
    struct Registration
    {
      /**
       * Makes the scene, its entries not yet bound; @p loads are those of
       * subsection 'Loads', parsed by the time set_up() is called.
       */
      using Create = std::function<std::unique_ptr<Scene>(const ElectrodeLoads &loads)>;
      /** @p documentation: a few words for the 'Scene' entry ("annular electrode, ..."). */
      Registration(const std::string &name, const std::string &documentation, const Create &create);
    };

    /** The registered names, as a Patterns::Selection list ("annulus|box|..."). */
    static std::string
    names();

    /** The documentation of the 'Scene' entry: each name with its words. */
    static std::string
    documentation();

    /**
     * One object of every registered scene, by name, each with its
     * subsection's entries bound to @p prm (add_parameters()); the one the
     * 'Scene' entry names is set up after parsing.
     */
    static std::map<std::string, std::unique_ptr<Scene>>
    create_all(const ElectrodeLoads &loads, dealii::ParameterHandler &prm);

  protected:
    /**
     * The point that stays put under the prestretch (u_p = (F_p - I)(X - X_0)):
     * by default the origin on the mid-surface (the axis, or the corner of
     * the symmetry planes).
     */
    virtual dealii::Point<3>
    prestretch_fixed_point() const;

    /** Body force per unit reference volume at full load at the mounted point @p Y. */
    virtual dealii::Tensor<1, 3>
    mounted_body_force(const dealii::Point<3> &Y) const = 0;

    /** Traction per unit reference area at full load at the mounted point @p Y of part @p id. */
    virtual dealii::Tensor<1, 3>
    mounted_surface_traction(const dealii::Point<3> &Y, dealii::types::boundary_id id) const = 0;

    /** Region marker at the mounted point @p Y: 0 inactive, 1 active, 2 fringe band. */
    virtual unsigned int
    mounted_region(const dealii::Point<3> &Y) const = 0;

    /** The mounted point whose u_z is the "central deflection". */
    virtual dealii::Point<3>
    mounted_central_point() const = 0;

    /**
     * If the mounted point @p Y lies on the midline used for profiles, return
     * true and set @p coordinate to its position along the line.
     */
    virtual bool
    mounted_on_midline(const dealii::Point<3> &Y, double &coordinate) const = 0;

    /**
     * If the scene has ripples to count along a path on the mid-surface (the
     * annulus: the circle r0 + l0/2 over the simulated sector; the strip: the
     * line x = 0 along the electrode), return true, set @p points to
     * @p samples + 1 equally spaced mounted points of it, both ends included,
     * and @p length to its length.
     */
    virtual bool
    mounted_ripple_path(const unsigned int             samples,
                        std::vector<dealii::Point<3>> &points,
                        double                        &length) const
    {
      (void)samples;
      (void)points;
      (void)length;
      return false;
    }

    /** The mirror symmetries (see symmetries()) as maps of mounted points. */
    virtual std::vector<Symmetry>
    mounted_symmetries() const
    {
      return {};
    }

  private:
    Prestretch stretch;
  };
} // namespace buckle
