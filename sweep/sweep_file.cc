// Reading a sweep file: every unknown key, wrong type and bad value is an
// error file:line:col, all of them reported at once (as for world files).
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "bounded_read.h"
#include "sixmat/errors.h"
#include "sweep_spec.h"
#include "thread_count.h"
#include "override_text.h"

namespace sixmat::sweep {

namespace {

constexpr std::size_t kMaxFileBytes = 1 << 20;  // a sweep file is a page or two

class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  std::string place(const toml::source_region& r) const {
    return file_ + ":" + std::to_string(r.begin.line) + ":" + std::to_string(r.begin.column);
  }
  std::string place(const toml::node& n) const { return place(n.source()); }
  void error(const std::string& at, const std::string& message) { errors_.push_back(at + ": " + message); }
  void error(const toml::node& n, const std::string& message) { error(place(n), message); }

  void reject_unknown(const toml::table& t, std::initializer_list<const char*> known, const std::string& where) {
    for (auto&& [key, value] : t) {
      bool ok = false;
      for (const char* k : known) ok = ok || key.str() == k;
      if (ok) continue;
      std::string list;
      for (const char* k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      error(place(key.source()), "unknown key '" + std::string(key.str()) + "' in " + where + " (known keys: " + list + ")");
    }
  }

  std::optional<std::string> string(const toml::node& n, const std::string& key) {
    if (auto s = n.as_string()) return s->get();
    error(n, "'" + key + "' must be a string");
    return std::nullopt;
  }
  std::optional<bool> boolean(const toml::node& n, const std::string& key) {
    if (auto b = n.as_boolean()) return b->get();
    error(n, "'" + key + "' must be true or false");
    return std::nullopt;
  }
  std::optional<double> number(const toml::node& n, const std::string& key, double lo, double hi) {
    double x = 0;
    if (auto i = n.as_integer()) x = static_cast<double>(i->get());
    else if (auto f = n.as_floating_point()) x = f->get();
    else {
      error(n, "'" + key + "' must be a number");
      return std::nullopt;
    }
    if (!std::isfinite(x) || x < lo || x > hi) {
      char buf[128];
      std::snprintf(buf, sizeof buf, "'%s' = %g is out of range (%g to %g)", key.c_str(), x, lo, hi);
      error(n, buf);
      return std::nullopt;
    }
    return x;
  }
  std::optional<long long> integer(const toml::node& n, const std::string& key, long long lo, long long hi) {
    auto i = n.as_integer();
    if (!i) {
      error(n, "'" + key + "' must be a whole number");
      return std::nullopt;
    }
    if (i->get() < lo || i->get() > hi) {
      error(n, "'" + key + "' = " + std::to_string(i->get()) + " is out of range (" + std::to_string(lo) + " to " +
                   std::to_string(hi) + ")");
      return std::nullopt;
    }
    return i->get();
  }

  const std::string& file() const { return file_; }
  void throw_if_any() const {
    if (!errors_.empty()) throw InputError(errors_);
  }

 private:
  std::string file_;
  std::vector<std::string> errors_;
};

// A world key path: simulation.x, output.x, entity.<name>.x..., terrain.<name>.x...
bool plausible_key(const std::string& key) {
  for (const char* top : {"simulation.", "output.", "entity.", "terrain."}) {
    if (key.rfind(top, 0) == 0 && key.size() > std::string(top).size()) return true;
  }
  return false;
}

// range = [from, to, step]: from + k step for k = 0, 1, ... while not past
// `to` (with a margin of 1e-9 steps for rounding), each rounded to 12
// significant digits so that 0.005 + 2 * 0.005 is written 0.015. Whole
// numbers throughout give whole numbers.
void read_range(Reader& in, const toml::node& n, Vary& v) {
  const toml::array* a = n.as_array();
  if (!a || a->size() != 3) {
    in.error(n, "'range' must be [from, to, step]");
    return;
  }
  const bool whole = a->get(0)->is_integer() && a->get(1)->is_integer() && a->get(2)->is_integer();
  auto from = in.number(*a->get(0), "range[0]", -1e15, 1e15);
  auto to = in.number(*a->get(1), "range[1]", -1e15, 1e15);
  auto step = in.number(*a->get(2), "range[2]", -1e15, 1e15);
  if (!from || !to || !step) return;
  if (*step == 0.0 || (*to - *from) / *step < -1e-9) {
    in.error(*a->get(2), "the step of 'range' must be non-zero and lead from 'from' to 'to'");
    return;
  }
  const double count = std::floor((*to - *from) / *step + 1e-9) + 1.0;
  if (count > static_cast<double>(kMaxRuns)) {
    in.error(n, "'range' makes more than " + std::to_string(kMaxRuns) + " values");
    return;
  }
  Vary::Steps s;
  s.whole = whole;
  if (whole) {
    s.from_whole = a->get(0)->as_integer()->get();
    s.step_whole = a->get(2)->as_integer()->get();
  }
  s.from = *from;
  s.step = *step;
  s.count = static_cast<long long>(count);
  v.steps = s;
}

void read_vary(Reader& in, const toml::table& t, SweepSpec& spec) {
  Vary v;
  v.place = in.place(t);
  in.reject_unknown(t, {"key", "values", "range", "seeds"}, "[[vary]]");
  if (auto n = t.get("key")) {
    if (auto s = in.string(*n, "key")) {
      v.key = *s;
      if (!plausible_key(*s)) {
        in.error(*n, "'key' must be a path into the world: simulation.<key>, output.<key>, entity.<name>.<key> or "
                     "terrain.<name or index>.<key>, not '" + *s + "'");
      }
    }
  } else {
    in.error(v.place, "[[vary]] needs a 'key'");
  }
  int sources = 0;
  if (auto n = t.get("values")) {
    ++sources;
    const toml::array* a = n->as_array();
    if (!a || a->empty()) {
      in.error(*n, "'values' must be a non-empty array");
    } else {
      for (const toml::node& x : *a) v.values.push_back(toml_text(x));
    }
  }
  if (auto n = t.get("range")) {
    ++sources;
    read_range(in, *n, v);
  }
  if (auto n = t.get("seeds")) {
    ++sources;
    if (auto count = in.integer(*n, "seeds", 1, kMaxRuns)) {
      Vary::Steps s;
      s.from_whole = 1;
      s.count = *count;
      v.steps = s;
    }
  }
  if (sources != 1) in.error(v.place, "[[vary]] needs exactly one of 'values', 'range' or 'seeds'");
  spec.vary.push_back(std::move(v));
}

void read_sweep_table(Reader& in, const toml::table& t, const std::filesystem::path& folder, SweepSpec& spec) {
  in.reject_unknown(t, {"world", "combine", "set", "steps", "duration", "threads"}, "[sweep]");
  if (auto n = t.get("world")) {
    if (auto s = in.string(*n, "world")) {
      const std::filesystem::path p(*s);
      spec.world = p.is_absolute() ? p : folder / p;
      spec.world_place = in.place(*n);
    }
  } else {
    in.error(in.place(t), "[sweep] needs 'world', the base world file");
  }
  if (auto n = t.get("combine")) {
    if (auto s = in.string(*n, "combine")) {
      if (*s == "zip") spec.zip = true;
      else if (*s != "product") in.error(*n, "'combine' must be \"product\" or \"zip\", not \"" + *s + "\"");
    }
  }
  if (auto n = t.get("set")) {
    if (const toml::table* s = n->as_table()) {
      // In the order written (a table iterates its keys sorted): a later key wins.
      std::vector<std::pair<std::pair<int, int>, std::pair<std::string, std::string>>> keys;
      for (auto&& [key, value] : *s) {
        if (!plausible_key(std::string(key.str()))) {
          in.error(in.place(key.source()), "'set' keys are paths into the world: simulation.<key>, output.<key>, "
                                           "entity.<name>.<key> or terrain.<name or index>.<key>, not '" +
                                               std::string(key.str()) + "'");
          continue;
        }
        const auto& at = key.source().begin;
        keys.push_back({{static_cast<int>(at.line), static_cast<int>(at.column)}, {std::string(key.str()), toml_text(value)}});
      }
      std::stable_sort(keys.begin(), keys.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
      for (auto& k : keys) spec.set.push_back(std::move(k.second));
    } else {
      in.error(*n, "'set' must be a table of world keys: set = { \"simulation.steps\" = 2000 }");
    }
  }
  if (auto n = t.get("steps")) spec.steps = in.integer(*n, "steps", 0, 1'000'000'000'000LL);
  if (auto n = t.get("duration")) spec.duration = in.number(*n, "duration", 1e-12, 1e12);
  if (spec.steps && spec.duration) in.error(*t.get("duration"), "give 'steps' or 'duration', not both");
  if (auto n = t.get("threads")) {
    if (auto x = in.integer(*n, "threads", std::numeric_limits<long long>::min(), std::numeric_limits<long long>::max())) {
      const std::string problem = thread_count_problem(*x);
      if (problem.empty()) spec.threads = static_cast<int>(*x);
      else in.error(*n, problem);
    }
  }
}

void read_record(Reader& in, const toml::table& t, SweepSpec& spec) {
  in.reject_unknown(t, {"progress", "displacement", "metrics", "wall_time", "left_terrain", "every"}, "[record]");
  for (auto [key, flag] : {std::pair{"progress", &spec.progress}, std::pair{"displacement", &spec.displacement},
                           std::pair{"metrics", &spec.metrics}, std::pair{"wall_time", &spec.wall_time}}) {
    if (auto n = t.get(key)) {
      if (auto b = in.boolean(*n, key)) *flag = *b;
    }
  }
  if (auto n = t.get("left_terrain")) {
    if (auto x = in.number(*n, "left_terrain", 0.0, 1e9)) spec.left_terrain = *x;
  }
  if (auto n = t.get("every")) {
    if (auto x = in.integer(*n, "every", 1, 1'000'000'000)) spec.every = *x;
  }
}

void read_plot(Reader& in, const toml::table& t, SweepSpec& spec) {
  PlotSpec p;
  p.place = in.place(t);
  in.reject_unknown(t, {"x", "y", "series", "file", "title", "x_label", "y_label"}, "[[plot]]");
  for (auto [key, field] : {std::pair{"x", &p.x}, std::pair{"y", &p.y}, std::pair{"series", &p.series},
                            std::pair{"file", &p.file}, std::pair{"title", &p.title},
                            std::pair{"x_label", &p.x_label}, std::pair{"y_label", &p.y_label}}) {
    if (auto n = t.get(key)) {
      if (auto s = in.string(*n, key)) *field = *s;
    }
  }
  p.file_place = t.get("file") ? in.place(*t.get("file")) : p.place;
  if (p.x.empty() || p.y.empty() || p.file.empty()) in.error(p.place, "[[plot]] needs 'x', 'y' and 'file'");
  spec.plots.push_back(std::move(p));
}

void read_share(Reader& in, const toml::table& t, SweepSpec& spec) {
  ShareSpec s;
  s.place = in.place(t);
  in.reject_unknown(t, {"name", "column", "above", "below"}, "[[share]]");
  if (auto n = t.get("name")) s.name = in.string(*n, "name").value_or("");
  if (auto n = t.get("column")) s.column = in.string(*n, "column").value_or("");
  if (auto n = t.get("above")) s.above = in.number(*n, "above", -1e300, 1e300);
  if (auto n = t.get("below")) s.below = in.number(*n, "below", -1e300, 1e300);
  if (s.column.empty() || (!s.above && !s.below)) {
    in.error(s.place, "[[share]] needs 'column' and 'above' or 'below'");
  }
  if (s.name.empty()) s.name = s.column;
  spec.shares.push_back(std::move(s));
}

template <class F>
void each_table(Reader& in, const toml::node& n, const char* key, F&& f) {
  const toml::array* a = n.as_array();
  if (!a || !a->is_array_of_tables()) {
    in.error(n, std::string("'") + key + "' must be an array of tables: write [[" + key + "]]");
    return;
  }
  for (const toml::node& t : *a) f(*t.as_table());
}

}  // namespace

std::string Vary::value(long long k) const {
  if (!steps) return values[static_cast<std::size_t>(k)];
  if (steps->whole) return std::to_string(steps->from_whole + k * steps->step_whole);
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.12g", steps->from + static_cast<double>(k) * steps->step);
  return float_text(std::strtod(buf, nullptr));
}

long long run_count(const SweepSpec& spec) {
  if (spec.vary.empty()) return 1;
  long long n = spec.zip ? spec.vary[0].count() : 1;
  for (const Vary& v : spec.vary) {
    const long long k = v.count();
    if (spec.zip) continue;
    if (k == 0) return 0;
    if (n > kMaxRuns / k) return kMaxRuns + 1;
    n *= k;
  }
  return n;
}

SweepSpec read_sweep_text(const std::string& text, const std::string& name, const std::filesystem::path& folder) {
  SweepSpec spec;
  spec.file = name;
  Reader in(name);
  toml::table root;
  try {
    root = toml::parse(text, name);
  } catch (const toml::parse_error& e) {
    throw InputError({in.place(e.source()) + ": malformed TOML: " + std::string(e.description())});
  }
  in.reject_unknown(root, {"sweep", "vary", "record", "output", "plot", "share"}, "the sweep file");
  if (const toml::table* t = root["sweep"].as_table()) {
    read_sweep_table(in, *t, folder, spec);
  } else {
    in.error(name + ":1:1", "the sweep file needs a [sweep] table naming the base 'world'");
  }
  if (auto n = root.get("vary")) each_table(in, *n, "vary", [&](const toml::table& t) { read_vary(in, t, spec); });
  if (auto n = root.get("record")) {
    if (const toml::table* t = n->as_table()) read_record(in, *t, spec);
    else in.error(*n, "'record' must be a table: write [record]");
  }
  if (auto n = root.get("output")) {
    if (const toml::table* t = n->as_table()) {
      in.reject_unknown(*t, {"table"}, "[output]");
      if (auto tn = t->get("table")) {
        spec.table = in.string(*tn, "table").value_or("");
        spec.table_place = in.place(*tn);
      }
    } else {
      in.error(*n, "'output' must be a table: write [output]");
    }
  }
  if (spec.table.empty()) spec.table = std::filesystem::path(name).stem().string() + ".csv";
  if (spec.table_place.empty()) spec.table_place = name + ":1:1";
  if (auto n = root.get("plot")) each_table(in, *n, "plot", [&](const toml::table& t) { read_plot(in, t, spec); });
  if (auto n = root.get("share")) each_table(in, *n, "share", [&](const toml::table& t) { read_share(in, t, spec); });
  for (std::size_t a = 0; a < spec.vary.size(); ++a) {
    for (std::size_t b = 0; b < a; ++b) {
      if (!spec.vary[a].key.empty() && spec.vary[a].key == spec.vary[b].key) {
        in.error(spec.vary[a].place, "key '" + spec.vary[a].key + "' is varied twice (first at " + spec.vary[b].place + ")");
      }
    }
    if (spec.zip && spec.vary[a].count() != spec.vary[0].count()) {
      in.error(spec.vary[a].place, "combine = \"zip\" needs lists of one length: this one has " +
                                       std::to_string(spec.vary[a].count()) + " values, the first " +
                                       std::to_string(spec.vary[0].count()));
    }
  }
  if (run_count(spec) > kMaxRuns) {
    in.error(name + ":1:1", "the sweep makes more than " + std::to_string(kMaxRuns) + " runs");
  }
  in.throw_if_any();
  return spec;
}

SweepSpec read_sweep_file(const std::filesystem::path& file) {
  std::string text;
  try {
    // Regular files only, size first: a FIFO or a device is refused before it can block.
    text = read_bounded_file(file, kMaxFileBytes, "the sweep file");
  } catch (const FileReadError& e) {
    if (e.too_large()) {
      throw InputError({file.string() + ":1:1: more than " + std::to_string(kMaxFileBytes) + " bytes; not a sweep file"});
    }
    throw InputError({e.what()});
  }
  SweepSpec spec = read_sweep_text(text, file.string(), file.parent_path());
  // At the sweep file's key, rather than later in the first run's load.
  if (::access(spec.world.c_str(), R_OK) != 0) {
    const std::string why = std::strerror(errno);
    throw InputError({spec.world_place + ": 'world': cannot open the world file " + spec.world.string() + " (" + why +
                      ")"});
  }
  return spec;
}

std::vector<std::string> run_values(const SweepSpec& spec, long long run) {
  std::vector<std::string> values(spec.vary.size());
  long long rest = run;
  for (std::size_t k = spec.vary.size(); k-- > 0;) {
    const Vary& v = spec.vary[k];
    const long long size = v.count();
    values[k] = v.value(spec.zip ? run : rest % size);
    if (!spec.zip) rest /= size;
  }
  return values;
}

Overrides run_overrides(const SweepSpec& spec, const Overrides& extra, const std::vector<std::string>& values) {
  Overrides out = spec.set;
  if (spec.steps) out.emplace_back("simulation.steps", std::to_string(*spec.steps));
  out.insert(out.end(), extra.begin(), extra.end());
  for (std::size_t k = 0; k < spec.vary.size(); ++k) out.emplace_back(spec.vary[k].key, values[k]);
  return out;
}

}  // namespace sixmat::sweep
