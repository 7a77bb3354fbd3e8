#include "cli.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "checkpoint_bytes.h"
#include "thread_count.h"

namespace sixmat::cli {

namespace fs = std::filesystem;

Args::Args(const std::vector<std::string>& argv, const std::vector<std::string>& value_options,
           const std::vector<std::string>& flag_options) {
  auto is = [](const std::vector<std::string>& list, const std::string& s) {
    for (const auto& x : list) if (x == s) return true;
    return false;
  };
  // -h or --help anywhere asks for the help, whatever else is on the line.
  if (is(flag_options, "help")) {
    for (const std::string& a : argv) {
      if (a == "-h" || a == "--help") {
        flags_["help"] = true;
        return;
      }
    }
  }
  for (std::size_t k = 0; k < argv.size(); ++k) {
    std::string a = argv[k];
    // Short forms of the common options: -n 100 or -n100 is --steps 100.
    if (a.size() >= 2 && a[0] == '-' && a[1] != '-') {
      const auto long_name = short_option(a[1]);
      if (long_name && (is(value_options, *long_name) || is(flag_options, *long_name))) {
        if (is(value_options, *long_name) && a.size() > 2) {
          values_.emplace(*long_name, a.substr(2));
          continue;
        }
        if (a.size() == 2) a = "--" + *long_name;
      }
    }
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string name = a.substr(2), val;
      const auto eq = name.find('=');
      const bool inline_value = eq != std::string::npos;
      if (inline_value) {
        val = name.substr(eq + 1);
        name = name.substr(0, eq);
      }
      if (is(flag_options, name) && !inline_value) {
        flags_[name] = true;
      } else if (is(value_options, name)) {
        if (!inline_value) {
          if (k + 1 >= argv.size()) throw UsageError{"option --" + name + " needs a value"};
          val = argv[++k];
        }
        values_.emplace(name, val);
      } else {
        throw UsageError{"unknown option '" + a + "'"};
      }
    } else {
      positionals_.push_back(a);
    }
  }
}

std::optional<std::string> short_option(char c) {
  switch (c) {
    case 'h': return "help";
    case 'q': return "quiet";
    case 'o': return "out";
    case 'n': return "steps";
    case 't': return "threads";
    case 'p': return "plugin-path";
    case 's': return "set";
    default: return std::nullopt;
  }
}

std::optional<std::string> Args::value(const std::string& name) const {
  auto range = values_.equal_range(name);
  if (range.first == range.second) return std::nullopt;
  return std::prev(range.second)->second;  // the last one given wins
}

std::vector<std::string> Args::values(const std::string& name) const {
  std::vector<std::string> out;
  auto range = values_.equal_range(name);
  for (auto it = range.first; it != range.second; ++it) out.push_back(it->second);
  return out;
}

std::vector<std::pair<std::string, std::string>> Args::overrides() const {
  std::vector<std::pair<std::string, std::string>> out;
  for (const std::string& s : values("set")) {
    const auto eq = s.find('=');
    if (eq == std::string::npos || eq == 0) {
      throw UsageError{"--set expects KEY=VALUE (for example simulation.time_step=0.005), not '" + s + "'"};
    }
    out.emplace_back(s.substr(0, eq), s.substr(eq + 1));
  }
  return out;
}

std::optional<long long> Args::integer(const std::string& name, long long lo, long long hi) const {
  auto v = value(name);
  if (!v) return std::nullopt;
  errno = 0;
  char* end = nullptr;
  const long long x = std::strtoll(v->c_str(), &end, 10);
  if (v->empty() || *end != '\0' || errno == ERANGE || x < lo || x > hi) {
    throw UsageError{"--" + name + " must be a whole number from " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ", not '" + *v + "'"};
  }
  return x;
}

std::optional<int> Args::threads() const {
  const auto k = integer("threads", std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max());
  if (!k) return std::nullopt;
  if (!thread_count_problem(*k).empty()) {  // in the words of every option's range
    throw UsageError{"--threads must be a whole number from 0 to " + std::to_string(kMaxThreads) + ", not '" +
                     *value("threads") + "'"};
  }
  return static_cast<int>(*k);
}

fs::path output_path(const fs::path& out_dir, const std::string& requested, bool allow_any) {
  const fs::path p(requested);
  if (!allow_any) {
    if (p.is_absolute()) {
      throw std::invalid_argument("output path '" + requested +
                                  "' is absolute; outputs go under --out (use --allow-any-path to permit)");
    }
    for (const auto& part : p) {
      if (part == "..") {
        throw std::invalid_argument("output path '" + requested +
                                    "' leaves the output folder with '..' (use --allow-any-path to permit)");
      }
    }
  }
  return p.is_absolute() ? p : out_dir / p;
}

void write_file_atomically(const fs::path& file, const std::string& text) {
  // Temporary file, fsync, rename, fsync of the folder (support/checkpoint_bytes.h).
  write_file_durably(file, text);
}

}  // namespace sixmat::cli
