// Checkpoints (docs/checkpoints.md): everything a run needs to go on from a
// step as if it had never stopped. Moving rows of p, v, m, the step count,
// the integrator's state, the world file's text (so settings and statics are
// rebuilt exactly as before, then checked by hash), the identity of every
// plugin, and the program's output state (opaque to the kernel).
//
// File: a 32-byte header (magic "SIXMATCK", format version, byte-order mark,
// payload length, FNV-1a-64 checksum of the payload), then tagged,
// length-prefixed sections in a fixed order. A file that fails any check is
// refused with a message; nothing of it is used.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "checkpoint_bytes.h"
#include "world/world.h"
#include "world_loader.h"

namespace sixmat {

inline constexpr char kCheckpointMagic[8] = {'S', 'I', 'X', 'M', 'A', 'T', 'C', 'K'};
/// Bumped whenever the layout below changes; other versions are refused.
/// 2: the method section records the method and substeps stepped with;
/// the outputs section holds no animation frames (they are on disk).
inline constexpr std::uint32_t kCheckpointFormat = 2;
/// Written in the machine's byte order; read back as 0x04030201 on the other order.
inline constexpr std::uint32_t kByteOrderMark = 0x01020304;
inline constexpr std::size_t kCheckpointHeaderSize = 32;
/// Largest checkpoint file read (its size is checked before it is read).
inline constexpr std::uint64_t kMaxCheckpointBytes = std::uint64_t{8} << 30;
/// Most plugins a checkpoint may name (a world uses a handful).
inline constexpr std::uint32_t kMaxCheckpointPlugins = 1024;

/// What identifies a plugin's code: name, its own version, the API it was
/// built for and a hash of its library file (a rebuilt plugin may step differently).
struct PluginIdentity {
  std::string name;
  std::string version;
  std::uint32_t api_version = 0;
  std::uint64_t library_hash = 0;
  bool operator==(const PluginIdentity&) const = default;
};

struct Checkpoint {
  std::string sixmat_version;  // the program that wrote it
  std::string world_file;      // as named when the run started (for messages)
  std::string world_text;      // the whole world file
  std::vector<PluginIdentity> plugins;  // every plugin the world uses, by name
  std::int64_t step = 0;         // steps taken
  std::int64_t target_step = 0;  // the step the run was going to
  std::int32_t moving = 0;       // moving particles
  std::int32_t total = 0;        // all particles
  std::uint64_t rebuilt_hash = 0;   // of what the world text rebuilds: p0, d, static p
  Eigen::Matrix3Xd p, v, m;         // moving columns (3 x moving)
  // The integrator's own state; empty for `paper`. A method that carries
  // state from step to step fills it in capture_checkpoint and takes it back
  // in restore_checkpoint (the world text already selects the method).
  std::vector<double> method_state;
  // The method and substeps the run stepped with: what the world text
  // selects, or what "auto" chose when the run began (a resumed run keeps it,
  // so split runs equal whole runs bit for bit).
  Method method = Method::Paper;
  std::int32_t substeps = 1;
  std::string outputs;              // the program's output state (its own encoding)
};

/// The plugins of a world definition, sorted by name, their libraries hashed.
std::vector<PluginIdentity> plugin_identities(const WorldDefinition& def);

/// Hash of everything build_world derives from the world text and plugins
/// (p0 and d of every particle, the static positions), bit for bit.
std::uint64_t rebuilt_state_hash(const World& world);

/// The world's state now; `rebuilt_hash` from rebuilt_state_hash (computed once per run).
Checkpoint capture_checkpoint(const World& world, const WorldDefinition& def,
                              const std::vector<PluginIdentity>& plugins,
                              std::uint64_t rebuilt_hash);

std::string encode_checkpoint(const Checkpoint& ck);
/// Throws CheckpointError (prefixed with `name`) for a file that is not a
/// checkpoint of this format, is truncated, or fails its checksum, and for
/// any count, length or value outside the limits (checkpoint files are input
/// like world files: the checksum only catches accidents).
Checkpoint decode_checkpoint(std::string_view bytes, const std::string& name);

/// Atomic: temporary file, fsync, rename, fsync of the folder.
void write_checkpoint(const std::filesystem::path& file, const Checkpoint& ck);
Checkpoint read_checkpoint(const std::filesystem::path& file);

/// Refuses (CheckpointError) when the plugins found now are not the ones
/// that wrote the checkpoint, naming the plugin and both versions.
void check_plugins(const Checkpoint& ck, const std::vector<PluginIdentity>& now,
                   const std::string& name);

/// Puts the checkpoint's state into `world`, freshly built from ck.world_text.
/// Refuses a world of other sizes or other rebuilt values, and a method other
/// than the world's (CheckpointError); with `method_auto` (the world says
/// method = "auto") the world takes the checkpoint's method instead.
void restore_checkpoint(World& world, const Checkpoint& ck, const std::string& name, bool method_auto);

}  // namespace sixmat
