// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/parameter_tools.h>

#include <deal.II/base/utilities.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace buckle
{
  namespace ParameterTools
  {
    bool
    OptionalNumber::given() const
    {
      return text.find_first_not_of(" \t") != std::string::npos;
    }

    double
    OptionalNumber::value() const
    {
      std::size_t used = 0;
      double      x    = 0;
      try
        {
          x = std::stod(text, &used);
        }
      catch (...)
        {
          used = 0;
        }
      const std::string name = (subsection.empty() ? "" : subsection + "/") + entry;
      if (used == 0 || text.find_first_not_of(" \t", used) != std::string::npos)
        throw InputError(name + ": '" + text + "' is not a number");
      if (!std::isfinite(x))
        throw InputError(name + ": '" + text + "' is not finite");
      return x;
    }

    Section::Section(dealii::ParameterHandler &prm, const std::string &name)
      : prm(prm)
      , name(name)
      , entered(!name.empty())
    {
      if (entered)
        prm.enter_subsection(name);
    }

    Section::Section(Section &parent, const std::string &name)
      : prm(parent.prm)
      , name(parent.name.empty() ? name : parent.name + "/" + name)
      , entered(true)
    {
      prm.enter_subsection(name);
    }

    Section::~Section()
    {
      if (entered)
        prm.leave_subsection();
    }

    namespace
    {
      // The conversions of ParameterHandler::get_double(), get_integer() and
      // get_bool(), so that a bound member holds what those returned.
      void
      convert(const std::string &text, double &x)
      {
        x = dealii::Utilities::string_to_double(text);
      }
      void
      convert(const std::string &text, int &x)
      {
        x = dealii::Utilities::string_to_int(text);
      }
      void
      convert(const std::string &text, unsigned int &x)
      {
        x = dealii::Utilities::string_to_int(text);
      }
      void
      convert(const std::string &text, bool &x)
      {
        x = text == "true" || text == "yes";
      }
      void
      convert(const std::string &text, std::string &x)
      {
        x = text;
      }
      void
      convert(const std::string &text, OptionalNumber &x)
      {
        x.text = text;
      }
    } // namespace

    template <typename T>
    void
    Section::add(const std::string                   &entry,
                 T                                   &member,
                 const std::string                   &default_value,
                 const dealii::Patterns::PatternBase &pattern,
                 const std::string                   &documentation)
    {
      if constexpr (std::is_same_v<T, OptionalNumber>)
        {
          member.subsection = name;
          member.entry      = entry;
        }
      add(
        entry,
        [&member](const std::string &text) { convert(text, member); },
        default_value,
        pattern,
        documentation);
    }

    void
    Section::add(const std::string                             &entry,
                 const std::function<void(const std::string &)> set,
                 const std::string                             &default_value,
                 const dealii::Patterns::PatternBase           &pattern,
                 const std::string                             &documentation)
    {
      prm.declare_entry(entry, default_value, pattern, documentation);
      prm.add_action(entry, set);
    }

    template void
    Section::add(const std::string &,
                 double &,
                 const std::string &,
                 const dealii::Patterns::PatternBase &,
                 const std::string &);
    template void
    Section::add(const std::string &,
                 int &,
                 const std::string &,
                 const dealii::Patterns::PatternBase &,
                 const std::string &);
    template void
    Section::add(const std::string &,
                 unsigned int &,
                 const std::string &,
                 const dealii::Patterns::PatternBase &,
                 const std::string &);
    template void
    Section::add(const std::string &,
                 bool &,
                 const std::string &,
                 const dealii::Patterns::PatternBase &,
                 const std::string &);
    template void
    Section::add(const std::string &,
                 std::string &,
                 const std::string &,
                 const dealii::Patterns::PatternBase &,
                 const std::string &);
    template void
    Section::add(const std::string &,
                 OptionalNumber &,
                 const std::string &,
                 const dealii::Patterns::PatternBase &,
                 const std::string &);

    void
    require(bool               condition,
            const std::string &subsection,
            const std::string &entry,
            const std::string &why)
    {
      if (!condition)
        throw InputError((subsection.empty() ? "" : subsection + "/") + entry + ": " + why);
    }

    unsigned int
    element_count(const double n, const std::string &subsection, const std::string &entry)
    {
      std::ostringstream why;
      why << "would put " << std::setprecision(3) << n
          << " coarse elements along one direction, more than " << max_elements_per_direction
          << " (too fine for the geometry)";
      require(std::isfinite(n) && n <= max_elements_per_direction, subsection, entry, why.str());
      return std::max(1u, static_cast<unsigned int>(n));
    }
  } // namespace ParameterTools
} // namespace buckle
