// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <stdexcept>

namespace buckle
{
  /**
   * An error in the user's input (parameter file or command line). The driver
   * prints its message as one line and exits with status 2; it must be thrown
   * before any output is written.
   */
  class InputError : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };

  /**
   * An iteration that did not converge (Newton, load path). The driver reports
   * it and exits with status 1, keeping what was finished.
   */
  class ConvergenceFailure : public std::runtime_error
  {
  public:
    using std::runtime_error::runtime_error;
  };
} // namespace buckle
