#include "state_file.h"

#include <charconv>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>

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

StartState read_state_file(const std::string& file, const std::string& entity, int n,
                           const std::string& named_at) {
  std::error_code ec;
  const std::uintmax_t bytes = std::filesystem::file_size(file, ec);
  std::ifstream in(file, std::ios::binary);
  if (ec || !in) throw InputError({named_at + ": cannot open the state file '" + shown(file) + "'"});
  if (bytes > kMaxStateFileBytes) {
    throw InputError({file + ": " + std::to_string(bytes) + " bytes; a state file is at most " +
                      std::to_string(kMaxStateFileBytes) + " (it is refused unread)"});
  }
  ErrorList errors;
  auto at = [&](long long line) { return file + ":" + std::to_string(line); };
  StartState s;
  s.p.setZero(3, n);
  s.v.setZero(3, n);
  s.m.setZero(3, n);
  int found = 0;  // rows of the entity so far
  long long line_no = 0, last_row_line = 0;
  std::set<std::string> others;  // names of the entities in the file, for a missing one
  std::string line;
  while (std::getline(in, line)) {
    ++line_no;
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
    if (fields[1] != entity) {
      if (others.size() < 20) others.insert(fields[1]);
      continue;
    }
    double values[9];
    bool ok = true;
    for (int k = 0; k < 9 && ok; ++k) {
      if (!real(fields[3 + k], values[k]) || !std::isfinite(values[k])) {
        errors.add_plain(at(line_no) + ": '" + kColumn[3 + k] + "' must be a finite number, not '" +
                         shown(fields[3 + k]) + "'");
        ok = false;
      }
    }
    if (!ok) continue;
    if (local != found) {
      errors.add_plain(at(line_no) + ": entity '" + entity + "' row with local " + std::to_string(local) +
                       ", expected " + std::to_string(found) + " (its rows are its particles 0 .. " +
                       std::to_string(n - 1) + " in order)");
      break;
    }
    if (found >= n) {
      errors.add_plain(at(line_no) + ": entity '" + entity + "' has " + std::to_string(n) +
                       " particles; the file holds more rows of it");
      break;
    }
    for (int a = 0; a < 3; ++a) {
      s.p(a, found) = values[a];
      s.v(a, found) = values[3 + a];
      s.m(a, found) = values[6 + a];
    }
    ++found;
    last_row_line = line_no;
  }
  if (in.bad()) errors.add_plain(file + ": read error");
  if (errors.empty() && line_no == 0) errors.add_plain(file + ": empty; expected a --dump-state file");
  if (errors.empty() && found == 0) {
    std::string list;
    for (const std::string& o : others) list += (list.empty() ? "" : ", ") + shown(o);
    errors.add_plain(file + ": no rows of entity '" + entity + "' (entities in the file: " +
                     (list.empty() ? "none" : list) + ")");
  } else if (errors.empty() && found < n) {
    errors.add_plain(at(last_row_line) + ": the file holds " + std::to_string(found) + " rows of entity '" +
                     entity + "'; it has " + std::to_string(n) + " particles");
  }
  errors.throw_if_any();
  return s;
}

}  // namespace sixmat
