// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <buckle/core/linear_algebra.h>
#include <buckle/core/parameter_tools.h>

#include <deal.II/base/conditional_ostream.h>
#include <deal.II/base/parameter_handler.h>

#include <string>
#include <vector>

namespace buckle
{
  class Level;

  /** One azimuthal wavenumber's analysis of an axisymmetric state (FourierStability). */
  struct FourierMode
  {
    unsigned int        wavenumber = 0;
    unsigned int        weight = 0; // how often the simulated domain counts it (0: not admitted)
    int                 index  = -1;
    unsigned int        negative_pivots = 0, pressure_unknowns = 0;
    std::vector<double> eigenvalues, residuals; // ascending
  };

  /**
   * The stability of an equilibrium (SPEC 4b): its index, the number of
   * unstable directions of the second variation of Pi on the incompressible
   * space, exactly, from the inertia of a symmetric-indefinite (LDL^T, MUMPS)
   * factorisation of the symmetric saddle-point Jacobian [K -B^T; -B 0]: by
   * Sylvester's law its negative pivots are the index plus the number of
   * pressure unknowns. And the softest eigenpairs of K v = lambda M v on
   * ker B (M the displacement mass on the reference domain) from SLEPc's
   * Krylov-Schur with shift-and-invert, with their residuals. Works on
   * either back end (the Jacobian is copied into a PETSc matrix). It does
   * not decide what a solution is.
   */
  class Stability
  {
  public:
    struct Parameters
    {
      Parameters();

      bool         enabled;
      unsigned int n_eigenvalues;
      double       shift;
      double       tolerance;
      bool         write_modes;
      unsigned int max_unstable_pairs;
      // The 'Eigenvalues' lowest instead (the most unstable first), found
      // with the target below the spectrum. Not an entry: its users set it.
      bool lowest = false;
      /** Declare this component's entries, each bound to its member (ParameterTools::Section). */
      void
      add_parameters(dealii::ParameterHandler &prm);
    };

    /** What the analysis of one state found. */
    struct Result
    {
      bool                     computed          = false;
      int                      index             = -1; // unstable directions (inertia)
      unsigned int             negative_pivots   = 0;
      unsigned int             zero_pivots       = 0;
      unsigned int             pressure_unknowns = 0;
      std::vector<double>      eigenvalues; // ascending
      std::vector<double>      residuals;   // relative, |K v - lambda M v| / (|lambda| |v|)
      std::vector<BlockVector> modes;       // M-normalised, with their pressure part
      unsigned int             negative_eigenvalues = 0; // among those computed
      // The full-circle wavenumber of each eigenvalue's mode where the
      // analysis knows it (Fourier modes: FourierStability), else empty.
      std::vector<unsigned int> wavenumbers;

      /** The smallest computed eigenvalue (NaN if none). */
      double
      smallest() const;
      /** True if the computed eigenvalues account for the whole index. */
      bool
      consistent() const;
    };

    Stability(const Parameters &parameters, const dealii::ConditionalOStream &log);

    /**
     * Analyse @p x (an equilibrium on @p level at full load): assembles the
     * Jacobian there, factorises it for the inertia and solves the
     * eigenproblem. Logs one line.
     */
    Result
    analyse(Level &level, const BlockVector &x) const;

    /** 'Write modes'. */
    bool
    writes_modes() const
    {
      return parameters.write_modes;
    }

  private:
    const Parameters                 &parameters;
    const dealii::ConditionalOStream &log;
  };
} // namespace buckle
