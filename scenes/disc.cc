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
    explicit DiscScene(const ElectrodeLoads &loads);

    void
    add_parameters(dealii::ParameterHandler &prm) override;

    /** Check the entries against each other and the loads, and plan the rings. */
    void
    set_up() override;

    std::string
    description() const override;

  private:
    double
    edge_distance(const dealii::Point<3> &X, dealii::Tensor<1, 3> &normal) const override;

    void
    plan_rings();

    double electrode_radius;
    double active_size;
  };
} // namespace buckle

namespace buckle
{
  using namespace dealii;

  namespace
  {
    const std::string section = "Disc";
  }

  DiscScene::DiscScene(const ElectrodeLoads &loads)
    : CircularScene(loads, section)
  {}

  void
  DiscScene::add_parameters(ParameterHandler &prm)
  {
    ParameterTools::Section entries(prm, section);
    CircularScene::add_circular_parameters(entries);
    entries.add(
      "Electrode diameter",
      [this](const std::string &v) { electrode_radius = 0.5 * Utilities::string_to_double(v); },
      "266.6666666666667",
      Patterns::Double(0.0),
      "Diameter l0 of the circular electrode (active region).");
    entries.add("Element size in active region",
                active_size,
                "10",
                Patterns::Double(0.0),
                "In-plane size h_a of the coarse (level 0) elements over the "
                "electrode and the fringe band; each global refinement halves it.");
  }

  void
  DiscScene::set_up()
  {
    ElectrodeScene::set_up();

    ParameterTools::require(outer_radius > 0, section, "Diameter", "must be positive");
    ParameterTools::require(electrode_radius > 0,
                            section,
                            "Electrode diameter",
                            "must be positive");
    ParameterTools::require(electrode_radius < outer_radius,
                            section,
                            "Electrode diameter",
                            "the electrode is larger than the disc");
    ParameterTools::require(active_size > 0,
                            section,
                            "Element size in active region",
                            "must be positive");
    ParameterTools::require(clamp_size >= active_size,
                            section,
                            "Element size at clamp",
                            "must be at least the element size in the active region");
    ParameterTools::element_count(fringe_elements, section, "Elements across fringe band");
    check_sector_arc(electrode_radius, active_size, "Element size in active region");

    const double inward  = loads.band_inward_extent();
    const double outward = loads.fringe_width - inward;
    if (loads.fringe_width > 0)
      {
        ParameterTools::require(inward < electrode_radius,
                                "Loads",
                                "Fringe width",
                                "the fringe band is wider than the electrode");
        ParameterTools::require(electrode_radius + outward < outer_radius,
                                "Loads",
                                "Fringe width",
                                "the fringe band reaches the clamp");
      }
    plan_rings();
  }

  void
  DiscScene::plan_rings()
  {
    const double s0      = loads.fringe_width;
    const double band_lo = electrode_radius - loads.band_inward_extent();
    const double band_hi = band_lo + s0;

    // The first circle sits at the inner edge of the band, or a little inside
    // the electrode when there is no band.
    const double first_circle =
      (s0 > 0) ? band_lo : std::max(electrode_radius - active_size, 0.5 * electrode_radius);
    // The arc bounds every other count over the electrode (radius / h_a).
    const unsigned int arc_cells =
      ParameterTools::element_count(std::ceil(sector_arc() * electrode_radius / active_size),
                                    section,
                                    "Element size in active region");
    sheet = std::make_unique<PolarSheet>(
      outer_radius, domain, layers, arc_cells, first_circle, active_size, sector_order);

    if (s0 > 0)
      add_fringe_band(electrode_radius, band_hi, fringe_elements);
    else
      sheet->rings().add_sized(electrode_radius, active_size);

    sheet->grow_to_clamp(std::min(active_size, sheet->rings().last_size()),
                         growth_ratio,
                         clamp_size,
                         section);
  }

  std::string
  DiscScene::description() const
  {
    std::ostringstream s;
    s << "disc (" << domain_label() << "): diameter " << 2 * outer_radius << ", electrode diameter "
      << 2 * electrode_radius << ", thickness 1\n"
      << "  coarse mesh: " << sheet->description();
    if (loads.fringe_width > 0)
      s << ", " << band_elements << " across the fringe band";
    return s.str();
  }

  double
  DiscScene::edge_distance(const Point<3> &X, Tensor<1, 3> &normal) const
  {
    normal = radial_direction(X);
    return std::hypot(X[0], X[1]) - electrode_radius;
  }
} // namespace buckle

namespace buckle
{
  namespace
  {
    const Scene::Registration
      registration("disc",
                   "circular electrode on a clamped disc, subsection 'Disc'",
                   [](const ElectrodeLoads &loads) { return std::make_unique<DiscScene>(loads); });
  } // namespace
} // namespace buckle
