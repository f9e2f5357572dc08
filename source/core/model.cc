// SPDX-License-Identifier: LGPL-2.1-or-later
#include <buckle/core/model.h>
#include <buckle/core/registry.h>

namespace buckle
{
  namespace
  {
    using Models = Registry<Model::Registration::Create>;

    std::map<std::string, Models::Entry> &
    registry()
    {
      return Models::entries();
    }
  } // namespace

  Model::Registration::Registration(const std::string &name,
                                    const std::string &documentation,
                                    const Create      &create)
  {
    registry()[name] = {documentation, create};
  }

  std::string
  Model::names()
  {
    return Models::names();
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
