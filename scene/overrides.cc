#include "overrides.h"

#include <charconv>
#include <cstdio>
#include <memory>
#include <sstream>

#include "error_list.h"
#include "toml_string.h"
#include "toml_values.h"

namespace sixmat {

namespace {

std::vector<std::string> split_path(const std::string& key) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(key);
  while (std::getline(in, part, '.')) parts.push_back(part);
  if (!key.empty() && key.back() == '.') parts.emplace_back();
  return parts;
}

// The table of array `list` named `name` (or at index `name` for terrains).
toml::table* find_component(toml::table& root, const std::string& list, const std::string& name,
                            const std::string& where) {
  toml::array* tables = root[list].as_array();
  std::string names;
  if (tables) {
    std::size_t index = 0;
    for (toml::node& n : *tables) {
      toml::table* t = n.as_table();
      if (!t) continue;
      const std::string own = t->get_as<std::string>("name") ? t->get_as<std::string>("name")->get() : "";
      if (own == name || (list == "terrain" && std::to_string(index) == name)) return t;
      names += (names.empty() ? "" : ", ") + (own.empty() ? std::to_string(index) : own);
      ++index;
    }
  }
  const bool entity = list == "entity";
  // crowd_3 is a copy made by the replicate of [[entity]] crowd: no table of its own.
  bool copy = false;
  for (std::size_t cut = name.rfind('_'); entity && cut != std::string::npos && cut > 0 && !copy;
       cut = name.rfind('_', cut - 1)) {
    copy = (", " + names + ", ").find(", " + name.substr(0, cut) + ", ") != std::string::npos;
    if (cut == 0) break;
  }
  throw InputError({where + ": no " + list + " '" + shown(name) + "' (" + (entity ? "entities" : "terrains") + ": " +
                    (names.empty() ? "none" : names) + ")" +
                    (copy ? "; a copy made by replicate is set through the [[entity]] it comes from" : "")});
}

// The value parsed as TOML, or taken as a string when it is no TOML value
// (`--set entity.roller.rim=paper`). Either way its nodes' source is the
// override, so that the reader's messages name it.
toml::table parse_value(const std::string& value, const std::string& where) {
  try {
    return toml::parse("value = " + value, where);
  } catch (const toml::parse_error& e) {
    const char first = value.empty() ? ' ' : value.front();
    if (first == '[' || first == '{' || first == '"' || first == '\'') {
      throw InputError({where + ": malformed TOML value: " + std::string(e.description())});
    }
  }
  try {
    return toml::parse("value = " + toml_basic_string(value), where);
  } catch (const toml::parse_error& e) {
    throw InputError({where + ": the value is neither TOML nor text: " + std::string(e.description())});
  }
}

// Index `part` of an array of `size` elements, or an error naming `where`.
std::size_t array_index(const std::string& part, std::size_t size, const std::string& name,
                        const std::string& where) {
  std::size_t index = 0;
  const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
  if (ec != std::errc() || end != part.data() + part.size()) {
    throw InputError({where + ": '" + name + "' is an array: address its elements by index (0 to " +
                      std::to_string(size == 0 ? 0 : size - 1) + "), not '" + shown(part) + "'"});
  }
  if (index >= size) {
    throw InputError({where + ": '" + name + "' has " + std::to_string(size) + " elements; index " + part +
                      " is past its end"});
  }
  return index;
}

// Puts one override into `root`.
void apply_one(toml::table& root, const std::string& key, const std::string& value) {
  const std::string where = override_source(key, value);
  const std::vector<std::string> parts = split_path(key);
  if (parts.empty()) throw InputError({where + ": the key is empty (simulation.<key>, output.<key>, entity.<name>.<key>, terrain.<name>.<key>)"});
  for (const std::string& p : parts) {
    if (p.empty()) throw InputError({where + ": a key path has no empty parts"});
  }
  const std::string& top = parts[0];
  // The override's own place: a key or table it adds is reported there.
  const toml::source_region at{{1, 1}, {1, 1}, std::make_shared<const std::string>(where)};
  toml::node* node = nullptr;
  std::size_t first_key = 1;
  if (top == "simulation" || top == "output") {
    if (!root.contains(top)) {
      toml::table holder = parse_value("{}", where);
      root.insert(toml::key(top, toml::source_region(at)), std::move(*holder.get("value")));
    }
    node = root.get(top);
    if (!node->is_table()) throw InputError({where + ": '" + top + "' is not a table in the file"});
  } else if (top == "entity" || top == "terrain") {
    if (parts.size() < 3) throw InputError({where + ": expected " + top + ".<name>.<key>"});
    node = find_component(root, top, parts[1], where);
    first_key = 2;
  } else {
    throw InputError({where + ": unknown table '" + shown(top) + "' (simulation, output, entity, terrain)"});
  }
  if (parts.size() <= first_key) throw InputError({where + ": no key after '" + top + "'"});
  std::string name = parts[first_key - 1];
  for (std::size_t k = first_key; k < parts.size(); ++k) {
    const std::string& part = parts[k];
    const bool last = k + 1 == parts.size();
    if (toml::table* table = node->as_table()) {
      if (last) {
        toml::table holder = parse_value(value, where);
        table->insert_or_assign(toml::key(part, toml::source_region(at)), std::move(*holder.get("value")));
        return;
      }
      if (!table->contains(part)) {  // a table made here, its place the override's
        toml::table holder = parse_value("{}", where);
        table->insert(toml::key(part, toml::source_region(at)), std::move(*holder.get("value")));
      }
      node = table->get(part);
    } else if (toml::array* array = node->as_array()) {
      const std::size_t index = array_index(part, array->size(), name, where);
      if (last) {
        toml::table holder = parse_value(value, where);
        array->replace(array->cbegin() + static_cast<std::ptrdiff_t>(index), std::move(*holder.get("value")));
        return;
      }
      node = array->get(index);
      name = name + "[" + part + "]";
      continue;
    } else {
      throw InputError({where + ": '" + name + "' is " + toml_type_name(*node) + ", not a table: no key '" +
                        shown(part) + "' in it"});
    }
    name = part;
  }
}

}  // namespace

std::string override_source(const std::string& key, const std::string& value) {
  return std::string(kOverridePrefix) + shown(key) + "=" + shown(value);
}

void apply_overrides(toml::table& root, const Overrides& overrides) {
  std::vector<std::string> errors;
  for (const auto& [key, value] : overrides) {
    try {
      apply_one(root, key, value);
    } catch (const InputError& e) {
      for (const std::string& m : e.messages()) errors.push_back(m);
    }
  }
  if (!errors.empty()) throw InputError(std::move(errors));
}

}  // namespace sixmat
