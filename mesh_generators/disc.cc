#include <buckle/mesh_generators/disc.h>
#include <buckle/parameters.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>
#include <deal.II/grid/tria.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Disc";
  }

  void
  DiscScene::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection(section);
    prm.declare_entry("Diameter",
                      "666.6666666666667",
                      Patterns::Double(0.0),
                      "Diameter of the clamped disc, in units of the thickness D0.");
    prm.declare_entry("Electrode diameter",
                      "266.6666666666667",
                      Patterns::Double(0.0),
                      "Diameter l0 of the circular electrode (active region).");
    prm.declare_entry("Domain",
                      "quarter",
                      Patterns::Selection("quarter|half|full"),
                      "Part of the disc simulated: 'quarter' (symmetry planes x = 0 and "
                      "y = 0), 'half' (y >= 0, symmetry plane y = 0) or 'full'.");
    prm.declare_entry("Element size in active region",
                      "10",
                      Patterns::Double(0.0),
                      "In-plane size h_a of the coarse (level 0) elements over the "
                      "electrode and the fringe band; each global refinement halves it.");
    prm.declare_entry("Element size at clamp",
                      "40",
                      Patterns::Double(0.0),
                      "Largest radial size h_c of coarse elements towards the clamp.");
    prm.declare_entry("Radial growth ratio",
                      "1.25",
                      Patterns::Double(1.0),
                      "Ratio of neighbouring radial element sizes outside the electrode.");
    prm.declare_entry("Elements across fringe band",
                      "2",
                      Patterns::Integer(1),
                      "Coarse elements across the fringe band (its edges are element "
                      "faces); the band must hold at least two at the final resolution.");
    prm.declare_entry("Layers through thickness",
                      "1",
                      Patterns::Integer(1, 16),
                      "Coarse element layers through the thickness.");
    prm.leave_subsection();
  }

  DiscScene::DiscScene(ParameterHandler &prm, const ElectrodeLoads &loads)
    : loads(loads)
  {
    prm.enter_subsection(section);
    outer_radius     = 0.5 * prm.get_double("Diameter");
    electrode_radius = 0.5 * prm.get_double("Electrode diameter");
    domain           = prm.get("Domain");
    active_size      = prm.get_double("Element size in active region");
    clamp_size       = prm.get_double("Element size at clamp");
    growth_ratio     = prm.get_double("Radial growth ratio");
    fringe_elements  = prm.get_integer("Elements across fringe band");
    layers           = prm.get_integer("Layers through thickness");
    prm.leave_subsection();

    ParameterTools::require(outer_radius > 0, section, "Diameter", "must be positive");
    ParameterTools::require(electrode_radius > 0, section, "Electrode diameter",
                            "must be positive");
    ParameterTools::require(electrode_radius < outer_radius, section,
                            "Electrode diameter",
                            "the electrode is larger than the disc");
    ParameterTools::require(active_size > 0, section, "Element size in active region",
                            "must be positive");
    ParameterTools::require(clamp_size >= active_size, section, "Element size at clamp",
                            "must be at least the element size in the active region");

    const double inward  = loads.band_inward_extent();
    const double outward = loads.fringe_width - inward;
    if (loads.fringe_width > 0)
      {
        ParameterTools::require(inward < electrode_radius, "Loads", "Fringe width",
                                "the fringe band is wider than the electrode");
        ParameterTools::require(electrode_radius + outward < outer_radius, "Loads",
                                "Fringe width", "the fringe band reaches the clamp");
      }
    plan_rings();
  }

  void
  DiscScene::plan_rings()
  {
    const double s0      = loads.fringe_width;
    const double band_lo = electrode_radius - loads.band_inward_extent();
    const double band_hi = band_lo + s0;

    // Cells along the quarter arc, even so the square core splits in two.
    n_angular = 2 * static_cast<unsigned int>(
                      std::ceil(0.5 * 0.5 * M_PI * electrode_radius / active_size));
    n_angular = std::max(n_angular, 2u);

    // The first circle sits at the inner edge of the band, or a little inside
    // the electrode when there is no band.
    const double first_circle =
      (s0 > 0) ? band_lo : std::max(electrode_radius - active_size, 0.5 * electrode_radius);
    core_side    = 0.6 * first_circle;
    n_transition = std::max(1u,
                            static_cast<unsigned int>(
                              std::round((first_circle - core_side) / active_size)));

    radii.clear();
    radii.push_back(first_circle);
    auto add_segment = [&](const double to, const unsigned int n) {
      const double from = radii.back();
      for (unsigned int k = 1; k <= n; ++k)
        radii.push_back(from + (to - from) * k / n);
    };

    band_elements = 0;
    if (s0 > 0)
      {
        // Split the band at the electrode edge if it lies inside the band.
        std::vector<double> stops;
        if (electrode_radius > band_lo + 1e-12 && electrode_radius < band_hi - 1e-12)
          stops = {electrode_radius, band_hi};
        else
          stops = {band_hi};
        for (const double stop : stops)
          {
            const unsigned int n = std::max(
              1u,
              static_cast<unsigned int>(
                std::round(fringe_elements * (stop - radii.back()) / s0)));
            add_segment(stop, n);
            band_elements += n;
          }
      }
    else
      add_segment(electrode_radius,
                  std::max(1u,
                           static_cast<unsigned int>(
                             std::round((electrode_radius - first_circle) / active_size))));

    // Geometric growth from the last band size towards the clamp, scaled so
    // the last ring lands on the clamp.
    const double start = radii.back();
    double       h     = std::min(active_size, radii.back() - radii[radii.size() - 2]);
    std::vector<double> sizes;
    double              r = start;
    while (r < outer_radius - 1e-9 * outer_radius)
      {
        h = std::min(h * growth_ratio, clamp_size);
        sizes.push_back(h);
        r += h;
      }
    if (sizes.size() > 1 && r - outer_radius > 0.5 * sizes.back())
      {
        r -= sizes.back();
        sizes.pop_back();
      }
    const double scale = (outer_radius - start) / (r - start);
    double       acc   = start;
    for (const double s : sizes)
      {
        acc += s * scale;
        radii.push_back(acc);
      }
    radii.back() = outer_radius;
  }

  std::string
  DiscScene::description() const
  {
    std::ostringstream s;
    s << "disc (" << domain << "): diameter " << 2 * outer_radius << ", electrode diameter "
      << 2 * electrode_radius << ", thickness 1\n"
      << "  coarse mesh: " << n_angular << " cells per quarter arc, "
      << n_angular / 2 << "^2 core cells, " << n_transition << " transition rings, "
      << radii.size() - 1 << " polar rings, " << band_elements
      << " across the fringe band, " << layers << " layer(s) through the thickness";
    return s.str();
  }

  void
  DiscScene::create_coarse_mesh(Triangulation<3> &tria) const
  {
    const unsigned int n = n_angular / 2;
    std::vector<Point<2>>    vertices;
    std::vector<CellData<2>> cells;

    // Square core [0, a]^2 with n x n cells.
    const double a = core_side;
    for (unsigned int j = 0; j <= n; ++j)
      for (unsigned int i = 0; i <= n; ++i)
        vertices.emplace_back(i * a / n, j * a / n);
    auto core_vertex = [n](unsigned int i, unsigned int j) { return i + (n + 1) * j; };
    for (unsigned int j = 0; j < n; ++j)
      for (unsigned int i = 0; i < n; ++i)
        {
          CellData<2> c;
          c.vertices = {core_vertex(i, j),
                        core_vertex(i + 1, j),
                        core_vertex(i, j + 1),
                        core_vertex(i + 1, j + 1)};
          cells.push_back(c);
        }

    // Ring 0 is the core's outer boundary, ordered by angle.
    std::vector<unsigned int> previous(n_angular + 1);
    std::vector<Point<2>>     square_point(n_angular + 1);
    for (unsigned int m = 0; m <= n_angular; ++m)
      {
        previous[m]     = (m <= n) ? core_vertex(n, m) : core_vertex(2 * n - m, n);
        square_point[m] = vertices[previous[m]];
      }

    auto add_ring = [&](auto &&position) {
      std::vector<unsigned int> ring(n_angular + 1);
      for (unsigned int m = 0; m <= n_angular; ++m)
        {
          ring[m] = vertices.size();
          vertices.push_back(position(m));
        }
      for (unsigned int m = 0; m < n_angular; ++m)
        {
          CellData<2> c;
          c.vertices = {previous[m], ring[m], previous[m + 1], ring[m + 1]};
          cells.push_back(c);
        }
      previous = ring;
    };
    auto circle_point = [&](const double r, const unsigned int m) {
      const double theta = 0.5 * M_PI * m / n_angular;
      return Point<2>(r * std::cos(theta), r * std::sin(theta));
    };

    for (unsigned int k = 1; k <= n_transition; ++k)
      {
        const double t = double(k) / n_transition;
        add_ring([&](unsigned int m) {
          return Point<2>((1 - t) * square_point[m] + t * circle_point(radii[0], m));
        });
      }
    for (unsigned int k = 1; k < radii.size(); ++k)
      add_ring([&](unsigned int m) { return circle_point(radii[k], m); });

    // Mirror copies for the half and full disc. A reflection reverses the
    // orientation, which swapping the cell's two vertex rows restores.
    auto reflect = [&](const unsigned int axis) {
      const unsigned int offset = vertices.size();
      const unsigned int nc     = cells.size();
      const unsigned int nv     = vertices.size();
      for (unsigned int v = 0; v < nv; ++v)
        {
          Point<2> p = vertices[v];
          p[axis]    = -p[axis];
          vertices.push_back(p);
        }
      for (unsigned int c = 0; c < nc; ++c)
        {
          const auto &v = cells[c].vertices;
          CellData<2> m;
          m.vertices = {v[2] + offset, v[3] + offset, v[0] + offset, v[1] + offset};
          cells.push_back(m);
        }
    };
    if (domain != "quarter")
      reflect(0);
    if (domain == "full")
      reflect(1);

    SubCellData              no_subcells;
    std::vector<unsigned int> considered;
    GridTools::delete_duplicated_vertices(vertices, cells, no_subcells, considered, 1e-9 * outer_radius);
    GridTools::consistently_order_cells(cells);
    Triangulation<2> plane;
    plane.create_triangulation(vertices, cells, no_subcells);

    Triangulation<3> sheet;
    GridGenerator::extrude_triangulation(plane, layers + 1, ElectrodeLoads::thickness, sheet);

    const double tol = 1e-8 * outer_radius;
    for (const auto &cell : sheet.active_cell_iterators())
      {
        // Polar cells follow the cylinder about the z axis when refined.
        bool polar = true;
        for (const unsigned int v : cell->vertex_indices())
          {
            const Point<3> &p = cell->vertex(v);
            if (std::hypot(p[0], p[1]) < radii[0] - tol)
              polar = false;
          }
        if (polar)
          cell->set_all_manifold_ids(1);

        for (const unsigned int f : cell->face_indices())
          if (cell->face(f)->at_boundary())
            {
              const Point<3> c = cell->face(f)->center();
              types::boundary_id id;
              if (std::abs(c[2]) < tol)
                id = bottom;
              else if (std::abs(c[2] - ElectrodeLoads::thickness) < tol)
                id = top;
              else if (std::abs(c[0]) < tol && domain != "full")
                id = symmetry_x;
              else if (std::abs(c[1]) < tol && domain != "full")
                id = symmetry_y;
              else
                id = clamp;
              cell->face(f)->set_boundary_id(id);
            }
      }

    tria.copy_triangulation(sheet);
    tria.set_manifold(1, CylindricalManifold<3>(2));
  }

  std::vector<DirichletCondition>
  DiscScene::dirichlet_conditions() const
  {
    std::vector<DirichletCondition> d = {{clamp, {{true, true, true}}}};
    if (domain == "quarter")
      d.push_back({symmetry_x, {{true, false, false}}});
    if (domain != "full")
      d.push_back({symmetry_y, {{false, true, false}}});
    return d;
  }

  bool
  DiscScene::is_loaded_boundary(const types::boundary_id id) const
  {
    return id == top || id == bottom;
  }

  Tensor<1, 3>
  DiscScene::body_force(const Point<3> &) const
  {
    return loads.body_force();
  }

  Tensor<1, 3>
  DiscScene::surface_traction(const Point<3> &X, const types::boundary_id id) const
  {
    const double r = std::hypot(X[0], X[1]);
    Tensor<1, 3> e_r;
    if (r > 0)
      {
        e_r[0] = X[0] / r;
        e_r[1] = X[1] / r;
      }
    return loads.surface_traction(r - electrode_radius, e_r, id == top);
  }

  unsigned int
  DiscScene::region(const Point<3> &X) const
  {
    const double d = std::hypot(X[0], X[1]) - electrode_radius;
    if (loads.fringe_width > 0 && loads.in_fringe_band(d))
      return 2;
    return d < 0 ? 1 : 0;
  }

  Point<3>
  DiscScene::central_point() const
  {
    return Point<3>(0, 0, 0.5 * ElectrodeLoads::thickness);
  }

  bool
  DiscScene::on_midline(const Point<3> &X, double &coordinate) const
  {
    const double tol = 1e-8 * outer_radius;
    if (std::abs(X[1]) > tol || std::abs(X[2] - 0.5 * ElectrodeLoads::thickness) > 1e-8)
      return false;
    coordinate = X[0];
    return true;
  }

  void
  DiscScene::check_resolution(const unsigned int global_refinements) const
  {
    if (loads.tau_t == 0)
      return;
    const unsigned int across = band_elements << global_refinements;
    ParameterTools::require(across >= 2,
                            "Loads",
                            "Fringe width",
                            "the fringe band holds " + std::to_string(across) +
                              " element(s) at the final resolution; it needs at least "
                              "two (raise 'Disc/Elements across fringe band' or the "
                              "global refinements)");
  }
} // namespace buckle
