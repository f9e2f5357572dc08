// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <string>
#include <vector>

namespace buckle
{
  /**
   * A graded 1-D sequence of element faces, from a start coordinate outwards:
   * uniform runs, runs of a given size, a fringe band split at the electrode
   * edge, and geometric growth to a clamp. The polar rings of the circular
   * scenes and the strip's faces across its width are both made by it; it
   * knows nothing of the mesh the faces end up in.
   */
  class Grading
  {
  public:
    explicit Grading(double start);

    /** Add faces up to @p to in @p n equal steps. */
    void
    add_uniform(double to, unsigned int n);

    /** Add faces of about size @p h up to @p to (at least one step). */
    void
    add_sized(double to, double h);

    /**
     * Add a fringe band of width @p band_width from the last face to
     * @p band_end, split at the electrode edge @p edge if it lies inside, with
     * about @p elements across the whole band; returns the number added.
     */
    unsigned int
    add_band(double edge, double band_end, double band_width, unsigned int elements);

    /**
     * Add faces to @p end, growing from @p h_first by @p ratio up to @p h_max,
     * scaled so that the last face is @p end. InputError naming @p subsection
     * and @p entry (the growth ratio's entry) if that takes more than
     * ParameterTools::max_elements_per_direction elements; @p what names
     * them in the message ("the rings between the electrode and the clamp").
     */
    void
    grow_to(double             end,
            double             h_first,
            double             ratio,
            double             h_max,
            const std::string &subsection,
            const std::string &entry,
            const std::string &what);

    /** Size of the last element added (the start coordinate if there is none). */
    double
    last_size() const;

    const std::vector<double> &
    faces() const
    {
      return coordinates;
    }

  private:
    std::vector<double> coordinates;
  };
} // namespace buckle
