// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>
#include <buckle/scenes/circular_scene.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <sstream>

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
    explicit AnnulusScene(const ElectrodeLoads &loads);

    void
    add_parameters(dealii::ParameterHandler &prm) override;

    /** Check the entries against each other and the loads, and plan the rings. */
    void
    set_up() override;

    std::string
    description() const override;

    /** Ripples are counted along r = r0 + l0/2 over the simulated sector. */
    bool
    mounted_ripple_path(unsigned int                   samples,
                        std::vector<dealii::Point<3>> &points,
                        double                        &length) const override;

    double
    ripple_radius() const
    {
      return 0.5 * (inner_radius + outer_electrode_radius);
    }

  private:
    double
    edge_distance(const dealii::Point<3> &X, dealii::Tensor<1, 3> &normal) const override;

    double inner_radius;           // r0
    double electrode_width;        // l0 = R0 - r0
    double outer_electrode_radius; // R0
    double active_size;
    double inner_size;
  };
} // namespace buckle

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Annulus";
  }

  AnnulusScene::AnnulusScene(const ElectrodeLoads &loads)
    : CircularScene(loads, section)
  {}

  void
  AnnulusScene::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section entries(prm, section);
    CircularScene::add_circular_parameters(entries);
    entries.add("Electrode outer radius",
                outer_electrode_radius,
                "166.6666666666667",
                Patterns::Double(0.0),
                "Outer radius R0 of the annular electrode.");
    entries.add("Electrode width",
                electrode_width,
                "53.33333333333333",
                Patterns::Double(0.0),
                "Width l0 = R0 - r0 of the annular electrode.");
    entries.add("Element size in active region",
                active_size,
                "8",
                Patterns::Double(0.0),
                "Coarse in-plane element size over the electrode (along the arc at "
                "R0 and across the annulus); set it from the expected ripple "
                "wavelength (at least 6-8 elements per wavelength after refinement).");
    entries.add("Element size inside",
                inner_size,
                "16",
                Patterns::Double(0.0),
                "Coarse radial element size inside the inner edge.");
  }

  void
  AnnulusScene::set_up()
  {
    ElectrodeScene::set_up();
    inner_radius = outer_electrode_radius - electrode_width;

    ParameterTools::require(outer_radius > 0, section, "Diameter", "must be positive");
    ParameterTools::require(outer_electrode_radius > 0,
                            section,
                            "Electrode outer radius",
                            "must be positive");
    ParameterTools::require(inner_radius < outer_electrode_radius,
                            section,
                            "Electrode width",
                            "must be positive");
    ParameterTools::require(outer_electrode_radius < outer_radius,
                            section,
                            "Electrode outer radius",
                            "the electrode is larger than the disc");
    ParameterTools::require(inner_radius > 0,
                            section,
                            "Electrode width",
                            "must be less than the electrode outer radius");
    ParameterTools::require(active_size > 0,
                            section,
                            "Element size in active region",
                            "must be positive");
    ParameterTools::require(inner_size > 0, section, "Element size inside", "must be positive");
    ParameterTools::require(clamp_size > 0, section, "Element size at clamp", "must be positive");
    ParameterTools::element_count(fringe_elements, section, "Elements across fringe band");
    check_sector_arc(outer_electrode_radius, active_size, "Element size in active region");

    const double s0      = loads.fringe_width;
    const double inward  = loads.band_inward_extent();
    const double outward = s0 - inward;
    // At the inner edge the band's "inward" side points to larger radii.
    ParameterTools::require(inward + inward < outer_electrode_radius - inner_radius,
                            "Loads",
                            "Fringe width",
                            "the fringe bands are wider than the electrode");
    ParameterTools::require(inner_radius - outward > 0.2 * inner_radius,
                            "Loads",
                            "Fringe width",
                            "the inner fringe band reaches the centre");
    ParameterTools::require(outer_electrode_radius + outward < outer_radius,
                            "Loads",
                            "Fringe width",
                            "the outer fringe band reaches the clamp");

    // Radial plan: core, inside region, inner band, electrode, outer band, clamp.
    const double inner_lo = (s0 > 0) ? inner_radius - outward : inner_radius;
    const double inner_hi = inner_radius + inward;
    const double outer_lo = outer_electrode_radius - inward;
    const double outer_hi = outer_electrode_radius + outward;
    // The arc bounds the counts over the electrode (R0 / h_a), inner_lo / h_i
    // those inside it.
    const unsigned int arc_cells =
      ParameterTools::element_count(std::ceil(sector_arc() * outer_electrode_radius / active_size),
                                    section,
                                    "Element size in active region");
    ParameterTools::element_count(std::ceil(inner_lo / inner_size), section, "Element size inside");
    sheet = std::make_unique<PolarSheet>(
      outer_radius, domain, layers, arc_cells, 0.5 * inner_lo, inner_size, sector_order);
    sheet->rings().add_sized(inner_lo, inner_size);

    if (s0 > 0)
      {
        add_fringe_band(inner_radius, inner_hi, fringe_elements);
        sheet->rings().add_sized(outer_lo, active_size);
        add_fringe_band(outer_electrode_radius, outer_hi, fringe_elements);
      }
    else
      {
        sheet->rings().add_sized(inner_radius, active_size);
        sheet->rings().add_sized(outer_electrode_radius, active_size);
      }
    sheet->grow_to_clamp(std::min(active_size, sheet->rings().last_size()),
                         growth_ratio,
                         clamp_size,
                         section);
  }

  bool
  AnnulusScene::mounted_ripple_path(const unsigned int     samples,
                                    std::vector<Point<3>> &points,
                                    double                &length) const
  {
    const double radius = ripple_radius();
    const double sector = sector_angle();
    points.resize(samples + 1);
    for (unsigned int k = 0; k <= samples; ++k)
      {
        const double theta = sector * k / samples;
        points[k]          = Point<3>(radius * std::cos(theta),
                             radius * std::sin(theta),
                             0.5 * ElectrodeLoads::thickness);
      }
    length = sector * radius;
    return true;
  }

  std::string
  AnnulusScene::description() const
  {
    std::ostringstream s;
    s << "annulus (" << domain_label() << "): diameter " << 2 * outer_radius << ", electrode "
      << inner_radius << " <= r <= " << outer_electrode_radius
      << " (l0 = " << outer_electrode_radius - inner_radius << "), thickness 1\n"
      << "  coarse mesh: " << sheet->description();
    if (loads.fringe_width > 0)
      s << ", at least " << band_elements << " across each fringe band";
    return s.str();
  }



  double
  AnnulusScene::edge_distance(const Point<3> &X, Tensor<1, 3> &normal) const
  {
    const double r = std::hypot(X[0], X[1]);
    normal         = radial_direction(X);
    if (r < ripple_radius())
      {
        normal *= -1.0; // the inner edge's outward normal points to the centre
        return inner_radius - r;
      }
    return r - outer_electrode_radius;
  }



} // namespace buckle

namespace buckle
{
  namespace
  {
    const Scene::Registration registration(
      "annulus",
      "annular electrode on a clamped disc, subsection 'Annulus'",
      [](const ElectrodeLoads &loads) { return std::make_unique<AnnulusScene>(loads); });
  } // namespace
} // namespace buckle
