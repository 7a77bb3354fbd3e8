#include "checkpoint.h"

#include <algorithm>
#include <iterator>
#include <map>

#include "bounded_read.h"
#include "plugin_checks.h"
#include "sixmat/entity_factory.h"

namespace sixmat {

namespace {

// Section tags, in the order they appear (docs/checkpoints.md).
enum Section : std::uint32_t {
  kMeta = 1,
  kWorld = 2,
  kPlugins = 3,
  kState = 4,
  kMethod = 5,
  kOutputs = 6,
};

const char* section_name(std::uint32_t tag) {
  switch (tag) {
    case kMeta: return "meta";
    case kWorld: return "world";
    case kPlugins: return "plugins";
    case kState: return "state";
    case kMethod: return "method";
    case kOutputs: return "outputs";
    default: return "unknown";
  }
}

constexpr std::size_t kMaxName = 4096;
constexpr std::size_t kMaxVersion = 64;
constexpr std::size_t kMaxText = kMaxCheckpointBytes;

// Names and versions end up in messages and summaries: no control characters.
bool printable(std::string_view s) { return is_printable_text(std::string(s), s.size()); }

// A library plugin's name, or "python:ENTITY" for an entity made in-process
// and "formula:ENTITY" for one written as formulas (LoadedPlugin::identity).
bool is_plugin_identity(const std::string& id) {
  for (const char* made : {kInProcessPlugin, "formula"}) {
    const std::string prefix = std::string(made) + ":";
    if (id.compare(0, prefix.size(), prefix) != 0) continue;
    const std::string entity = id.substr(prefix.size());
    return !entity.empty() && printable(entity);
  }
  return is_plugin_name(id);
}

void put_section(ByteWriter& out, std::uint32_t tag, const std::string& body) {
  out.put(tag);
  out.put_string(body);
}

std::uint64_t hash_matrix(const Eigen::Ref<const Eigen::Matrix3Xd>& a, Eigen::Index first, Eigen::Index count,
                          std::uint64_t h) {
  if (count <= 0) return h;
  return fnv1a(a.data() + 3 * first, static_cast<std::size_t>(3 * count) * sizeof(double), h);
}

}  // namespace

std::vector<PluginIdentity> plugin_identities(const WorldDefinition& def) {
  std::map<std::string, const LoadedPlugin*> used;
  for (const auto* list : {&def.entities, &def.terrains}) {
    for (const ComponentDef& c : *list) used.emplace(c.plugin->identity(), c.plugin);
  }
  std::vector<PluginIdentity> out;
  for (const auto& [name, plugin] : used) {
    PluginIdentity id;
    id.name = name;
    id.version = plugin->descriptor().version ? plugin->descriptor().version : "";
    id.api_version = plugin->descriptor().api_version;
    // An entity made in-process has no library: its factory names its code.
    // A library is hashed in pieces, without a copy of it in memory.
    std::uint64_t h = kFnvOffset;
    if (plugin->is_in_process()) {
      const std::string code = plugin->code();
      h = fnv1a(code.data(), code.size(), h);
    } else {
      read_file_chunks(plugin->file(), kMaxCheckpointBytes, "the plugin library",
                       [&](const char* data, std::size_t n) { h = fnv1a(data, n, h); });
    }
    id.library_hash = h;
    out.push_back(std::move(id));
  }
  return out;
}

std::uint64_t rebuilt_state_hash(const World& world) {
  const State& st = world.state;
  std::uint64_t h = hash_matrix(st.p0, 0, st.p0.cols(), kFnvOffset);
  h = fnv1a(st.d.data(), static_cast<std::size_t>(st.d.size()) * sizeof(double), h);
  return hash_matrix(st.p, st.moving, st.size() - st.moving, h);
}

Checkpoint capture_checkpoint(const World& world, const WorldDefinition& def,
                              const std::vector<PluginIdentity>& plugins,
                              std::uint64_t rebuilt_hash) {
  Checkpoint ck;
  ck.sixmat_version = SIXMAT_VERSION;
  ck.world_file = def.file;
  ck.world_text = def.text;
  ck.plugins = plugins;
  ck.step = world.step_count;
  ck.target_step = world.step_count;
  ck.moving = world.moving();
  ck.total = world.size();
  ck.rebuilt_hash = rebuilt_hash;
  ck.p = world.state.p.leftCols(world.moving());
  ck.v = world.state.v.leftCols(world.moving());
  ck.m = world.state.m.leftCols(world.moving());
  ck.method = world.settings.method;
  ck.substeps = world.settings.substeps;
  return ck;
}

std::string encode_checkpoint(const Checkpoint& ck) {
  ByteWriter payload;
  {
    ByteWriter s;
    s.put_string(ck.sixmat_version);
    s.put_string(ck.world_file);
    put_section(payload, kMeta, s.bytes());
  }
  {
    ByteWriter s;
    s.put_string(ck.world_text);
    put_section(payload, kWorld, s.bytes());
  }
  {
    ByteWriter s;
    s.put<std::uint32_t>(static_cast<std::uint32_t>(ck.plugins.size()));
    for (const PluginIdentity& id : ck.plugins) {
      s.put_string(id.name);
      s.put_string(id.version);
      s.put(id.api_version);
      s.put(id.library_hash);
    }
    put_section(payload, kPlugins, s.bytes());
  }
  {
    ByteWriter s;
    s.put(ck.step);
    s.put(ck.target_step);
    s.put(ck.moving);
    s.put(ck.total);
    s.put(ck.rebuilt_hash);
    for (const Eigen::Matrix3Xd* a : {&ck.p, &ck.v, &ck.m}) s.put_doubles(a->data(), a->size());
    put_section(payload, kState, s.bytes());
  }
  {
    ByteWriter s;
    s.put<std::uint32_t>(static_cast<std::uint32_t>(ck.method));
    s.put<std::int32_t>(ck.substeps);
    s.put_doubles(ck.method_state.data(), ck.method_state.size());
    put_section(payload, kMethod, s.bytes());
  }
  {
    ByteWriter s;
    s.put_string(ck.outputs);
    put_section(payload, kOutputs, s.bytes());
  }
  const std::string& body = payload.bytes();
  ByteWriter file;
  file.put_bytes(kCheckpointMagic, sizeof kCheckpointMagic);
  file.put(kCheckpointFormat);
  file.put(kByteOrderMark);
  file.put<std::uint64_t>(body.size());
  file.put<std::uint64_t>(fnv1a(body.data(), body.size()));
  file.bytes() += body;
  return std::move(file.bytes());
}

Checkpoint decode_checkpoint(std::string_view bytes, const std::string& name) {
  auto refuse = [&](const std::string& why) -> CheckpointError {
    return CheckpointError(name + ": " + why);
  };
  if (bytes.size() < sizeof kCheckpointMagic ||
      std::memcmp(bytes.data(), kCheckpointMagic, sizeof kCheckpointMagic) != 0) {
    throw refuse("not a sixmat checkpoint (it does not start with SIXMATCK)");
  }
  if (bytes.size() < kCheckpointHeaderSize) {
    throw refuse("truncated: " + std::to_string(bytes.size()) + " bytes, shorter than the " +
                 std::to_string(kCheckpointHeaderSize) + "-byte header");
  }
  ByteReader header(bytes.substr(0, kCheckpointHeaderSize), "header");
  header.take(sizeof kCheckpointMagic);
  const auto format = header.get<std::uint32_t>();
  const auto mark = header.get<std::uint32_t>();
  if (mark == 0x04030201) {
    throw refuse("written on a machine of the other byte order; checkpoints do not move between them");
  }
  if (format != kCheckpointFormat) {
    throw refuse("checkpoint format version " + std::to_string(format) +
                 ", but this sixmat reads version " + std::to_string(kCheckpointFormat));
  }
  if (mark != kByteOrderMark) throw refuse("damaged header (bad byte-order mark)");
  const auto length = header.get<std::uint64_t>();
  const auto checksum = header.get<std::uint64_t>();
  const std::string_view body = bytes.substr(kCheckpointHeaderSize);
  if (body.size() < length) {
    throw refuse("truncated: " + std::to_string(bytes.size()) + " bytes of the " +
                 std::to_string(kCheckpointHeaderSize + length) + " its header announces");
  }
  if (body.size() > length) {
    throw refuse("damaged: " + std::to_string(body.size() - length) +
                 " bytes follow the end its header announces");
  }
  if (fnv1a(body.data(), body.size()) != checksum) {
    throw refuse("corrupted: the checksum of its contents does not match its header");
  }

  ByteReader sections(body, "checkpoint");
  auto section = [&](std::uint32_t tag) {
    const auto got = sections.get<std::uint32_t>();
    if (got != tag) {
      throw refuse(std::string("damaged: expected the ") + section_name(tag) +
                   " section, found tag " + std::to_string(got));
    }
    return ByteReader(sections.get_view(kMaxText), section_name(tag));
  };
  auto finish = [&](const ByteReader& r) {
    if (r.left() != 0) r.fail(std::to_string(r.left()) + " bytes left over");
  };
  Checkpoint ck;
  try {
    ByteReader meta = section(kMeta);
    ck.sixmat_version = meta.get_string(kMaxVersion);
    ck.world_file = meta.get_string(kMaxName);
    if (!printable(ck.sixmat_version) || !printable(ck.world_file)) {
      meta.fail("a name holds a control character");
    }
    finish(meta);
    ByteReader world = section(kWorld);
    ck.world_text = world.get_string(kMaxWorldBytes);
    finish(world);
    ByteReader plugins = section(kPlugins);
    const auto count = plugins.get<std::uint32_t>();
    if (count > kMaxCheckpointPlugins) plugins.fail(std::to_string(count) + " plugins");
    for (std::uint32_t k = 0; k < count; ++k) {
      PluginIdentity id;
      id.name = plugins.get_string(kMaxName);
      id.version = plugins.get_string(kMaxVersion);
      if (!is_plugin_identity(id.name) || !printable(id.version)) plugins.fail("a malformed plugin name or version");
      id.api_version = plugins.get<std::uint32_t>();
      id.library_hash = plugins.get<std::uint64_t>();
      ck.plugins.push_back(std::move(id));
    }
    finish(plugins);
    ByteReader state = section(kState);
    ck.step = state.get<std::int64_t>();
    ck.target_step = state.get<std::int64_t>();
    ck.moving = state.get<std::int32_t>();
    ck.total = state.get<std::int32_t>();
    ck.rebuilt_hash = state.get<std::uint64_t>();
    if (ck.step < 0 || ck.step > kMaxSteps || ck.target_step < 0 || ck.target_step > kMaxSteps ||
        ck.moving < 0 || ck.moving > kMaxMovingParticles || ck.total < ck.moving ||
        static_cast<std::size_t>(ck.moving) > state.left() / (9 * sizeof(double))) {
      state.fail("impossible counts (step " + std::to_string(ck.step) + ", " +
                 std::to_string(ck.moving) + " moving of " + std::to_string(ck.total) + ")");
    }
    for (Eigen::Matrix3Xd* a : {&ck.p, &ck.v, &ck.m}) {
      a->resize(3, ck.moving);
      state.get_doubles(a->data(), a->size());
    }
    finish(state);
    ByteReader method = section(kMethod);
    const auto id = method.get<std::uint32_t>();
    ck.substeps = method.get<std::int32_t>();
    if (id >= std::size(kMethodInfo) || ck.substeps < 1 || ck.substeps > kMaxSubsteps) {
      method.fail("method " + std::to_string(id) + " with " + std::to_string(ck.substeps) + " substeps");
    }
    ck.method = static_cast<Method>(id);
    ck.method_state = method.get_double_vector(kMaxText / sizeof(double));
    finish(method);
    ByteReader outputs = section(kOutputs);
    ck.outputs = outputs.get_string(kMaxText);
    finish(outputs);
    if (sections.left() != 0) throw refuse("damaged: bytes after the last section");
  } catch (const CheckpointError& e) {
    const std::string what = e.what();
    if (what.rfind(name + ": ", 0) == 0) throw;
    throw refuse(what);
  }
  return ck;
}

void write_checkpoint(const std::filesystem::path& file, const Checkpoint& ck) {
  write_file_durably(file, encode_checkpoint(ck));
}

Checkpoint read_checkpoint(const std::filesystem::path& file) {
  std::string bytes;
  try {
    bytes = read_bounded_file(file, kMaxCheckpointBytes, "the checkpoint");
  } catch (const FileReadError& e) {
    throw CheckpointError(e.what());
  }
  return decode_checkpoint(bytes, file.string());
}

void check_plugins(const Checkpoint& ck, const std::vector<PluginIdentity>& now,
                   const std::string& name) {
  for (const PluginIdentity& then : ck.plugins) {
    auto it = std::find_if(now.begin(), now.end(),
                           [&](const PluginIdentity& p) { return p.name == then.name; });
    if (it == now.end()) {
      throw CheckpointError(name + ": plugin '" + then.name + "' of the checkpoint is not used now");
    }
    if (it->version != then.version || it->api_version != then.api_version) {
      throw CheckpointError(name + ": written with plugin '" + then.name + "' version " +
                            then.version + " (API " + std::to_string(then.api_version) +
                            "), but the plugin found now is version " + it->version + " (API " +
                            std::to_string(it->api_version) + ")");
    }
    if (it->library_hash != then.library_hash) {
      throw CheckpointError(name + ": plugin '" + then.name + "' version " + then.version +
                            " is another build than the one that wrote the checkpoint (its "
                            "library differs), so the run could not go on bit for bit");
    }
  }
  if (now.size() != ck.plugins.size()) {
    throw CheckpointError(name + ": the world now uses plugins the checkpoint does not record");
  }
}

void restore_checkpoint(World& world, const Checkpoint& ck, const std::string& name, bool method_auto) {
  if (ck.moving != world.moving() || ck.total != world.size()) {
    throw CheckpointError(name + ": holds " + std::to_string(ck.moving) + " moving of " +
                          std::to_string(ck.total) + " particles, but its world builds " +
                          std::to_string(world.moving()) + " of " + std::to_string(world.size()));
  }
  if (rebuilt_state_hash(world) != ck.rebuilt_hash) {
    throw CheckpointError(name + ": its world no longer builds the same initial state and terrain "
                          "(hash differs): the plugins or the program changed");
  }
  if (method_auto) {
    // What "auto" chose when the run began; choosing again over another
    // horizon could pick another method and change the bits.
    world.settings.method = ck.method;
    world.settings.substeps = ck.substeps;
  } else if (ck.method != world.settings.method || ck.substeps != world.settings.substeps) {
    throw CheckpointError(name + ": was stepped with " + describe_method(ck.method, ck.substeps) +
                          ", but its world selects " +
                          describe_method(world.settings.method, world.settings.substeps));
  }
  if (!ck.method_state.empty()) {
    throw CheckpointError(name + ": holds " + std::to_string(ck.method_state.size()) +
                          " numbers of integrator state, but the world's method keeps none");
  }
  for (int i = 0; i < ck.moving; ++i) {
    if (!ck.p.col(i).allFinite() || !ck.v.col(i).allFinite() || !ck.m.col(i).allFinite()) {
      throw CheckpointError(name + ": " + world.layout.describe(i) + " has a non-finite value");
    }
  }
  State& st = world.state;
  st.p.leftCols(ck.moving) = ck.p;
  st.v.leftCols(ck.moving) = ck.v;
  st.m.leftCols(ck.moving) = ck.m;
  world.step_count = ck.step;
  // The candidate lists are a cache: rebuilt from the restored positions.
  // They hold supersets of the pairs in range and forces are summed in
  // ascending j over pairs in range only, so when they were rebuilt does not
  // change a bit of the result (tests/apps/checkpoint_resume_test.sh checks it).
  world.contacts.init(st, world.settings.skin);
}

}  // namespace sixmat
