#include "entity_tables.h"

#include "core/initial_motion.h"

namespace sixmat {

std::uint64_t replica_jitter_seed(std::uint64_t seed, long long copy) {
  const std::uint64_t first = SplitMix64(seed).next();
  return SplitMix64(first ^ static_cast<std::uint64_t>(copy)).next();
}

void read_replicate(TomlReader& in, const toml::node& n, EntityTable& e) {
  e.replicate_at = in.place(n);
  if (auto rt = n.as_table()) {
    e.replicated = true;
    in.reject_unknown(*rt, {"count", "offset"}, "replicate");
    if (auto cn = rt->get("count")) {
      if (auto xs = in.numbers(*cn, "replicate.count", 3, 1, static_cast<double>(kMaxReplicas))) {
        long long total = 1;
        for (int a = 0; a < 3; ++a) {
          e.counts[a] = static_cast<long long>((*xs)[a]);
          if (static_cast<double>(e.counts[a]) != (*xs)[a]) {
            in.errors().add(in.place(*cn), "'replicate.count' must hold whole numbers");
          }
          total *= e.counts[a];
        }
        if (total > kMaxReplicas) {
          in.errors().add(in.place(*cn), "replicate makes " + std::to_string(total) +
                                             " copies; the limit is " + std::to_string(kMaxReplicas));
          e.counts[0] = e.counts[1] = e.counts[2] = 1;
        }
      }
    } else {
      in.errors().add(in.place(n), "replicate needs 'count' = [nx, ny, nz]");
    }
    if (auto on = rt->get("offset")) {
      if (auto xs = in.numbers(*on, "replicate.offset", 3, -1e6, 1e6)) {
        for (int a = 0; a < 3; ++a) e.offset[a] = (*xs)[a];
      }
    }
  } else {
    in.errors().add(in.place(n), "'replicate' must be a table { count = [nx, ny, nz], offset = [dx, dy, dz] }");
  }
}

void expand_entities(TomlReader& in, const std::vector<EntityTable>& tables, const LoadLimits& limits,
                     std::vector<ComponentDef>& out) {
  long long total = 0, moving = 0;
  for (const EntityTable& e : tables) {
    const SourcePlace& at = e.replicated ? e.replicate_at : e.c.at;
    const long long copies = e.copies();  // at most kMaxReplicas
    if (copies > limits.entities - total) {
      in.errors().add(at, "the world would have more than " + std::to_string(limits.entities) + " entities" +
                              (e.replicated ? " (this replicate makes " + std::to_string(copies) +
                                                  " copies, after " + std::to_string(total) + " entities before it)"
                                            : ""));
      return;
    }
    total += copies;
    // One trial entity tells how many particles every copy has; a plugin that
    // refuses its parameters is reported by build_world.
    if (!e.c.plugin) continue;
    PluginError ignored;
    auto trial = e.c.plugin->create_entity(e.c.params, ignored);
    if (!trial) continue;
    const long long n = trial->particle_count();  // < 2^31: n * copies cannot overflow
    if (n > 0 && n * copies > limits.moving_particles - moving) {
      in.errors().add(at, "the entities would have more than " + std::to_string(limits.moving_particles) +
                              " moving particles ('" + e.c.name + "' has " + std::to_string(n) +
                              (copies > 1 ? ", times " + std::to_string(copies) + " copies" : "") + ")");
      return;
    }
    if (n > 0) moving += n * copies;
  }
  out.reserve(static_cast<std::size_t>(total));
  for (const EntityTable& e : tables) {
    if (!e.replicated) {
      out.push_back(e.c);
      continue;
    }
    const ComponentDef& c = e.c;
    long long k = 0;
    for (long long ix = 0; ix < e.counts[0]; ++ix) {
      for (long long iy = 0; iy < e.counts[1]; ++iy) {
        for (long long iz = 0; iz < e.counts[2]; ++iz, ++k) {
          ComponentDef copy = c;
          copy.name = c.name + "_" + std::to_string(k);
          copy.replica = k;
          copy.replicas_left = e.copies() - k;
          copy.initial.jitter_seed = replica_jitter_seed(c.initial.jitter_seed, k);
          copy.placement.position += Eigen::Vector3d(ix * e.offset[0], iy * e.offset[1], iz * e.offset[2]);
          out.push_back(std::move(copy));
        }
      }
    }
  }
}

}  // namespace sixmat
