#include "plugin_checks.h"

#include <dlfcn.h>
#include <link.h>
#include <sys/uio.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <set>
#include <stdexcept>
#include <vector>

#include "plugin_errors.h"
#include "toml_values.h"

namespace sixmat {

namespace {

// Copies what is readable of [src, src + n) to dst; returns the bytes copied
// (fewer than n where the readable memory ends). The kernel does the reading
// (process_vm_readv on ourselves), so an unmapped page is EFAULT; where that
// call is not allowed, a pipe does the same (write() fails with EFAULT).
std::size_t copy_readable(void* dst, const void* src, std::size_t n) {
  if (!src || n == 0) return 0;
  iovec local{dst, n};
  iovec remote{const_cast<void*>(src), n};
  const ssize_t got = ::process_vm_readv(::getpid(), &local, 1, &remote, 1, 0);
  if (got >= 0) return static_cast<std::size_t>(got);
  if (errno == EFAULT) return 0;
  int fds[2];
  if (::pipe(fds) != 0) return 0;
  std::size_t done = 0;
  auto* out = static_cast<char*>(dst);
  const auto* in = static_cast<const char*>(src);
  while (done < n) {
    const std::size_t chunk = std::min<std::size_t>(n - done, 512);
    const ssize_t w = ::write(fds[1], in + done, chunk);
    if (w <= 0) break;
    if (::read(fds[0], out + done, static_cast<std::size_t>(w)) != w) break;
    done += static_cast<std::size_t>(w);
  }
  ::close(fds[0]);
  ::close(fds[1]);
  return done;
}

bool copy_all(void* dst, const void* src, std::size_t n) { return copy_readable(dst, src, n) == n; }

class Checker {
 public:
  Checker(const std::filesystem::path& file, const void* base) : file_(file.string()), base_(base) {}

  [[noreturn]] void refuse(const std::string& why) const { throw std::invalid_argument(file_ + ": " + why); }

  bool text(const char* p, std::size_t max, std::string& out, std::string& why) const {
    return read_plugin_text(p, max, out, why);
  }

  std::string required_text(const char* p, std::size_t max, const std::string& what) const {
    std::string out, why;
    if (!text(p, max, out, why)) refuse(what + " " + why);
    return out;
  }

  // Null is allowed (an empty text); anything else must be readable text.
  void optional_text(const char* p, std::size_t max, const std::string& what) const {
    if (p) required_text(p, max, what);
  }

  // A function of this library (its code, not a stray address).
  bool in_library(const void* p) const {
    Dl_info info{};
    return p && ::dladdr(p, &info) != 0 && info.dli_fbase == base_;
  }

 private:
  std::string file_;
  const void* base_;
};

// A key or name of the descriptor: [a-z0-9_]+, at most 64 (as plugin names).
bool is_key(const std::string& s) {
  if (s.empty() || s.size() > 64) return false;
  for (char ch : s) {
    if (!((ch >= 'a' && ch <= 'z') || (ch >= '0' && ch <= '9') || ch == '_')) return false;
  }
  return true;
}

// The size the dynamic symbol starting exactly at p declares, or 0 when
// no exported symbol starts there (local objects are not in .dynsym).
std::size_t symbol_size_at(const void* p) {
  Dl_info info{};
  void* extra = nullptr;
  if (::dladdr1(p, &info, &extra, RTLD_DL_SYMENT) == 0 || !extra) return 0;
  const auto* sym = static_cast<const ElfW(Sym)*>(extra);
  return info.dli_saddr == p ? static_cast<std::size_t>(sym->st_size) : 0;
}

void check_param(const Checker& c, const ParamSpec& s, std::uint32_t k, std::set<std::string>& keys) {
  const std::string where = "parameter " + std::to_string(k);
  std::string key, why;
  if (!s.key) c.refuse(where + " has no key");
  if (!c.text(s.key, 64, key, why)) c.refuse(where + "'s key " + why);
  if (!is_key(key)) c.refuse(where + " has the malformed key '" + key + "' (keys are [a-z0-9_]+)");
  if (!keys.insert(key).second) c.refuse(where + " has the repeated key '" + key + "'");
  for (const char* reserved : {"name", "plugin", "position", "yaw", "replicate"}) {
    if (key == reserved) c.refuse(where + " declares '" + key + "', a key the world file itself defines");
  }
  const std::string named = where + " ('" + key + "')";
  if (static_cast<std::uint32_t>(s.type) > static_cast<std::uint32_t>(ParamType::List)) {
    c.refuse(named + " has the unknown type " + std::to_string(static_cast<std::uint32_t>(s.type)));
  }
  const std::string range = "[" + shortest_text(s.min) + ", " + shortest_text(s.max) + "]";
  if (std::isnan(s.min) || std::isnan(s.max) || s.min > s.max) c.refuse(named + " has the range " + range);
  if ((s.type == ParamType::Number || s.type == ParamType::Integer || s.type == ParamType::Boolean) &&
      !std::isfinite(s.default_number)) {
    c.refuse(named + " has a default that is not a finite number");
  }
  // A default is a value like any other: a world that leaves the key out
  // must not get what the same world writing it would be refused.
  const std::string def = shortest_text(s.default_number);
  const bool numeric = s.type == ParamType::Number || s.type == ParamType::Integer;
  if (numeric && (s.default_number < s.min || s.default_number > s.max)) {
    c.refuse(named + " has the default " + def + ", outside its range " + range);
  }
  if (s.type == ParamType::Integer && std::floor(s.default_number) != s.default_number) {
    c.refuse(named + " has the default " + def + ", which is not a whole number");
  }
  if (s.type == ParamType::Boolean && s.default_number != 0.0 && s.default_number != 1.0) {
    c.refuse(named + " has the default " + def + ", neither 0 (false) nor 1 (true)");
  }
  c.optional_text(s.default_string, kMaxPluginText, named + "'s default string");
  c.optional_text(s.choices, kMaxPluginText, named + "'s choices");
  c.optional_text(s.unit, 64, named + "'s unit");
  c.optional_text(s.help, kMaxPluginText, named + "'s help");
  if (s.type == ParamType::List) {
    if (s.list_length > kMaxPluginListLength) {
      c.refuse(named + " is a list of " + std::to_string(s.list_length) + " numbers; at most " +
               std::to_string(kMaxPluginListLength));
    }
    if (s.list_length > 0) {
      if (!s.default_list) c.refuse(named + " is a list without a default");
      std::vector<double> list(s.list_length);
      if (!copy_all(list.data(), s.default_list, list.size() * sizeof(double))) {
        c.refuse(named + "'s default list points to memory that cannot be read");
      }
      for (std::size_t k = 0; k < list.size(); ++k) {
        if (!(list[k] >= s.min && list[k] <= s.max)) {
          c.refuse(named + " has the default element " + std::to_string(k) + " = " + shortest_text(list[k]) +
                   ", outside its range " + range);
        }
      }
    }
  }
}

}  // namespace

bool read_plugin_bytes(const char* p, std::size_t max, std::string& out, std::string& why) {
  if (!p) {
    why = "is a null pointer";
    return false;
  }
  out.clear();
  char buf[64];
  for (;;) {
    const std::size_t want = std::min(sizeof buf, max + 1 - out.size());
    const std::size_t got = copy_readable(buf, p + out.size(), want);
    if (got == 0) {
      why = "points to memory that cannot be read";
      return false;
    }
    const void* nul = std::memchr(buf, '\0', got);
    const std::size_t len = nul ? static_cast<std::size_t>(static_cast<const char*>(nul) - buf) : got;
    out.append(buf, len);
    if (nul) break;
    if (out.size() > max) {
      why = "is longer than " + std::to_string(max) + " bytes";
      return false;
    }
  }
  return true;
}

bool read_plugin_text(const char* p, std::size_t max, std::string& out, std::string& why) {
  if (!read_plugin_bytes(p, max, out, why)) return false;
  if (!is_printable_text(out, max)) {
    why = "holds a control character or is not valid UTF-8";
    return false;
  }
  return true;
}

bool is_printable_text(const std::string& text, std::size_t max) {
  if (text.size() > max) return false;
  // Valid UTF-8 without C0 or C1 controls or DEL: no byte of it can start a
  // terminal's escape sequence (ESC, or a lone 0x9b read as CSI).
  for (std::size_t k = 0; k < text.size();) {
    const auto u = static_cast<unsigned char>(text[k]);
    if (u < 0x80) {
      if (u < 0x20 || u == 0x7f) return false;
      ++k;
      continue;
    }
    const int extra = u >= 0xf5 ? -1 : u >= 0xf0 ? 3 : u >= 0xe0 ? 2 : u >= 0xc2 ? 1 : -1;
    if (extra < 0 || k + static_cast<std::size_t>(extra) >= text.size()) return false;
    std::uint32_t cp = u & (0x3f >> extra);
    for (int j = 1; j <= extra; ++j) {
      const auto c = static_cast<unsigned char>(text[k + j]);
      if ((c & 0xc0) != 0x80) return false;
      cp = (cp << 6) | (c & 0x3f);
    }
    const std::uint32_t least[4] = {0, 0x80, 0x800, 0x10000};
    if (cp < least[extra] || cp > 0x10ffff || (cp >= 0xd800 && cp <= 0xdfff)) return false;
    if (cp >= 0x80 && cp <= 0x9f) return false;  // C1 controls
    k += static_cast<std::size_t>(extra) + 1;
  }
  return true;
}

const PluginDescriptor* checked_descriptor(const void* symbol, const std::filesystem::path& file,
                                           const std::string& expected_name) {
  Dl_info info{};
  if (!symbol || ::dladdr(symbol, &info) == 0) {
    throw std::invalid_argument(file.string() + ": its descriptor symbol lies outside any loaded library");
  }
  const Checker c(file, info.dli_fbase);
  // The exported symbol holds a pointer to the descriptor (SIXMAT_EXPORT_PLUGIN).
  if (const std::size_t size = symbol_size_at(symbol); size != 0 && size < sizeof(void*)) {
    c.refuse("the exported sixmat_plugin_descriptor is a " + std::to_string(size) +
             "-byte object, not the pointer SIXMAT_EXPORT_PLUGIN exports");
  }
  const void* target = nullptr;
  if (!copy_all(&target, symbol, sizeof target)) c.refuse("its descriptor symbol cannot be read");
  if (!target) c.refuse("its descriptor pointer is null (export a descriptor with SIXMAT_EXPORT_PLUGIN)");
  if (const std::size_t size = symbol_size_at(target); size != 0 && size < sizeof(PluginDescriptor)) {
    c.refuse("its descriptor is a " + std::to_string(size) + "-byte object; a descriptor has " +
             std::to_string(sizeof(PluginDescriptor)) + " bytes");
  }
  // Only the first two fields are read before they are checked: their layout
  // is the one thing every API version shares.
  std::uint32_t head[2] = {0, 0};
  if (!copy_all(head, target, sizeof head)) c.refuse("its descriptor points to memory that cannot be read");
  if (head[0] != kPluginApiVersion) {
    c.refuse("plugin API version " + std::to_string(head[0]) + ", but this sixmat needs version " +
             std::to_string(kPluginApiVersion) + "; rebuild the plugin against this sixmat's headers");
  }
  if (head[1] != sizeof(PluginDescriptor)) {
    c.refuse("descriptor size " + std::to_string(head[1]) + " bytes, but this sixmat (API version " +
             std::to_string(kPluginApiVersion) + ") expects " + std::to_string(sizeof(PluginDescriptor)));
  }
  PluginDescriptor d;
  if (!copy_all(&d, target, sizeof d)) c.refuse("its descriptor runs into memory that cannot be read");
  {
    std::string name, why;
    if (!c.text(d.name, 64, name, why)) c.refuse("its descriptor's name " + why);
    if (name != expected_name) {
      c.refuse("declares the name '" + name + "', but the file is named for '" + expected_name + "'");
    }
  }
  c.optional_text(d.version, 64, "its version");
  const bool entity = d.kind == PluginKind::Entity, terrain = d.kind == PluginKind::Terrain;
  const bool entity_ok = entity && d.create_entity && d.destroy_entity;
  const bool terrain_ok = terrain && d.create_terrain && d.destroy_terrain;
  if (!entity_ok && !terrain_ok) c.refuse("descriptor has no kind or lacks its create/destroy functions");
  const void* fns[2] = {entity ? reinterpret_cast<const void*>(d.create_entity)
                               : reinterpret_cast<const void*>(d.create_terrain),
                        entity ? reinterpret_cast<const void*>(d.destroy_entity)
                               : reinterpret_cast<const void*>(d.destroy_terrain)};
  for (const void* f : fns) {
    if (!c.in_library(f)) c.refuse("descriptor's create/destroy functions point outside the plugin's library");
  }
  if (d.param_count > kMaxPluginParams) {
    c.refuse("descriptor declares " + std::to_string(d.param_count) + " parameters; at most " +
             std::to_string(kMaxPluginParams));
  }
  if (d.param_count > 0 && !d.params) c.refuse("descriptor declares parameters but has no table");
  if (d.param_count > 0) {
    if (const std::size_t size = symbol_size_at(d.params);
        size != 0 && size < d.param_count * sizeof(ParamSpec)) {
      c.refuse("descriptor declares " + std::to_string(d.param_count) + " parameters, but its table holds " +
               std::to_string(size / sizeof(ParamSpec)));
    }
    std::vector<ParamSpec> params(d.param_count);
    if (!copy_all(params.data(), d.params, params.size() * sizeof(ParamSpec))) {
      c.refuse("descriptor's table of " + std::to_string(d.param_count) +
               " parameters runs into memory that cannot be read");
    }
    std::set<std::string> keys;
    for (std::uint32_t k = 0; k < d.param_count; ++k) check_param(c, params[k], k, keys);
  }
  return static_cast<const PluginDescriptor*>(target);
}

}  // namespace sixmat
