#include "call_checks.h"

#include <atomic>
#include <cstring>
#include <limits>
#include <thread>
#include <tuple>

#include "placement_checks.h"

namespace sixmat::conform {

namespace {

using testing::FakeContext;

enum class Hook { React, Remember };
const char* hook_name(Hook h) { return h == Hook::React ? "React" : "Remember"; }

// Columns of guard on each side of the block a hook writes into.
constexpr int kGuard = 16;
// Calls on each thread at once.
constexpr int kThreadRounds = 200;
// The steps whose start-of-step states the calls are made in.
constexpr std::int64_t kStates[] = {0, 1, 50, 200};

const Placement& first_flat() {
  static const Placement p = placements().front();
  return p;
}

Eigen::Matrix3Xd call(Hook h, const FakeContext& ctx, Entity& e) {
  return h == Hook::React ? ctx.react(e) : ctx.remember(e);
}

// "particle 3 (y): 0.25 against 0.25000000000000006" of the first difference.
std::string first_difference(const Eigen::Matrix3Xd& a, const Eigen::Matrix3Xd& b) {
  const testing::StateDifference d = testing::compare_columns("value", a, b);
  if (d.what == "size") return "a block of " + number_text(d.a) + " columns against " + number_text(d.b);
  char buf[160];
  std::snprintf(buf, sizeof buf, "particle %d (%c): %.17g against %.17g", d.particle, "xyz"[d.component], d.a, d.b);
  return buf;
}

// The states a run passes through at the steps of kStates (a copy of each).
std::vector<FakeContext> states_of_a_run(Simulation& sim) {
  std::vector<FakeContext> out;
  for (std::int64_t at : kStates) {
    sim.step(at - sim.step_count());
    out.emplace_back(sim);
  }
  return out;
}

// The initial state, and the same with the entity's positions and velocities
// moved a little (a fixed pattern): states a run may meet, without running.
std::vector<FakeContext> states_without_a_run(Simulation& sim) {
  std::vector<FakeContext> out;
  out.emplace_back(sim);
  FakeContext moved(sim);
  std::uint64_t x = 0x9e3779b97f4a7c15ull;
  for (int i = moved.block.first; i < moved.block.first + moved.block.count; ++i) {
    for (int k = 0; k < 3; ++k) {
      x ^= x << 13;
      x ^= x >> 7;
      x ^= x << 17;
      const double u = static_cast<double>(x >> 11) / 9007199254740992.0 - 0.5;
      moved.p(k, i) += 0.1 * u;
      moved.v(k, i) += 0.5 * u;
    }
  }
  out.push_back(std::move(moved));
  return out;
}

// A signalling NaN with a payload: no computation writes it by chance.
double sentinel() {
  const std::uint64_t bits = 0x7ff4deadbeef0001ull;
  double d;
  std::memcpy(&d, &bits, sizeof d);
  return d;
}

Outcome own_block(const Subject& s, Hook h) {
  Simulation sim = s.load(first_flat());
  Entity& e = sim.entity_object(0);
  int variant = 0;
  for (FakeContext& ctx : states_without_a_run(sim)) {
    ++variant;
    const int n = ctx.block.count;
    const Eigen::Matrix3Xd p = ctx.p, v = ctx.v, m = ctx.m, p0 = ctx.p0;
    Eigen::Matrix3Xd out = Eigen::Matrix3Xd::Constant(3, kGuard + n + kGuard, sentinel());
    MutableColumns block(out.data() + 3 * kGuard, 3, n);
    if (h == Hook::React) {
      block.setZero();
      e.react(ctx.context(), block);
    } else {
      block = ctx.m.middleCols(ctx.block.first, n);
      e.remember(ctx.context(), block);
    }
    const std::string state = variant == 1 ? "the initial state" : "a moved initial state";
    const Eigen::Vector3d guard = Eigen::Vector3d::Constant(sentinel());
    for (int c = 0; c < kGuard + n + kGuard; c = c + 1 == kGuard ? kGuard + n : c + 1) {
      if (std::memcmp(out.col(c).data(), guard.data(), 3 * sizeof(double)) != 0) {
        const int off = c < kGuard ? c - kGuard : c - kGuard - n;
        return fail(std::string(hook_name(h)) + " in " + state + " wrote outside its block of " + std::to_string(n) +
                    " columns: column " + (off < 0 ? std::to_string(-off) + " before its particle 0" :
                                                     std::to_string(off + 1) + " after its particle " + std::to_string(n - 1)));
      }
    }
    for (const auto& [name, before, now] : {std::tuple{"p", &p, &ctx.p}, std::tuple{"v", &v, &ctx.v},
                                            std::tuple{"m", &m, &ctx.m}, std::tuple{"p0", &p0, &ctx.p0}}) {
      const testing::StateDifference d = testing::compare_columns(name, *before, *now);
      if (!d.same) return fail(std::string(hook_name(h)) + " in " + state + " wrote into the state it reads: " + d.describe());
    }
  }
  return pass(std::string(hook_name(h)) + " wrote only its own block, nothing of the world's state, in 2 states (the " +
              std::to_string(kGuard) + " columns either side and every state buffer compared whole)");
}

Outcome deterministic(const Subject& s, Hook h) {
  Simulation sim = s.load(first_flat());
  const Component second = s.create();
  for (const FakeContext& ctx : states_of_a_run(sim)) {
    Entity& a = sim.entity_object(0);
    const Eigen::Matrix3Xd r1 = call(h, ctx, a), r2 = call(h, ctx, a), r3 = call(h, ctx, *second.entity);
    const std::string at = "the state of step " + std::to_string(ctx.step);
    if (!testing::same_bits(r1, r2)) {
      return fail(std::string(hook_name(h)) + " called twice in " + at + " gave different bits: " + first_difference(r1, r2));
    }
    if (!testing::same_bits(r1, r3)) {
      return fail(std::string(hook_name(h)) + " of a second object made the same way gave other bits in " + at + ": " +
                  first_difference(r1, r3));
    }
  }
  return pass(std::string(hook_name(h)) + " gave the same bits twice, and on a second object, in the states of steps 0, 1, 50 and 200");
}

Outcome given_state(const Subject& s, Hook h) {
  Simulation sim = s.load(first_flat());
  std::vector<FakeContext> states = states_of_a_run(sim);
  const Component made = s.create();
  Entity& e = *made.entity;
  FakeContext first = states[2], other = states[3];
  other.step = first.step;  // another state at the same step
  const Eigen::Matrix3Xd before = call(h, first, e);
  call(Hook::React, other, e);
  call(Hook::Remember, other, e);
  FakeContext again = first;  // the same values in other buffers; the old ones spoilt
  for (FakeContext* spoilt : {&first, &other}) {
    for (Eigen::Matrix3Xd* a : {&spoilt->p, &spoilt->v, &spoilt->m, &spoilt->p0}) {
      a->setConstant(std::numeric_limits<double>::quiet_NaN());
    }
  }
  const Eigen::Matrix3Xd after = call(h, again, e);
  if (!testing::same_bits(before, after)) {
    return fail(std::string(hook_name(h)) + " of the state of step " + std::to_string(again.step) +
                " changed after the object saw another state at the same step: " + first_difference(before, after) +
                " (it keeps something of an earlier call, or reads state it was not given)");
  }
  return pass(std::string(hook_name(h)) + " depends on its context only: the same bits after another state at the same "
              "step, from other buffers, the first ones spoilt");
}

Outcome threads(const Subject& s, Hook h) {
  Simulation sim = s.load(first_flat());
  std::vector<FakeContext> states = states_of_a_run(sim);
  const Component a = s.create(), b = s.create();
  const FakeContext& ca = states[2];
  const FakeContext& cb = states[3];
  const Eigen::Matrix3Xd ra = call(h, ca, *a.entity), rb = call(h, cb, *b.entity);
  std::atomic<int> ready{0};
  std::string bad[2];
  auto work = [&](int t, const FakeContext& ctx, Entity& e, const Eigen::Matrix3Xd& expected) {
    ready.fetch_add(1);
    while (ready.load() < 2) {
    }
    for (int k = 0; k < kThreadRounds && bad[t].empty(); ++k) {
      const Eigen::Matrix3Xd r = call(h, ctx, e);
      if (!testing::same_bits(r, expected)) {
        bad[t] = "call " + std::to_string(k + 1) + " of copy " + std::to_string(t + 1) + ": " + first_difference(r, expected);
      }
    }
  };
  std::thread ta(work, 0, std::cref(ca), std::ref(*a.entity), std::cref(ra));
  std::thread tb(work, 1, std::cref(cb), std::ref(*b.entity), std::cref(rb));
  ta.join();
  tb.join();
  for (const std::string& m : bad) {
    if (!m.empty()) {
      return fail(std::string(hook_name(h)) + " on two copies on two threads at once differs from one after the other: " + m);
    }
  }
  return pass(std::string(hook_name(h)) + " on two copies, " + std::to_string(kThreadRounds) +
              " calls each on two threads at once: the bits of one after the other");
}

}  // namespace

void add_call_checks(const Subject& s, std::vector<Check>& out) {
  const std::vector<std::string>& made = kWorldNeeds;  // each check loads a world
  for (Hook h : {Hook::React, Hook::Remember}) {
    const std::string p = h == Hook::React ? "react" : "remember";
    out.push_back({p + ":own_block", made, [&s, h] { return own_block(s, h); }});
  }
  // Every call below follows a run, which a write outside a block would corrupt.
  std::vector<std::string> ran = made;
  ran.insert(ran.end(), {"react:own_block", "remember:own_block"});
  for (Hook h : {Hook::React, Hook::Remember}) {
    const std::string p = h == Hook::React ? "react" : "remember";
    out.push_back({p + ":deterministic", ran, [&s, h] { return deterministic(s, h); }});
  }
  for (Hook h : {Hook::React, Hook::Remember}) {
    const std::string p = h == Hook::React ? "react" : "remember";
    std::vector<std::string> needs = ran;
    needs.push_back(p + ":deterministic");  // comparisons of calls mean nothing when one call differs from the next
    out.push_back({p + ":given_state", needs, [&s, h] { return given_state(s, h); }});
    out.push_back({p + ":threads", needs, [&s, h] { return threads(s, h); }});
  }
}

}  // namespace sixmat::conform
