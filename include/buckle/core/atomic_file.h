// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace buckle
{
  /**
   * Write a file through @p write into a temporary name beside @p path
   * (path + ".tmp"), then rename it onto @p path: a run stopped while
   * writing never leaves a half-written file, only a stale '.tmp'. Throws if
   * the file cannot be written. Call it on the one rank that writes.
   */
  void
  write_atomically(const std::string &path, const std::function<void(std::ostream &)> &write);

  /** The same for a file of known @p content. */
  void
  write_atomically(const std::string &path, const std::string &content);
} // namespace buckle
