// SPDX-License-Identifier: LGPL-2.1-or-later
#pragma once

#include <map>
#include <string>

namespace buckle
{
  /**
   * The registered choices of one kind (scenes, models: one registry per
   * factory type @p Create), by name, each with a line of documentation and
   * its factory; filled by the Registration objects at static
   * initialisation, so it must not be used before main.
   */
  template <typename Create>
  struct Registry
  {
    struct Entry
    {
      std::string documentation;
      Create      create;
    };

    static std::map<std::string, Entry> &
    entries()
    {
      static std::map<std::string, Entry> registered;
      return registered;
    }

    /** The registered names, as a Patterns::Selection list ("a|b|..."). */
    static std::string
    names()
    {
      std::string list;
      for (const auto &[name, entry] : entries())
        list += (list.empty() ? "" : "|") + name;
      return list;
    }
  };
} // namespace buckle
