// The application API on the paper's worlds: what the command line and the
// pictures use of it gives the same bits as stepping straight through.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <sixmat/accuracy.h>
#include <sixmat/errors.h>
#include <sixmat/checkpoint_file.h>
#include <sixmat/simulation.h>
#include <sixmat/stability.h>
#include <sixmat/trajectory_writer.h>

namespace {

using namespace sixmat;
namespace fs = std::filesystem;

const fs::path kWorlds = SIXMAT_WORLDS_DIR;

const fs::path kScratch = fs::temp_directory_path() / ("sixmat_api_" + std::to_string(::getpid()));

// Removes the scratch folder when the tests end.
struct ScratchFolder {
  ~ScratchFolder() {
    std::error_code ec;
    fs::remove_all(kScratch, ec);
  }
} scratch_folder;

fs::path scratch(const std::string& name) {
  fs::create_directories(kScratch);
  return kScratch / name;
}

TEST(Simulation, RestartGivesTheBitsOfAFreshLoad) {
  Simulation a = Simulation::load(kWorlds / "roller_flat.toml");
  Simulation b = Simulation::load(kWorlds / "roller_flat.toml");
  a.step(40);
  a.restart();
  EXPECT_EQ(a.step_count(), 0);
  a.step(60);
  b.step(60);
  EXPECT_EQ(a.state_csv(), b.state_csv());
}

TEST(Simulation, ReactChangesNeitherTheStateNorTheStep) {
  Simulation sim = Simulation::load(kWorlds / "roller_flat.toml");
  sim.step(10);
  const std::string before = sim.state_csv();
  sim.react(500);
  EXPECT_EQ(sim.step_count(), 10);
  EXPECT_EQ(sim.state_csv(), before);
  EXPECT_FALSE(sim.overlays(0).empty());  // the Roller's beams, as of that React
}

TEST(Simulation, RebuildThenRestoreIsResume) {
  const fs::path ck = scratch("split.ck");
  Simulation sim = Simulation::load(kWorlds / "inchworm_flat.toml");
  sim.step(120);
  sim.checkpoint(ck, "outputs of the writer", 900);
  const CheckpointFile file = CheckpointFile::read(ck);
  EXPECT_EQ(file.step(), 120);
  EXPECT_EQ(file.target_step(), 900);
  EXPECT_EQ(file.outputs(), "outputs of the writer");
  Simulation rebuilt = Simulation::rebuild(file);
  EXPECT_EQ(rebuilt.step_count(), 0);
  rebuilt.restore(file);
  Simulation resumed = Simulation::resume(ck);
  EXPECT_EQ(rebuilt.step_count(), 120);
  EXPECT_EQ(rebuilt.resumed_target_step(), 900);
  rebuilt.step(30);
  resumed.step(30);
  sim.step(30);
  EXPECT_EQ(rebuilt.state_csv(), sim.state_csv());
  EXPECT_EQ(resumed.state_csv(), sim.state_csv());
}

TEST(Simulation, DamagedCheckpointFileIsRefusedByName) {
  const fs::path ck = scratch("short.ck");
  Simulation::load(kWorlds / "inchworm_flat.toml").checkpoint(ck);
  fs::resize_file(ck, fs::file_size(ck) / 2);
  try {
    CheckpointFile::read(ck);
    FAIL() << "a truncated checkpoint was read";
  } catch (const CheckpointError& e) {
    EXPECT_NE(std::string(e.what()).find(ck.string()), std::string::npos) << e.what();
  }
}

TEST(Simulation, AutoMethodLeftToTheProgramIsChosenWithAReport) {
  LoadOptions o;
  o.choose_method = false;
  o.set = {{"simulation.method", "\"auto\""}, {"simulation.tolerance", "0.01"}, {"simulation.steps", "200"}};
  Simulation sim = Simulation::load(kWorlds / "inchworm_flat.toml", o);
  ASSERT_TRUE(sim.auto_method());
  EXPECT_DOUBLE_EQ(sim.tolerance(), 0.01);
  const std::string report = sim.choose_method();
  EXPECT_NE(report.find(sim.method()), std::string::npos) << report;
  o.choose_method = true;
  EXPECT_EQ(Simulation::load(kWorlds / "inchworm_flat.toml", o).method(), sim.method());
}

TEST(Simulation, ObservablesByNameAndByIndexAgree) {
  Simulation sim = Simulation::load(kWorlds / "roller_flat.toml");
  sim.step(20);
  const auto all = sim.observables(0);
  const auto names = sim.observable_names(0);
  ASSERT_EQ(all.size(), names.size());
  for (std::size_t k = 0; k < all.size(); ++k) {
    EXPECT_EQ(all[k].first, names[k]);
    EXPECT_EQ(all[k].second, sim.observable(0, static_cast<int>(k)));
  }
  EXPECT_THROW(sim.observable(0, static_cast<int>(all.size())), std::out_of_range);
  EXPECT_THROW(sim.observable(0, -1), std::out_of_range);
}

TEST(Simulation, SpeciesAndBondStretch) {
  Simulation sim = Simulation::load(kWorlds / "inchworm_flat.toml");
  EXPECT_EQ(sim.species(0).rfind("inchworm_", 0), 0u) << sim.species(0);
  EXPECT_EQ(sim.species(sim.moving()), "terrain");
  EXPECT_THROW(sim.species(sim.particles()), std::out_of_range);
  EXPECT_EQ(sim.max_bond_stretch(0), 0.0);  // placed at rest length
  sim.step(50);
  EXPECT_GT(sim.max_bond_stretch(0), 0.0);
  EXPECT_EQ(sim.entities()[0].bonds, sim.figures().bonds);
}

TEST(Simulation, TrajectoryFramesHoldTheMovingParticles) {
  const fs::path xyz = scratch("t.xyz");
  Simulation sim = Simulation::load(kWorlds / "inchworm_flat.toml");
  {
    TrajectoryWriter out(xyz, false);
    out.write_frame(sim);
    sim.step(5);
    out.write_frame(sim);
    EXPECT_EQ(out.frames(), 2);
    EXPECT_TRUE(out.wrote_terrain_file());
  }
  std::ifstream in(xyz);
  std::string first;
  std::getline(in, first);
  EXPECT_EQ(first, std::to_string(sim.moving()));
}

TEST(Simulation, StabilityOfTheWorldsStep) {
  const Simulation sim = Simulation::load(kWorlds / "roller_flat.toml");
  const StabilityPrediction pred = predict_stability(sim);
  EXPECT_GT(pred.lambda_max, 0.0);
  EXPECT_GT(paper_time_step_limit(pred), sim.time_step());
  EXPECT_EQ(stability_level(sim, pred), 0);
  EXPECT_FALSE(stability_verdict(sim, pred).empty());
}

TEST(Simulation, AMethodRunOnAFreshCopyIsTheSimulationsOwn) {
  Simulation sim = Simulation::load(kWorlds / "inchworm_flat.toml");
  const MethodRun run = run_method(sim, Method::Paper, 1, 30, 30);
  sim.step(30);
  ASSERT_TRUE(run.stable);
  ASSERT_FALSE(run.samples.empty());
  const Eigen::Matrix3Xd& last = run.samples.back();
  EXPECT_EQ(last, sim.positions().leftCols(sim.moving()));
  EXPECT_EQ(max_deviation(run, run), 0.0);
}

}  // namespace
