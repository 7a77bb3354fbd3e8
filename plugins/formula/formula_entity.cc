#include "formula_entity.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <tuple>

namespace sixmat::formula {

namespace {

// The rules and tables below never read the state: a fresh frame per call
// keeps these const methods safe to call from any thread.
Frame load_frame(const Program& prog, const double* p0) {
  Frame f(prog);
  f.p0 = p0;
  f.new_call();
  return f;
}

}  // namespace

FormulaEntity::FormulaEntity(std::shared_ptr<const Program> program)
    : prog_(std::move(program)),
      eval_(*prog_),
      block_(*prog_, eval_),
      frame_(*prog_),
      r_groups_(groups(prog_->R)),
      m_groups_(groups(prog_->M)),
      values_(static_cast<std::size_t>(prog_->count)),
      observed_(prog_->observables.size(), 0.0) {
  part_of_.assign(static_cast<std::size_t>(prog_->count), -1);
  for (std::size_t k = prog_->part_members.size(); k-- > 0;) {
    for (std::size_t i = 0; i < part_of_.size(); ++i) {
      if (prog_->part_members[k][i]) part_of_[i] = static_cast<int>(k);
    }
  }
}

void FormulaEntity::initial_state(EntityInit& init) const {
  Frame f = load_frame(*prog_, nullptr);
  for (int i = 0; i < prog_->count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    f.i = i;
    f.new_particle();
    const Value p = eval_.eval(prog_->p0[k], f);
    init.p0.col(i) = Eigen::Vector3d(p.x, p.y, p.z);
    if (prog_->m0[k] >= 0) {
      const Value m = eval_.eval(prog_->m0[k], f);
      init.m0.col(i) = Eigen::Vector3d(m.x, m.y, m.z);
    } else {
      init.m0.col(i).setZero();
    }
    init.d[i] = eval_.number(prog_->d[k], f);
    init.memory_is_position[k] =
        prog_->memory_is_position[k] >= 0 && eval_.number(prog_->memory_is_position[k], f) != 0.0 ? 1 : 0;
  }
}

bool FormulaEntity::pair_rule(const std::vector<int>& rule, int i, int j, const ConstColumns& p0) const {
  if (i < 0 || j < 0 || i >= prog_->count || j >= prog_->count) return false;
  const int node = rule[static_cast<std::size_t>(i)];
  if (node < 0) return false;
  Frame f = load_frame(*prog_, p0.data());
  f.i = i;
  f.j = j;
  return eval_.number(node, f) != 0.0;
}

bool FormulaEntity::bonded(int i, int j, const ConstColumns& p0) const { return pair_rule(prog_->b, i, j, p0); }

// Every rule of b holds only below bond_reach: cells that wide hold every
// candidate pair within their own cell and the 26 around it.
bool FormulaEntity::list_bonds(const ConstColumns& p0, BondList& out) const {
  const double reach = prog_->bond_reach;
  if (!(reach > 0.0) || !std::isfinite(reach)) {
    // No distance bound: every rule says nothing or holds anywhere; ask each pair.
    return false;
  }
  const double cell = reach * (1.0 + 1e-9);
  using Key = std::tuple<long long, long long, long long>;
  std::map<Key, std::vector<int>> cells;
  auto key_of = [&](int i) {
    auto c = [&](int a) {
      const double x = std::floor(p0(a, i) / cell);
      return static_cast<long long>(std::clamp(x, -1e15, 1e15));
    };
    return Key{c(0), c(1), c(2)};
  };
  for (int i = 0; i < prog_->count; ++i) cells[key_of(i)].push_back(i);
  Frame f = load_frame(*prog_, p0.data());
  for (int i = 0; i < prog_->count; ++i) {
    const int node = prog_->b[static_cast<std::size_t>(i)];
    if (node < 0) continue;
    const auto [x, y, z] = key_of(i);
    for (long long dx = -1; dx <= 1; ++dx) {
      for (long long dy = -1; dy <= 1; ++dy) {
        for (long long dz = -1; dz <= 1; ++dz) {
          auto it = cells.find(Key{x + dx, y + dy, z + dz});
          if (it == cells.end()) continue;
          for (int j : it->second) {
            if (j == i) continue;
            f.i = i;
            f.j = j;
            f.new_particle();
            if (eval_.number(node, f) != 0.0) out.add_one_way(i, j);
          }
        }
      }
    }
  }
  return true;
}

CollisionFilter FormulaEntity::collision_filter(int i) const {
  CollisionFilter filter;
  if (i < 0 || i >= prog_->count) return filter;
  Frame f = load_frame(*prog_, nullptr);
  f.i = i;
  const auto k = static_cast<std::size_t>(i);
  filter.terrain = prog_->c_road[k] >= 0 && eval_.number(prog_->c_road[k], f) != 0.0;
  filter.other_entities = prog_->c_other[k] < 0 || eval_.number(prog_->c_other[k], f) != 0.0;
  return filter;
}

bool FormulaEntity::collides_own(int i, int j, const ConstColumns& p0) const {
  return pair_rule(prog_->c_own, i, j, p0);
}

void FormulaEntity::bind_step(const StepContext& ctx) {
  frame_.p = ctx.own.p.data();
  frame_.v = ctx.own.v.data();
  frame_.m = ctx.own.m.data();
  frame_.p0 = ctx.own.p0.data();
  frame_.world_p = ctx.world.p.data();
  frame_.terrain = ctx.terrain && ctx.terrain->count() > 0 ? ctx.terrain : nullptr;
  frame_.block = &block_;
  frame_.new_call();
}

std::vector<FormulaEntity::Group> FormulaEntity::groups(const std::vector<int>& rule) {
  std::vector<Group> out;
  for (std::size_t i = 0; i < rule.size(); ++i) {
    if (rule[i] < 0) continue;  // no rule: R = 0 (zeroed by the kernel), M = m (already there)
    Group* g = nullptr;
    for (Group& h : out) {
      if (h.node == rule[i]) g = &h;
    }
    if (!g) {
      out.push_back({rule[i], {}});
      g = &out.back();
    }
    g->particles.push_back(static_cast<int>(i));
  }
  return out;
}

void FormulaEntity::run_groups(const std::vector<Group>& groups, MutableColumns out) {
  for (const Group& g : groups) {
    const int n = static_cast<int>(g.particles.size());
    block_.eval(g.node, g.particles.data(), n, values_.data(), frame_);
    for (int e = 0; e < n; ++e) {
      double* c = out.data() + 3 * static_cast<std::ptrdiff_t>(g.particles[static_cast<std::size_t>(e)]);
      const Value& x = values_[static_cast<std::size_t>(e)];
      c[0] = x.x;
      c[1] = x.y;
      c[2] = x.z;
    }
  }
}

void FormulaEntity::react(const StepContext& ctx, MutableColumns r) {
  bind_step(ctx);
  run_groups(r_groups_, r);
  for (std::size_t k = 0; k < observed_.size(); ++k) observed_[k] = eval_.number(prog_->observables[k], frame_);
}

void FormulaEntity::remember(const StepContext& ctx, MutableColumns m_next) {
  bind_step(ctx);
  run_groups(m_groups_, m_next);
}

const char* FormulaEntity::part_name(int i) const {
  if (i < 0 || i >= prog_->count) return "body";
  const int k = part_of_[static_cast<std::size_t>(i)];
  return k < 0 ? "body" : prog_->part_names[static_cast<std::size_t>(k)].c_str();
}

const char* FormulaEntity::observable_name(int k) const {
  return 0 <= k && k < observable_count() ? prog_->observable_names[static_cast<std::size_t>(k)].c_str() : "";
}

double FormulaEntity::observable(int k) const {
  return 0 <= k && k < observable_count() ? observed_[static_cast<std::size_t>(k)] : 0.0;
}

}  // namespace sixmat::formula
