// Steps per second of the model's scenes under each SIMD variant this CPU
// runs (SIXMAT_SIMD = baseline, avx2, avx512: the kernel reads it when a
// world is built), in one run, with each variant's ratio to the baseline.
// Through the public API as a program sees it: the world files of worlds/
// on one thread, React and Remember of the plugins included.
//
// A scene has one world per variant, each warmed up by kWarmupSteps. The
// variants then take turns, round after round, each timing a batch of steps
// by the thread's CPU time (the machine is shared: a neighbour's load
// slows a batch's wall time, less its CPU time). A ratio is taken within
// each round (variant over baseline, batches seconds apart) and the table
// gives the medians over the rounds. A scene with a restart period builds
// its world anew (outside the timing) once it has taken that many steps.
//
//   simd_bench [--rounds=N] [--scene=NAME]
//
// The variants give the same bits (scripts/state_hashes.sh); the last
// column says whether the final positions of the variants' worlds agreed,
// when they had taken the same steps since their start.

#include <time.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "sixmat/simulation.h"
#include "summary_reporter.h"

#ifndef SIXMAT_WORLDS_DIR
#error "SIXMAT_WORLDS_DIR (the worlds/ folder) must be defined"
#endif

namespace {

using sixmat::Simulation;
using sixmat::bench::grouped;
using sixmat::bench::median;

constexpr int kWarmupSteps = 200;

struct Scene {
  const char* name;            // --scene value
  const char* file;            // in worlds/
  const char* label;           // for the table
  std::int64_t batch;          // steps timed per turn
  std::int64_t restart_every;  // world steps since the initial state; 0 = never
  bool per_particle;           // report moving-particle-steps/s too
};

const Scene kScenes[] = {
    {"inchworm_rough_road", "inchworm_rough_road.toml", "Inchworm on Rough Road", 4000, 0, false},
    {"inchworm_flat", "inchworm_flat.toml", "Inchworm, flat road", 4000, 0, false},
    {"roller_flat", "roller_flat.toml", "Roller, flat road (restart every 1,500 steps)", 1300, 1500, false},
    {"roller_rough_road", "roller_rough_road.toml", "Roller on Rough Road (restart every 400 steps)", 200, 400,
     false},
    {"crowd_100", "crowd_100.toml", "crowd_100", 20, 0, true},
};

struct Variant {
  const char* name;
  bool here;
};

std::vector<Variant> variants_here() {
  std::vector<Variant> v = {{"baseline", true}};
#if defined(__x86_64__) || defined(__i386__)
  v.push_back({"avx2", static_cast<bool>(__builtin_cpu_supports("avx2"))});
  v.push_back({"avx512", static_cast<bool>(__builtin_cpu_supports("avx512f"))});
#endif
  v.erase(std::remove_if(v.begin(), v.end(), [](const Variant& x) { return !x.here; }), v.end());
  return v;
}

double thread_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// One variant's world of a scene: built with SIXMAT_SIMD set to it (and at
// each restart, which builds a new world).
class VariantWorld {
 public:
  VariantWorld(const Scene& scene, const char* variant) : scene_(scene), variant_(variant), sim_(load()) {
    warm_up();
  }

  // Seconds of thread CPU time for one batch.
  double batch() {
    if (scene_.restart_every > 0 && sim_.step_count() + scene_.batch > scene_.restart_every) {
      with_variant([&] { sim_.restart(); });
      warm_up();
    }
    const double t0 = thread_seconds();
    sim_.step(scene_.batch);
    return thread_seconds() - t0;
  }
  const Simulation& sim() const { return sim_; }

 private:
  template <class F>
  void with_variant(F&& f) {
    setenv("SIXMAT_SIMD", variant_, 1);
    try {
      f();
    } catch (...) {
      unsetenv("SIXMAT_SIMD");
      throw;
    }
    unsetenv("SIXMAT_SIMD");
  }
  Simulation load() {
    sixmat::LoadOptions o;
    o.threads = 1;
    std::unique_ptr<Simulation> made;
    with_variant([&] {
      made = std::make_unique<Simulation>(Simulation::load(std::filesystem::path(SIXMAT_WORLDS_DIR) / scene_.file, o));
    });
    return std::move(*made);
  }
  void warm_up() { sim_.step(kWarmupSteps); }

  Scene scene_;
  const char* variant_;
  Simulation sim_;
};

bool flag_value(int argc, char** argv, const char* flag, std::string& value) {
  const std::string prefix = std::string(flag) + "=";
  for (int a = 1; a < argc; ++a) {
    if (std::strncmp(argv[a], prefix.c_str(), prefix.size()) == 0) {
      value = argv[a] + prefix.size();
      return true;
    }
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  int rounds = 7;
  std::string text, only;
  if (flag_value(argc, argv, "--rounds", text)) rounds = std::max(1, std::atoi(text.c_str()));
  flag_value(argc, argv, "--scene", only);
  const std::vector<Variant> variants = variants_here();
  std::printf("<!-- simd_bench: one thread, %d rounds; steps/s are medians of batches' thread CPU time, ratios "
              "medians of each round's variant / baseline -->\n",
              rounds);
  std::printf("| scene | variant | steps/s | moving-particle-steps/s | ratio to baseline | same bits |\n");
  std::printf("|---|---|---:|---:|---:|---|\n");
  for (const Scene& scene : kScenes) {
    if (!only.empty() && only != scene.name) continue;
    std::vector<std::unique_ptr<VariantWorld>> worlds;
    try {
      for (const Variant& v : variants) worlds.push_back(std::make_unique<VariantWorld>(scene, v.name));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "simd_bench: %s: %s\n", scene.name, e.what());
      return 1;
    }
    std::vector<std::vector<double>> rate(variants.size()), ratio(variants.size());
    for (int r = 0; r < rounds; ++r) {
      std::vector<double> seconds(variants.size());
      // Turns rotate with the round, so that no variant always goes first.
      for (std::size_t k = 0; k < variants.size(); ++k) {
        const std::size_t v = (k + static_cast<std::size_t>(r)) % variants.size();
        seconds[v] = worlds[v]->batch();
      }
      for (std::size_t v = 0; v < variants.size(); ++v) {
        rate[v].push_back(static_cast<double>(scene.batch) / seconds[v]);
        ratio[v].push_back(seconds[0] / seconds[v]);
      }
    }
    const Simulation& first = worlds[0]->sim();
    for (std::size_t v = 0; v < variants.size(); ++v) {
      const Simulation& sim = worlds[v]->sim();
      const bool comparable = sim.step_count() == first.step_count();
      const auto bits_equal = [](const auto& a, const auto& b) {
        return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * a.size()) == 0;
      };
      const bool same =
          comparable && bits_equal(sim.positions(), first.positions()) && bits_equal(sim.velocities(), first.velocities());
      const double steps = median(rate[v]);
      std::printf("| %s | %s | %s | %s | %.3f | %s |\n", scene.label, variants[v].name, grouped(steps).c_str(),
                  scene.per_particle ? grouped(steps * sim.moving()).c_str() : "", median(ratio[v]),
                  comparable ? (same ? "yes" : "**no**") : "n/a");
    }
    std::fflush(stdout);
  }
  return 0;
}
