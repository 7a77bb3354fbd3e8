// Speed of entities written as formulas (docs/formulas.md) against their C++
// twins, in one run: each pair of worlds (worlds/X.toml and
// worlds/formula_X.toml, the same scene to the bit) loaded by
// sixmat::Simulation and stepped on one thread, React and Remember included.
// Every iteration is one step. The Roller's worlds are built anew every
// 1,500 steps (outside the timing), so that it stays on its road.
//
// The closing Markdown table gives, per scene, the medians over the
// repetitions of this run (3 unless --benchmark_repetitions says otherwise,
// interleaved at random) of steps per second of per-thread CPU time, and the
// formula entity's share of its twin's.
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <string>

#include "sixmat/simulation.h"
#include "summary_reporter.h"

#ifndef SIXMAT_WORLDS_DIR
#error "SIXMAT_WORLDS_DIR (the worlds/ folder) must be defined"
#endif

namespace {

using sixmat::Simulation;
using sixmat::bench::fixed;
using sixmat::bench::grouped;
using sixmat::bench::met;
using sixmat::bench::run_with_summary;
using sixmat::bench::SummaryReporter;

constexpr int kWarmupSteps = 200;
constexpr double kTargetShare = 0.5;  // the formula entity at half its twin's steps/s or better

struct Scene {
  const char* name;     // benchmark name: <name>/cpp, <name>/formula
  const char* world;    // worlds/<world>.toml and worlds/formula_<world>.toml
  const char* label;
  std::int64_t restart_every;  // world steps since the start; 0 = never
};

const Scene kScenes[] = {
    {"inchworm_flat", "inchworm_flat", "Inchworm on the flat road", 0},
    {"inchworm_rough_road", "inchworm_rough_road", "Inchworm on Rough Road", 0},
    {"roller_flat", "roller_flat", "Roller on the flat road (restart every 1,500 steps)", 1500},
};

Simulation& cached(const std::string& file) {
  static std::map<std::string, std::unique_ptr<Simulation>> cache;
  auto& s = cache[file];
  if (!s) {
    sixmat::LoadOptions o;
    o.threads = 1;
    s = std::make_unique<Simulation>(Simulation::load(std::filesystem::path(SIXMAT_WORLDS_DIR) / file, o));
    s->step(kWarmupSteps);
  }
  return *s;
}

void bm_step(benchmark::State& bs, const Scene* scene, bool formula) {
  const std::string file = std::string(formula ? "formula_" : "") + scene->world + ".toml";
  Simulation* sim = nullptr;
  try {
    sim = &cached(file);
  } catch (const std::exception& e) {
    bs.SkipWithError(e.what());
    return;
  }
  for (auto _ : bs) {
    if (scene->restart_every > 0 && sim->step_count() >= scene->restart_every) {
      bs.PauseTiming();
      sim->restart();
      sim->step(kWarmupSteps);
      bs.ResumeTiming();
    }
    sim->step();
  }
  bs.counters["steps_per_s"] = benchmark::Counter(static_cast<double>(bs.iterations()), benchmark::Counter::kIsRate);
  bs.counters["moving"] = sim->moving();
}

void print_summary(const SummaryReporter& rep) {
  std::printf("\n<!-- formula_bench summary: medians of %zu repetitions, one thread -->\n",
              rep.repetitions(std::string(kScenes[0].name) + "/cpp"));
  std::printf("| scene | C++ plugin steps/s | formula steps/s | formula / C++ | >= 50%%? |\n");
  std::printf("|---|---:|---:|---:|---|\n");
  for (const Scene& s : kScenes) {
    const double cpp = rep.median_rate(std::string(s.name) + "/cpp", false);
    const double formula = rep.median_rate(std::string(s.name) + "/formula", false);
    const double share = formula / cpp;
    std::printf("| %s | %s | %s | %s%% | %s |\n", s.label, grouped(cpp).c_str(), grouped(formula).c_str(),
                fixed(100.0 * share, 0).c_str(), met(std::isfinite(share), share >= kTargetShare));
  }
  std::printf("\nsteps/s are medians of per-thread CPU time (the machine is shared).\n");
}

}  // namespace

int main(int argc, char** argv) {
  for (const Scene& s : kScenes) {
    benchmark::RegisterBenchmark((std::string(s.name) + "/cpp").c_str(), bm_step, &s, false);
    benchmark::RegisterBenchmark((std::string(s.name) + "/formula").c_str(), bm_step, &s, true);
  }
  return run_with_summary(argc, argv, nullptr, [](const SummaryReporter& rep) { print_summary(rep); });
}
