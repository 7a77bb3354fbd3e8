// libsixmat_broken<defect>.so: test-only entities that break the plugin
// contract in one way each, for `sixmat conform` to fail on exactly the
// check written for that defect (tests/sdk/CMakeLists.txt). Otherwise the
// same small chain: 4 particles in a row 1.5 above the flat road, bonded to
// their neighbours, a little gravity and a push along +z, memory counting steps.
//   SIXMAT_BROKEN_COUNTER  R depends on a static counter of its calls
//   SIXMAT_BROKEN_BONDS    the bond rule is one-way: bonded(i, i + 1) only
//   SIXMAT_BROKEN_WRITE    React writes one column past its block
//   SIXMAT_BROKEN_NAN      R turns NaN from step 1000 on
//   SIXMAT_BROKEN_DEFAULT  the key 'push' defaults to 2, outside its range [0, 1]
//   SIXMAT_BROKEN_BOND_LIST  its bond list holds (3, 4): particle 4 is outside its block
// and one that is sound, only defined about its own origin (y = 0, not 1.5
// above a road at y = 2):
//   SIXMAT_AT_ORIGIN
#include <cmath>
#include <limits>

#include "sixmat/plugin_api.h"

namespace {

using namespace sixmat;

constexpr int kCount = 4;

#ifdef SIXMAT_BROKEN_DEFAULT
constexpr double kPushDefault = 2.0;
#else
constexpr double kPushDefault = 0.5;
#endif

constexpr ParamSpec kParams[] = {
    {"push", ParamType::Number, kPushDefault, "", 0.0, 1.0, "", nullptr, 0, "length/time per step",
     "push along +z, in thousandths, every step"},
};

class Broken final : public Entity {
 public:
  explicit Broken(double push) : push_(push) {}
  int particle_count() const override { return kCount; }
  void initial_state(EntityInit& init) const override {
    for (int i = 0; i < kCount; ++i) {
#ifdef SIXMAT_AT_ORIGIN
      init.p0.col(i) = Eigen::Vector3d(1.5 * i - 2.25, 0.0, 0.0);
#else
      init.p0.col(i) = Eigen::Vector3d(20.0 + 1.5 * i, 3.5, 20.0);
#endif
      init.d[i] = 0.9;
    }
  }
  bool bonded(int i, int j, const ConstColumns&) const override {
#ifdef SIXMAT_BROKEN_BONDS
    return j == i + 1;
#else
    return i - j == 1 || j - i == 1;
#endif
  }
#ifdef SIXMAT_BROKEN_BOND_LIST
  bool list_bonds(const ConstColumns&, BondList& out) const override {
    for (int i = 0; i < kCount; ++i) out.add(i, i + 1);  // the last one: (3, 4)
    return true;
  }
#endif
  CollisionFilter collision_filter(int) const override { return {true, true}; }
  bool collides_own(int, int, const ConstColumns&) const override { return false; }
  void react(const StepContext& ctx, MutableColumns r) override {
    double extra = 0.0;
#ifdef SIXMAT_BROKEN_COUNTER
    static long calls = 0;  // state outside m: every call sees another value
    extra = 1e-3 * static_cast<double>(++calls % 2);
#endif
    for (int i = 0; i < kCount; ++i) r.col(i) = Eigen::Vector3d(0.0, -0.05 + extra, 1e-3 * push_);
#ifdef SIXMAT_BROKEN_WRITE
    MutableColumns wider(r.data(), 3, r.cols() + 1);  // past the block: another entity's rows, or nobody's
    wider.col(kCount) = Eigen::Vector3d(1.0, 2.0, 3.0);
#endif
#ifdef SIXMAT_BROKEN_NAN
    if (ctx.step >= 1000) r(1, 2) = std::numeric_limits<double>::quiet_NaN();
#endif
    (void)ctx;
  }
  void remember(const StepContext& ctx, MutableColumns m_next) override {
    for (int i = 0; i < kCount; ++i) m_next(0, i) = ctx.own.m(0, i) + 1.0;
  }

 private:
  double push_;
};

Entity* create(const ParamSet& params, PluginError&) { return new Broken(params.number("push")); }
void destroy(Entity* e) { delete e; }

}  // namespace

extern const PluginDescriptor kBrokenDescriptor = {
    kPluginApiVersion, sizeof(PluginDescriptor), SIXMAT_BROKEN_NAME, "1.0.0", PluginKind::Entity,
    kParams, 1, create, destroy, nullptr, nullptr};

SIXMAT_EXPORT_PLUGIN(kBrokenDescriptor)
