#include "state_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <set>
#include <sstream>

#include "bounded_read.h"
#include "error_list.h"
#include "toml_values.h"

namespace sixmat {

namespace {

constexpr const char* kHeader = "index,entity,local,x,y,z,vx,vy,vz,mx,my,mz";
constexpr int kFields = 12;

bool whole(const std::string& s, long long& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

bool real(const std::string& s, double& out) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  return ec == std::errc() && end == s.data() + s.size() && !s.empty();
}

const char* kColumn[kFields] = {"index", "entity", "local", "x", "y", "z", "vx", "vy", "vz", "mx", "my", "mz"};

}  // namespace

StateFile read_state_rows(const std::string& file, const std::set<std::string>& entities, const std::string& named_at) {
  StateFile out;
  out.file = file;
  std::string text;
  try {
    // Regular files only, size first: a FIFO or a device is refused before it can block the load.
    text = read_bounded_file(file, kMaxStateFileBytes, "the state file");
  } catch (const FileReadError& e) {
    if (e.too_large()) {
      out.errors.push_back(file + ": " + std::to_string(e.size()) + " bytes; a state file is at most " +
                           std::to_string(kMaxStateFileBytes) + " (it is refused unread)");
    } else {
      // The reader's reason without the file's name, which the message gives once:
      // "(No such file or directory)", "(cannot read the state file: it is a pipe ...)".
      std::string why = e.what();
      if (why.rfind(file + ": ", 0) == 0) why = why.substr(file.size() + 2);
      const std::string opening = "cannot open the state file (";
      if (why.rfind(opening, 0) == 0 && why.back() == ')') why = why.substr(opening.size(), why.size() - opening.size() - 1);
      why = why.empty() ? "" : " (" + why + ")";
      out.errors.push_back(named_at + ": cannot open the state file '" + shown(file) + "'" + why);
    }
    return out;
  }
  ErrorList errors;
  auto at = [&](long long line) { return file + ":" + std::to_string(line); };
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    ++out.lines;
    const long long line_no = out.lines;
    if (line.size() > kMaxStateLineBytes) {
      errors.add_plain(at(line_no) + ": a line of more than " + std::to_string(kMaxStateLineBytes) +
                       " bytes; this is not a --dump-state file");
      break;
    }
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line_no == 1) {
      if (line != kHeader) {
        errors.add_plain(at(1) + ": expected the header '" + kHeader + "' of a --dump-state file, not '" +
                         shown(line) + "'");
        break;
      }
      continue;
    }
    if (line.empty()) continue;
    std::string fields[kFields];
    int count = 0;
    std::size_t from = 0;
    for (;;) {
      const std::size_t comma = line.find(',', from);
      if (count < kFields) fields[count] = line.substr(from, comma == std::string::npos ? std::string::npos : comma - from);
      ++count;
      if (comma == std::string::npos) break;
      from = comma + 1;
    }
    if (count != kFields) {
      errors.add_plain(at(line_no) + ": " + std::to_string(count) + " fields; a row has " + std::to_string(kFields));
      continue;
    }
    long long index = 0, local = 0;
    if (!whole(fields[0], index) || index < 0) {
      errors.add_plain(at(line_no) + ": 'index' must be a whole number, not '" + shown(fields[0]) + "'");
      continue;
    }
    if (!whole(fields[2], local) || local < 0) {
      errors.add_plain(at(line_no) + ": 'local' must be a whole number, not '" + shown(fields[2]) + "'");
      continue;
    }
    if (!entities.count(fields[1])) {
      if (out.others.size() < 20) out.others.insert(fields[1]);
      continue;
    }
    StateFile::Row row;
    row.line = line_no;
    row.local = local;
    bool ok = true;
    for (int k = 0; k < 9 && ok; ++k) {
      if (!real(fields[3 + k], row.values[k]) || !std::isfinite(row.values[k])) {
        errors.add_plain(at(line_no) + ": '" + kColumn[3 + k] + "' must be a finite number, not '" +
                         shown(fields[3 + k]) + "'");
        ok = false;
      }
    }
    if (ok) out.rows[fields[1]].push_back(row);
  }
  try {
    errors.throw_if_any();
  } catch (const InputError& e) {
    out.errors = e.messages();
  }
  return out;
}

StartState state_of(const StateFile& f, const std::string& entity, int n) {
  if (!f.errors.empty()) throw InputError(f.errors);
  const std::string& file = f.file;
  auto at = [&](long long line) { return file + ":" + std::to_string(line); };
  if (f.lines == 0) throw InputError({file + ": empty; expected a --dump-state file"});
  const auto it = f.rows.find(entity);
  if (it == f.rows.end() || it->second.empty()) {
    std::string list;
    std::set<std::string> names = f.others;
    for (const auto& [name, rows] : f.rows) {
      if (!rows.empty() && names.size() < 20) names.insert(name);
    }
    for (const std::string& o : names) list += (list.empty() ? "" : ", ") + shown(o);
    throw InputError({file + ": no rows of entity '" + entity + "' (entities in the file: " +
                      (list.empty() ? "none" : list) + ")"});
  }
  StartState s;
  s.p.setZero(3, n);
  s.v.setZero(3, n);
  s.m.setZero(3, n);
  int found = 0;
  for (const StateFile::Row& row : it->second) {
    if (row.local != found) {
      throw InputError({at(row.line) + ": entity '" + entity + "' row with local " + std::to_string(row.local) +
                        ", expected " + std::to_string(found) + " (its rows are its particles 0 .. " +
                        std::to_string(n - 1) + " in order)"});
    }
    if (found >= n) {
      throw InputError({at(row.line) + ": entity '" + entity + "' has " + std::to_string(n) +
                        " particles; the file holds more rows of it"});
    }
    for (int a = 0; a < 3; ++a) {
      s.p(a, found) = row.values[a];
      s.v(a, found) = row.values[3 + a];
      s.m(a, found) = row.values[6 + a];
    }
    ++found;
  }
  if (found < n) {
    throw InputError({at(it->second.back().line) + ": the file holds " + std::to_string(found) + " rows of entity '" +
                      entity + "'; it has " + std::to_string(n) + " particles"});
  }
  return s;
}

StartState read_state_file(const std::string& file, const std::string& entity, int n,
                           const std::string& named_at) {
  return state_of(read_state_rows(file, {entity}, named_at), entity, n);
}

}  // namespace sixmat
