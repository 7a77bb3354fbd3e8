// Loading an [[entity]] whose plugin is "formula" (formula_plugin.cc).
#pragma once

#include <string>

#include "plugin_library.h"
#include "toml_values.h"

namespace sixmat {

/// The plugin of the formula file the table `t` names in `file`, or nullptr
/// with the errors (the file's own, file:line:col) added to `in`.
/// The plugin of formula file `file` read outside any world (create_component,
/// `sixmat plugins FILE`, `sixmat conform formula`): InputError with every
/// message when it cannot be read or compiled.
const LoadedPlugin& load_formula_file(const std::filesystem::path& file, PluginRegistry& registry,
                                      const std::string& entity = "formula");

const LoadedPlugin* read_formula_plugin(TomlReader& in, const toml::table& t, const SourcePlace& table_at,
                                        PluginRegistry& registry, const std::string& entity);

}  // namespace sixmat
