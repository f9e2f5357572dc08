// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/electrode_loads.h>
#include <buckle/core/parameter_tools.h>
#include <buckle/mesh_generators/polar_sheet.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>
#include <deal.II/grid/manifold_lib.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  PolarSheet::PolarSheet(const double       outer_radius,
                         const std::string &domain,
                         const unsigned int layers,
                         const unsigned int arc_cells,
                         const double       first_circle,
                         const double       core_size,
                         const unsigned int symmetry_order)
    : outer_radius(outer_radius)
    , domain(domain)
    , symmetry_order(domain == "sector" ? symmetry_order : 2)
    , layers(layers)
    , n_angular(std::max(2u, 2 * ((arc_cells + 1) / 2)))
    , core_side(0.6 * first_circle)
    , n_transition(
        std::max(1u, static_cast<unsigned int>(std::round((first_circle - core_side) / core_size))))
    , ring_radii(first_circle)
  {}

  void
  PolarSheet::grow_to_clamp(const double       h_first,
                            const double       ratio,
                            const double       h_max,
                            const std::string &subsection)
  {
    ring_radii.grow_to(outer_radius,
                       h_first,
                       ratio,
                       h_max,
                       subsection,
                       "Radial growth ratio",
                       "the rings between the electrode and the clamp");
  }

  double
  PolarSheet::angle() const
  {
    return domain == "half" ? M_PI : domain == "full" ? 2 * M_PI : M_PI / symmetry_order;
  }

  std::string
  PolarSheet::description() const
  {
    std::ostringstream s;
    s << n_angular << " cells per " << (domain == "sector" ? "sector" : "quarter") << " arc, "
      << n_angular / 2 << "^2 core cells" << (domain == "sector" ? " (a kite at the apex)" : "")
      << ", " << n_transition << " transition rings, " << ring_radii.faces().size() - 1
      << " polar rings, " << layers << " layer(s) through the thickness";
    return s.str();
  }

  double
  PolarSheet::n_cells() const
  {
    const double n      = n_angular / 2;
    const double copies = domain == "half" ? 2 : domain == "full" ? 4 : 1;
    const double rings  = n_transition + ring_radii.faces().size() - 1;
    return copies * layers * (n * n + rings * n_angular);
  }

  namespace
  {
    /** The vertex (@p i, @p j) of the square core's (n + 1) x (n + 1) grid. */
    unsigned int
    core_vertex(const unsigned int n, const unsigned int i, const unsigned int j)
    {
      return i + (n + 1) * j;
    }

    /** The square core [0, a]^2 with n x n cells. */
    void
    add_core(const unsigned int        n,
             const double              a,
             std::vector<Point<2>>    &vertices,
             std::vector<CellData<2>> &cells)
    {
      for (unsigned int j = 0; j <= n; ++j)
        for (unsigned int i = 0; i <= n; ++i)
          vertices.emplace_back(i * a / n, j * a / n);
      for (unsigned int j = 0; j < n; ++j)
        for (unsigned int i = 0; i < n; ++i)
          {
            CellData<2> c;
            c.vertices = {core_vertex(n, i, j),
                          core_vertex(n, i + 1, j),
                          core_vertex(n, i, j + 1),
                          core_vertex(n, i + 1, j + 1)};
            cells.push_back(c);
          }
    }

    /** Add the mirror image in coordinate @p axis of the vertices and cells so far. */
    void
    reflect(const unsigned int        axis,
            std::vector<Point<2>>    &vertices,
            std::vector<CellData<2>> &cells)
    {
      // A reflection reverses the orientation, which swapping the cell's two
      // vertex rows restores.
      const unsigned int nv = vertices.size();
      const unsigned int nc = cells.size();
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
          m.vertices = {v[2] + nv, v[3] + nv, v[0] + nv, v[1] + nv};
          cells.push_back(m);
        }
    }

    /** Every vertex of a quarter disc turned to the polar angle theta @p angle / (pi/2). */
    void
    turn_to_sector(const double angle, std::vector<Point<2>> &vertices)
    {
      for (auto &v : vertices)
        {
          const double r     = v.norm();
          const double theta = std::atan2(v[1], v[0]) * angle / (0.5 * M_PI);
          v                  = Point<2>(r * std::cos(theta), r * std::sin(theta));
        }
    }

    /** The polar cells' manifold (outside @p first_circle) and the boundary ids of the sheet. */
    void
    label_sheet(const double       first_circle,
                const double       tol,
                const std::string &domain,
                const double       angle,
                Triangulation<3>  &sheet)
    {
      for (const auto &cell : sheet.active_cell_iterators())
        {
          bool polar = true;
          for (const unsigned int v : cell->vertex_indices())
            if (std::hypot(cell->vertex(v)[0], cell->vertex(v)[1]) < first_circle - tol)
              polar = false;
          if (polar)
            cell->set_all_manifold_ids(1);

          for (const unsigned int f : cell->face_indices())
            if (cell->face(f)->at_boundary())
              {
                const Point<3>     c = cell->face(f)->center();
                types::boundary_id id;
                if (std::abs(c[2]) < tol)
                  id = PolarSheet::bottom;
                else if (std::abs(c[2] - ElectrodeLoads::thickness) < tol)
                  id = PolarSheet::top;
                else if (std::abs(-std::sin(angle) * c[0] + std::cos(angle) * c[1]) < tol &&
                         domain != "full")
                  id = PolarSheet::symmetry_x; // x = 0, or the sector's face theta = angle
                else if (std::abs(c[1]) < tol && domain != "full")
                  id = PolarSheet::symmetry_y;
                else
                  id = PolarSheet::clamp;
                cell->face(f)->set_boundary_id(id);
              }
        }
    }
  } // namespace

  void
  PolarSheet::create(Triangulation<3> &tria) const
  {
    const unsigned int       n = n_angular / 2;
    std::vector<Point<2>>    vertices;
    std::vector<CellData<2>> cells;

    add_core(n, core_side, vertices, cells);

    // Ring 0 is the core's outer boundary, ordered by angle.
    std::vector<unsigned int> previous(n_angular + 1);
    std::vector<Point<2>>     square_point(n_angular + 1);
    for (unsigned int m = 0; m <= n_angular; ++m)
      {
        previous[m]     = (m <= n) ? core_vertex(n, n, m) : core_vertex(n, 2 * n - m, n);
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
          return Point<2>((1 - t) * square_point[m] + t * circle_point(ring_radii.faces()[0], m));
        });
      }
    for (unsigned int k = 1; k < ring_radii.faces().size(); ++k)
      add_ring([&](unsigned int m) { return circle_point(ring_radii.faces()[k], m); });

    // A sector: the quarter turned to its angle. Mirror copies for the half
    // and full disc.
    if (domain == "sector")
      turn_to_sector(angle(), vertices);
    if (domain != "quarter" && domain != "sector")
      reflect(0, vertices, cells);
    if (domain == "full")
      reflect(1, vertices, cells);

    SubCellData               no_subcells;
    std::vector<unsigned int> considered;
    GridTools::delete_duplicated_vertices(
      vertices, cells, no_subcells, considered, 1e-9 * outer_radius);
    GridTools::consistently_order_cells(cells);
    Triangulation<2> plane;
    plane.create_triangulation(vertices, cells, no_subcells);

    Triangulation<3> sheet;
    GridGenerator::extrude_triangulation(plane, layers + 1, ElectrodeLoads::thickness, sheet);

    label_sheet(ring_radii.faces()[0],
                1e-8 * outer_radius,
                domain,
                domain == "quarter" || domain == "sector" ? angle() : 0.5 * M_PI,
                sheet);
    tria.copy_triangulation(sheet);
    tria.set_manifold(1, CylindricalManifold<3>(2));
  }

  void
  PolarSheet::create_meridian(Triangulation<2> &tria) const
  {
    const unsigned int  n = n_angular / 2;
    std::vector<double> faces;
    for (unsigned int i = 0; i <= n; ++i)
      faces.push_back(i * core_side / n);
    const double first_circle = ring_radii.faces()[0];
    for (unsigned int k = 1; k <= n_transition; ++k)
      faces.push_back(core_side + (first_circle - core_side) * k / n_transition);
    faces.insert(faces.end(), ring_radii.faces().begin() + 1, ring_radii.faces().end());

    std::vector<std::vector<double>> steps(2);
    for (unsigned int i = 1; i < faces.size(); ++i)
      steps[0].push_back(faces[i] - faces[i - 1]);
    steps[1].assign(layers, ElectrodeLoads::thickness / layers);
    GridGenerator::subdivided_hyper_rectangle(
      tria, steps, Point<2>(0, 0), Point<2>(faces.back(), ElectrodeLoads::thickness), true);
    // colorize numbers the faces 0 (R = 0), 1 (R = outer), 2 (Z = 0), 3 (Z = D0).
    const std::array<types::boundary_id, 4> ids = {{axis, clamp, bottom, top}};
    for (const auto &face : tria.active_face_iterators())
      if (face->at_boundary())
        face->set_boundary_id(ids[face->boundary_id()]);
  }
} // namespace buckle
