// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/model.h>

namespace buckle
{
  namespace
  {
    struct Entry
    {
      std::string                 documentation;
      Model::Registration::Create create;
    };

    /** The registered models by name (built before main, at static initialisation). */
    std::map<std::string, Entry> &
    registry()
    {
      static std::map<std::string, Entry> models;
      return models;
    }
  } // namespace

  Model::Registration::Registration(const std::string &name,
                                    const std::string &documentation,
                                    const Create      &create)
  {
    registry()[name] = Entry{documentation, create};
  }

  std::string
  Model::names()
  {
    std::string list;
    for (const auto &[name, entry] : registry())
      list += (list.empty() ? "" : "|") + name;
    return list;
  }

  std::string
  Model::documentation()
  {
    std::string text;
    for (const auto &[name, entry] : registry())
      text += (text.empty() ? "" : " ") + entry.documentation;
    return text;
  }

  std::map<std::string, std::unique_ptr<Model>>
  Model::create_all(dealii::ParameterHandler &prm)
  {
    std::map<std::string, std::unique_ptr<Model>> models;
    for (const auto &[name, entry] : registry())
      {
        models[name] = entry.create();
        models[name]->add_parameters(prm);
      }
    return models;
  }
} // namespace buckle
