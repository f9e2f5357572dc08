// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/mesh_generators/grading.h>
#include <buckle/scenes/electrode_scene.h>

#include <deal.II/grid/grid_generator.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>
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
  class StripScene : public ElectrodeScene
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

    explicit StripScene(const ElectrodeLoads &loads);

    void
    add_parameters(dealii::ParameterHandler &prm) override;

    /** Check the entries against each other and the loads, and plan the coarse mesh. */
    void
    set_up() override;

    std::string
    description() const override;
    void
    create_coarse_mesh(dealii::Triangulation<3> &tria) const override;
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
    bool
    is_loaded_boundary(dealii::types::boundary_id id) const override;
    dealii::Tensor<1, 3>
    mounted_body_force(const dealii::Point<3> &X) const override;
    dealii::Tensor<1, 3>
    mounted_surface_traction(const dealii::Point<3>    &X,
                             dealii::types::boundary_id id) const override;
    unsigned int
    mounted_region(const dealii::Point<3> &X) const override;

    /** The mid-surface point x = 0, y = H0/2. */
    dealii::Point<3>
    mounted_central_point() const override;

    /** The line y = H0/2 of the mid-surface, across the strip's width (x). */
    bool
    mounted_on_midline(const dealii::Point<3> &X, double &coordinate) const override;
    /** y -> H0 - y and, without gravity, the mid-plane, with their product. */
    std::vector<Symmetry>
    mounted_symmetries() const override;

    /** Ripples are counted along the electrode: x = 0 on the mid-surface, 0 <= y <= H0. */
    bool
    mounted_ripple_path(unsigned int                   samples,
                        std::vector<dealii::Point<3>> &points,
                        double                        &length) const override;

  private:
    /** Signed distance of @p X to the electrode edge x = l0/2 (negative on it). */
    double
    edge_distance(const dealii::Point<3> &X) const;

    double              half_width;           // L0/2
    double              height;               // H0
    double              electrode_half_width; // l0/2
    double              size_along;           // h_y, along the electrode
    double              size_across;          // h_x, across the active region
    double              clamp_size;
    double              growth_ratio;
    unsigned int        fringe_elements;
    unsigned int        layers;
    unsigned int        y_cells = 0;
    std::vector<double> x_coordinates; // element faces in x, 0 ... L0/2
  };
} // namespace buckle

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Strip";
  }

  StripScene::StripScene(const ElectrodeLoads &loads)
    : ElectrodeScene(loads)
  {}

  void
  StripScene::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section entries(prm, section);
    entries.add("Half width",
                half_width,
                "92.5",
                Patterns::Double(0.0),
                "L0/2, the simulated half of the strip's width (x, from the symmetry "
                "plane x = 0 to the clamped frame), in units of the thickness D0.");
    entries.add("Height",
                height,
                "250",
                Patterns::Double(0.0),
                "H0, the strip's length along y (the electrode's length); the ends "
                "y = 0 and y = H0 hold u_y = 0.");
    entries.add("Electrode half width",
                electrode_half_width,
                "46.25",
                Patterns::Double(0.0),
                "l0/2, the simulated half of the electrode's width: the electrode "
                "covers 0 <= x <= l0/2 over the whole height.");
    entries.add("Element size along electrode",
                size_along,
                "10",
                Patterns::Double(0.0),
                "Coarse element size h_y along y (uniform over the whole height, "
                "rounded to an even number of cells); set it from the expected ripple "
                "wavelength (at least 6-8 elements per wavelength after refinement).");
    entries.add("Element size across active region",
                size_across,
                "8",
                Patterns::Double(0.0),
                "Coarse element size h_x across the electrode (x), up to the fringe "
                "band.");
    entries.add("Element size at clamp",
                clamp_size,
                "20",
                Patterns::Double(0.0),
                "Largest x size of coarse elements towards the clamp.");
    entries.add("Growth ratio",
                growth_ratio,
                "1.25",
                Patterns::Double(1.0),
                "Ratio of neighbouring x element sizes between the fringe band and "
                "the clamp.");
    entries.add("Elements across fringe band",
                fringe_elements,
                "2",
                Patterns::Integer(1),
                "Coarse elements across the fringe band (its edges and the electrode "
                "edge are element faces); the band must hold at least two at the "
                "final resolution.");
    entries.add("Layers through thickness",
                layers,
                "1",
                Patterns::Integer(1, 16),
                "Coarse element layers through the thickness.");
  }

  void
  StripScene::set_up()
  {
    ElectrodeScene::set_up();

    ParameterTools::require(half_width > 0, section, "Half width", "must be positive");
    ParameterTools::require(height > 0, section, "Height", "must be positive");
    ParameterTools::require(electrode_half_width > 0,
                            section,
                            "Electrode half width",
                            "must be positive");
    ParameterTools::require(electrode_half_width < half_width,
                            section,
                            "Electrode half width",
                            "the electrode is wider than the strip");
    ParameterTools::require(size_along > 0,
                            section,
                            "Element size along electrode",
                            "must be positive");
    ParameterTools::require(size_across > 0,
                            section,
                            "Element size across active region",
                            "must be positive");
    ParameterTools::require(clamp_size >= size_across,
                            section,
                            "Element size at clamp",
                            "must be at least the element size across the active region");

    ParameterTools::element_count(fringe_elements, section, "Elements across fringe band");

    const double s0      = loads.fringe_width;
    const double band_lo = electrode_half_width - loads.band_inward_extent();
    const double band_hi = band_lo + s0;
    if (s0 > 0)
      {
        ParameterTools::require(band_lo > 0,
                                "Loads",
                                "Fringe width",
                                "the fringe band is wider than the electrode");
        ParameterTools::require(band_hi < half_width,
                                "Loads",
                                "Fringe width",
                                "the fringe band reaches the clamp");
      }

    // y: uniform, an even number of cells so that y = H0/2 is a face.
    y_cells = 2 * ParameterTools::element_count(std::ceil(0.5 * height / size_along - 1e-9),
                                                section,
                                                "Element size along electrode");

    // x: the electrode up to the band, the band split at the edge, then
    // geometric growth to the clamp.
    Grading x(0.0);
    if (s0 > 0)
      {
        x.add_uniform(band_lo,
                      ParameterTools::element_count(std::ceil(band_lo / size_across - 1e-9),
                                                    section,
                                                    "Element size across active region"));
        band_elements = x.add_band(electrode_half_width, band_hi, s0, fringe_elements);
      }
    else
      x.add_uniform(electrode_half_width,
                    ParameterTools::element_count(std::ceil(electrode_half_width / size_across -
                                                            1e-9),
                                                  section,
                                                  "Element size across active region"));
    x.grow_to(half_width,
              std::min(size_across, x.last_size()),
              growth_ratio,
              clamp_size,
              section,
              "Growth ratio",
              "the cells between the fringe band and the clamp");
    x_coordinates = x.faces();
  }

  std::string
  StripScene::description() const
  {
    double h_min = half_width, h_max = 0;
    for (unsigned int i = 1; i < x_coordinates.size(); ++i)
      {
        h_min = std::min(h_min, x_coordinates[i] - x_coordinates[i - 1]);
        h_max = std::max(h_max, x_coordinates[i] - x_coordinates[i - 1]);
      }
    std::ostringstream s;
    s << "strip: half width L0/2 = " << half_width << ", height H0 = " << height
      << ", electrode 0 <= x <= " << electrode_half_width << " (l0/2), thickness 1\n"
      << "  coarse mesh: " << x_coordinates.size() - 1 << " x " << y_cells << " x " << layers
      << " cells (x sizes " << h_min << " to " << h_max << ", y size " << height / y_cells << ")";
    if (loads.fringe_width > 0)
      s << ", " << band_elements << " across the fringe band";
    return s.str();
  }

  double
  StripScene::n_coarse_cells() const
  {
    return double(x_coordinates.size() - 1) * y_cells * layers;
  }

  std::string
  StripScene::subsection() const
  {
    return section;
  }

  void
  StripScene::create_coarse_mesh(Triangulation<3> &tria) const
  {
    std::vector<std::vector<double>> steps(3);
    for (unsigned int i = 1; i < x_coordinates.size(); ++i)
      steps[0].push_back(x_coordinates[i] - x_coordinates[i - 1]);
    steps[1].assign(y_cells, height / y_cells);
    steps[2].assign(layers, ElectrodeLoads::thickness / layers);
    GridGenerator::subdivided_hyper_rectangle(
      tria, steps, Point<3>(), Point<3>(half_width, height, ElectrodeLoads::thickness), false);

    // Each boundary face lies in one of the six planes; its centre says which.
    const double tol = 1e-8 * std::max(half_width, height);
    for (const auto &cell : tria.active_cell_iterators())
      for (const unsigned int f : cell->face_indices())
        if (cell->face(f)->at_boundary())
          {
            const Point<3>     c = cell->face(f)->center();
            types::boundary_id id;
            if (std::abs(c[2]) < 1e-8)
              id = bottom;
            else if (std::abs(c[2] - ElectrodeLoads::thickness) < 1e-8)
              id = top;
            else if (std::abs(c[0]) < tol)
              id = symmetry_x;
            else if (std::abs(c[0] - half_width) < tol)
              id = clamp;
            else
              id = ends_y;
            cell->face(f)->set_boundary_id(id);
          }
  }

  std::vector<DirichletCondition>
  StripScene::dirichlet_conditions() const
  {
    return {{clamp, {{true, true, true}}},
            {symmetry_x, {{true, false, false}}},
            {ends_y, {{false, true, false}}}};
  }

  bool
  StripScene::is_loaded_boundary(const types::boundary_id id) const
  {
    return id == top || id == bottom;
  }

  Tensor<1, 3>
  StripScene::mounted_body_force(const Point<3> &) const
  {
    return loads.body_force();
  }

  double
  StripScene::edge_distance(const Point<3> &X) const
  {
    return X[0] - electrode_half_width;
  }

  Tensor<1, 3>
  StripScene::mounted_surface_traction(const Point<3> &X, const types::boundary_id id) const
  {
    Tensor<1, 3> towards_clamp;
    towards_clamp[0] = 1;
    return loads.surface_traction(edge_distance(X), towards_clamp, id == top);
  }

  unsigned int
  StripScene::mounted_region(const Point<3> &X) const
  {
    const double d = edge_distance(X);
    if (loads.fringe_width > 0 && loads.in_fringe_band(d))
      return 2;
    return d < 0 ? 1 : 0;
  }

  Point<3>
  StripScene::mounted_central_point() const
  {
    return Point<3>(0, 0.5 * height, 0.5 * ElectrodeLoads::thickness);
  }

  bool
  StripScene::mounted_on_midline(const Point<3> &X, double &coordinate) const
  {
    if (std::abs(X[1] - 0.5 * height) > 1e-8 * height ||
        std::abs(X[2] - 0.5 * ElectrodeLoads::thickness) > 1e-8)
      return false;
    coordinate = X[0];
    return true;
  }

  bool
  StripScene::mounted_ripple_path(const unsigned int     samples,
                                  std::vector<Point<3>> &points,
                                  double                &length) const
  {
    points.resize(samples + 1);
    for (unsigned int k = 0; k <= samples; ++k)
      points[k] = Point<3>(0, height * k / samples, 0.5 * ElectrodeLoads::thickness);
    length = height;
    return true;
  }
  std::vector<Symmetry>
  StripScene::mounted_symmetries() const
  {
    std::vector<Symmetry> generators = {
      axis_mirror("y -> H0 - y", {{1, -1, 1}}, Tensor<1, 3>({0, height, 0}))};
    if (loads.rho_g == 0)
      generators.push_back(
        axis_mirror("mid-plane", {{1, 1, -1}}, Tensor<1, 3>({0, 0, ElectrodeLoads::thickness})));
    return all_products(generators);
  }
} // namespace buckle

namespace buckle
{
  namespace
  {
    const Scene::Registration
      registration("strip",
                   "long rectangular electrode in a clamped frame, subsection 'Strip'",
                   [](const ElectrodeLoads &loads) { return std::make_unique<StripScene>(loads); });
  } // namespace
} // namespace buckle
