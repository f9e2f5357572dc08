// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/scenes/circular_scene.h>

#include <deal.II/grid/grid_tools.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace buckle
{
  using namespace dealii;

  CircularScene::CircularScene(const ElectrodeLoads &loads, const std::string &section)
    : ElectrodeScene(loads)
    , subsection_name(section)
  {
    band_elements = std::numeric_limits<unsigned int>::max();
  }

  void
  CircularScene::add_circular_parameters(ParameterTools::Section &entries)
  {
    entries.add(
      "Diameter",
      [this](const std::string &v) { outer_radius = 0.5 * Utilities::string_to_double(v); },
      "666.6666666666667",
      Patterns::Double(0.0),
      "Diameter of the clamped disc, in units of the thickness D0.");
    entries.add("Domain",
                domain,
                "quarter",
                Patterns::Selection("quarter|half|full|sector"),
                "Part of the disc simulated: 'quarter' (symmetry planes x = 0 and "
                "y = 0), 'half' (y >= 0, symmetry plane y = 0; admits longer ripple "
                "wavelengths), 'full', or 'sector': the sector 0 <= theta <= pi/k of "
                "'Symmetry order' k, mirror planes (zero normal displacement) on both "
                "radial faces, for states of k-fold mirror symmetry (k ripples around "
                "the full disc); k = 2 is the quarter.");
    entries.add("Symmetry order",
                sector_order,
                "2",
                Patterns::Integer(2),
                "k of Domain = sector: the sector spans pi/k and its arc cells follow "
                "the quarter's element size. Energies and ripple counts are those of "
                "the sector (Pi of the full disc is 2k times it, summary.json's "
                "full_disc_factor). A state of m-fold mirror symmetry lives on every "
                "sector whose k divides m.");
    entries.add("Element size at clamp",
                clamp_size,
                "40",
                Patterns::Double(0.0),
                "Largest radial size of coarse elements towards the clamp.");
    entries.add("Radial growth ratio",
                growth_ratio,
                "1.25",
                Patterns::Double(1.0),
                "Ratio of neighbouring radial element sizes outside the electrode.");
    entries.add("Elements across fringe band",
                fringe_elements,
                "2",
                Patterns::Integer(1),
                "Coarse elements across each fringe band (its edges and the "
                "electrode edge are element faces); a band must hold at least two at "
                "the final resolution.");
    entries.add("Layers through thickness",
                layers,
                "1",
                Patterns::Integer(1, 16),
                "Coarse element layers through the thickness.");
  }

  void
  CircularScene::add_fringe_band(const double       edge,
                                 const double       band_end,
                                 const unsigned int elements)
  {
    band_elements = std::min(band_elements,
                             sheet->rings().add_band(edge, band_end, loads.fringe_width, elements));
  }

  Tensor<1, 3>
  CircularScene::radial_direction(const Point<3> &X)
  {
    const double r = std::hypot(X[0], X[1]);
    Tensor<1, 3> e_r;
    if (r > 0)
      {
        e_r[0] = X[0] / r;
        e_r[1] = X[1] / r;
      }
    return e_r;
  }

  void
  CircularScene::create_coarse_mesh(Triangulation<3> &tria) const
  {
    sheet->create(tria);
  }

  void
  CircularScene::create_meridian_mesh(Triangulation<2> &tria) const
  {
    sheet->create_meridian(tria);
    const double lambda = prestretch().stretch(0);
    if (lambda != 1.0)
      GridTools::transform([lambda](const Point<2> &Y) { return Point<2>(Y[0] / lambda, Y[1]); },
                           tria);
  }

  double
  CircularScene::n_coarse_cells() const
  {
    return sheet->n_cells();
  }

  std::string
  CircularScene::subsection() const
  {
    return subsection_name;
  }

  std::vector<DirichletCondition>
  CircularScene::dirichlet_conditions() const
  {
    std::vector<DirichletCondition> d = {{PolarSheet::clamp, {{true, true, true}}}};
    if (domain == "sector")
      return d; // the radial faces: mirror_boundaries()
    if (domain == "quarter")
      d.push_back({PolarSheet::symmetry_x, {{true, false, false}}});
    if (domain != "full")
      d.push_back({PolarSheet::symmetry_y, {{false, true, false}}});
    return d;
  }

  void
  CircularScene::check_sector_arc(const double       radius,
                                  const double       size,
                                  const std::string &size_entry) const
  {
    if (domain != "sector")
      return;
    std::ostringstream why;
    why << "a sector of pi/" << sector_order << " spans " << sector_angle() * radius
        << " D0 of arc at the electrode (radius " << radius << "), less than one element ('"
        << size_entry << "' " << size << "): its mesh cannot carry the ripples";
    ParameterTools::require(sector_angle() * radius >= size,
                            subsection_name,
                            "Symmetry order",
                            why.str());
  }

  std::vector<types::boundary_id>
  CircularScene::mirror_boundaries() const
  {
    if (domain == "sector")
      return {PolarSheet::symmetry_x, PolarSheet::symmetry_y};
    return {};
  }

  double
  CircularScene::sector_angle() const
  {
    return domain == "quarter" ? 0.5 * M_PI :
           domain == "half"    ? M_PI :
           domain == "full"    ? 2 * M_PI :
                                 M_PI / sector_order;
  }

  bool
  CircularScene::is_loaded_boundary(const types::boundary_id id) const
  {
    return id == PolarSheet::top || id == PolarSheet::bottom;
  }

  Tensor<1, 3>
  CircularScene::mounted_body_force(const Point<3> &) const
  {
    return loads.body_force();
  }

  Tensor<1, 3>
  CircularScene::mounted_surface_traction(const Point<3> &X, const types::boundary_id id) const
  {
    Tensor<1, 3> normal;
    const double d = edge_distance(X, normal);
    return loads.surface_traction(d, normal, id == PolarSheet::top);
  }

  unsigned int
  CircularScene::mounted_region(const Point<3> &X) const
  {
    Tensor<1, 3> normal;
    const double d = edge_distance(X, normal);
    if (loads.fringe_width > 0 && loads.in_fringe_band(d))
      return 2;
    return d < 0 ? 1 : 0;
  }

  Point<3>
  CircularScene::mounted_central_point() const
  {
    return Point<3>(0, 0, 0.5 * ElectrodeLoads::thickness);
  }

  bool
  CircularScene::mounted_on_midline(const Point<3> &X, double &coordinate) const
  {
    if (std::abs(X[1]) > 1e-8 * outer_radius ||
        std::abs(X[2] - 0.5 * ElectrodeLoads::thickness) > 1e-8)
      return false;
    coordinate = X[0];
    return true;
  }

  std::vector<Symmetry>
  CircularScene::mounted_symmetries() const
  {
    const Tensor<1, 3>    none;
    std::vector<Symmetry> generators;
    if (domain == "quarter")
      {
        Symmetry diagonal{"diagonal x = y", Tensor<2, 3>(), none};
        diagonal.reflection[0][1] = diagonal.reflection[1][0] = diagonal.reflection[2][2] = 1;
        generators.push_back(diagonal);
      }
    else if (domain == "sector")
      {
        // The mirror about the bisector theta = pi/(2k).
        const double phi = sector_angle();
        Symmetry     bisector{"bisector theta = pi/2k", Tensor<2, 3>(), none};
        bisector.reflection[0][0] = std::cos(phi);
        bisector.reflection[0][1] = bisector.reflection[1][0] = std::sin(phi);
        bisector.reflection[1][1]                             = -std::cos(phi);
        bisector.reflection[2][2]                             = 1;
        generators.push_back(bisector);
      }
    else
      {
        generators.push_back(axis_mirror("x -> -x", {{-1, 1, 1}}, none));
        if (domain == "full")
          generators.push_back(axis_mirror("y -> -y", {{1, -1, 1}}, none));
      }
    if (loads.rho_g == 0)
      generators.push_back(
        axis_mirror("mid-plane", {{1, 1, -1}}, Tensor<1, 3>({0, 0, ElectrodeLoads::thickness})));
    return all_products(generators);
  }

} // namespace buckle
