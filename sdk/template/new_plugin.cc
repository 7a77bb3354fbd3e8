#include "new_plugin.h"

#include <stdexcept>
#include <utility>

#include "file_write.h"
#include "template_files.h"

namespace sixmat::templates {

namespace fs = std::filesystem;

namespace {

// The built-in plugins: a new one of the same name would hide them.
constexpr const char* kTaken[] = {"inchworm", "roller", "terrain", "formula"};

// "my_worm" -> "MyWorm": the entity's class name.
std::string class_name(const std::string& name) {
  std::string out;
  bool up = true;
  for (char ch : name) {
    if (ch == '_') {
      up = true;
      continue;
    }
    out += up && ch >= 'a' && ch <= 'z' ? static_cast<char>(ch - 'a' + 'A') : ch;
    up = false;
  }
  return out;
}

std::string replace_all(std::string text, const std::string& from, const std::string& to) {
  for (std::size_t at = text.find(from); at != std::string::npos; at = text.find(from, at + to.size())) {
    text.replace(at, from.size(), to);
  }
  return text;
}

// A template's file name in the plugin's folder.
std::string target_name(const std::string& tmpl, const std::string& name) {
  if (tmpl == "plugin.cc.in") return name + ".cc";
  if (tmpl == "plugin_test.cc.in") return name + "_test.cc";
  if (tmpl == "world.toml.in") return name + ".toml";
  return tmpl.substr(0, tmpl.size() - 3);  // CMakeLists.txt.in, README.md.in
}

}  // namespace

bool is_new_plugin_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || !(name[0] >= 'a' && name[0] <= 'z')) return false;
  for (char ch : name) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  }
  return true;
}

std::vector<fs::path> write_plugin_folder(const std::string& name, const fs::path& dir) {
  if (!is_new_plugin_name(name)) {
    throw std::invalid_argument("'" + name + "' is not a plugin name: a lowercase letter, then letters, digits or '_'");
  }
  for (const char* taken : kTaken) {
    if (name == taken) throw std::invalid_argument("'" + name + "' is a plugin of sixmat itself; choose another name");
  }
  std::error_code ec;
  if (fs::exists(dir, ec) && !(fs::is_directory(dir, ec) && fs::is_empty(dir, ec))) {
    throw std::invalid_argument(dir.string() + ": exists and is not an empty folder");
  }
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir.string() + ": cannot create the folder: " + ec.message());
  std::vector<fs::path> written;
  for (const TemplateFile& t : template_files()) {
    const fs::path file = dir / target_name(t.name, name);
    // Whole and atomic, never through a link (support/file_write.h).
    write_file_durably(file, replace_all(replace_all(t.text, "@name@", name), "@Name@", class_name(name)));
    written.push_back(file);
  }
  return written;
}

}  // namespace sixmat::templates
