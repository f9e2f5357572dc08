// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/fe/assembler.h>
#include <buckle/fe/problem.h>

#include <deal.II/base/function.h>
#include <deal.II/base/point.h>
#include <deal.II/lac/vector.h>

#include <string>
#include <vector>

namespace buckle
{
  /** A point of the midline profile: position along the line and deformed position. */
  struct ProfilePoint
  {
    double           coordinate;
    dealii::Point<3> deformed;
  };

  /** Norms of the error against an exact solution. */
  struct ErrorNorms
  {
    double u_L2 = 0;
    double u_H1 = 0; // H1 seminorm
    double p_L2 = 0;
  };

  /** One equilibrium and what the tables report about it. */
  struct SolutionRecord
  {
    unsigned int id = 0;
    EnergyParts  energy;
    double       central_deflection = 0;
    double       max_deflection     = 0;
    unsigned int newton_iterations  = 0;
    double       residual           = 0;
    std::string  found_by;
    double       shift            = 0;  // deflation alpha that found it (0: not deflation)
    double       ripples          = -1; // ripples in the simulated sector (-1: not counted)
    double       wavelength       = 0;
    double       ripple_amplitude = 0; // half the range of u_z along the ripple path
    bool         minimum_energy   = false;
    // Stability (-1: not analysed): the index, and the softest eigenvalues
    // with their relative residuals, ascending.
    int                 index = -1;
    std::vector<double> eigenvalues;
    std::vector<double> eigenvalue_residuals;
  };

  /**
   * Scalar measures of a solution that need the mesh: point values, the
   * extreme deflection, the midline profile and error norms. Each returns the
   * same value on every rank (the profile only on rank 0).
   */
  namespace SolutionMeasures
  {
    /** The solution (u_x, u_y, u_z, p) at reference point @p X (every rank). */
    dealii::Vector<double>
    field_value(const Problem &problem, const BlockVector &ghosted, const dealii::Point<3> &X);

    /** Component @p component of the solution at reference point @p X. */
    double
    point_value(const Problem          &problem,
                const BlockVector      &ghosted,
                const dealii::Point<3> &X,
                unsigned int            component);

    /** The nodal u_z of largest magnitude, with its sign. */
    double
    max_deflection(const Problem &problem, const BlockVector &owned);

    /**
     * The deformed distance between the top and bottom faces at the scene's
     * central point: through the prestretched thickness and the displacement
     * from it.
     */
    double
    thickness(const Problem &problem, const BlockVector &ghosted);

    /** Deformed mid-surface points on the scene's midline, sorted (rank 0 only). */
    std::vector<ProfilePoint>
    midline_profile(const Problem &problem, const BlockVector &ghosted);

    /** Component @p component of the state at each of @p points (every rank). */
    std::vector<double>
    path_values(const Problem                       &problem,
                const BlockVector                   &ghosted,
                const std::vector<dealii::Point<3>> &points,
                unsigned int                         component);

    /**
     * Ripples of u_z along a path of the mid-surface sampled at @p points
     * (equally spaced, ends included) of length @p length: half the number of
     * sign changes of u_z minus its mean (so 1.5 is a crest, a trough and a
     * crest). @p wavelength is the length over the count, for the annulus the
     * paper's circumference over the wavenumber (0 if flat).
     */
    double
    ripple_count(const Problem                       &problem,
                 const BlockVector                   &ghosted,
                 const std::vector<dealii::Point<3>> &points,
                 double                               length,
                 double                              &wavelength);

    /** Half the range (largest minus smallest) of u_z at @p points: a ripple's amplitude. */
    double
    ripple_amplitude(const Problem                       &problem,
                     const BlockVector                   &ghosted,
                     const std::vector<dealii::Point<3>> &points);

    /**
     * The largest change the constraints (clamp, mirror faces, hanging
     * nodes; all homogeneous) make to @p owned: 0 for an admissible state.
     */
    double
    constraint_violation(const Problem &problem, const BlockVector &owned);

    ErrorNorms
    errors(const Problem &problem, const BlockVector &ghosted, const dealii::Function<3> &exact);
  } // namespace SolutionMeasures
} // namespace buckle
