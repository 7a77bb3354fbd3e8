// Divergence detection: the message names the step, the
// entity that diverged and a particle of it, and the likely cause.
#include <gtest/gtest.h>

#include <regex>

#include "faults/divergence.h"
#include "methods_scenes.h"

namespace sixmat::testing {
namespace {

// menagerie: a Roller and two Inchworms. At t = 0.029 the Roller is beyond
// its limit (0.027) and the Inchworms are not (0.095): the Roller diverges.
TEST(MethodsDivergence, MessageNamesTheDivergingEntityAndOneOfItsParticles) {
  auto w = shipped_world("menagerie.toml", 0.029);
  std::string message;
  ASSERT_FALSE(runs_stably(*w, 1000, &message));
  int roller = -1;
  for (int e = 0; e < static_cast<int>(w->layout.entities.size()); ++e) {
    if (w->layout.entities[e].plugin == "roller") roller = e;
  }
  ASSERT_GE(roller, 0);
  const EntitySlot& slot = w->layout.entities[roller];
  std::smatch m;
  ASSERT_TRUE(std::regex_search(message, m, std::regex("^during step ([0-9]+) \\(from [0-9]+ steps? done to [0-9]+\\): "
                                                       "entity '([^']+)' \\(plugin roller\\) particle ([0-9]+) \\(global ([0-9]+)\\)")))
      << message;
  EXPECT_EQ(m[2].str(), slot.name);
  const int local = std::stoi(m[3].str()), global = std::stoi(m[4].str());
  EXPECT_LT(local, slot.block.count);
  EXPECT_EQ(global, slot.block.first + local);
  // The step that produced it: the one being computed (non-finite) or the
  // one just completed (runaway bond, checked after the step).
  const long long at = std::stoll(m[1].str());
  EXPECT_TRUE(at == w->step_count + 1 || at == w->step_count) << at << " vs " << w->step_count;
  EXPECT_NE(message.find("likely cause: t = 0.029 is above the predicted stability limit"), std::string::npos)
      << message;
}

// A runaway bond (finite, but far beyond any stretch of the model) stops the
// run too, naming the particle of the bond and its partner.
TEST(MethodsDivergence, RunawayStretchIsReported) {
  auto w = shipped_world("inchworm_flat.toml");
  run(*w, 5);
  w->state.p(1, 30) += 1e5;  // particle 30 of the worm thrown far away
  std::string message;
  ASSERT_FALSE(runs_stably(*w, kStretchCheckEvery, &message));
  EXPECT_NE(message.find("entity 'worm' (plugin inchworm) particle"), std::string::npos) << message;
  EXPECT_NE(message.find("runaway stretch"), std::string::npos) << message;
  EXPECT_NE(message.find("below the predicted stability limit"), std::string::npos) << message;
}

// The likely cause reads the bonds of the entity that diverged, not the
// world's stiffest: an Inchworm thrown apart beside the stiffer Roller.
TEST(MethodsDivergence, TheCauseGivesTheDivergedEntitysOwnFigures) {
  auto w = shipped_world("menagerie.toml");
  run(*w, 5);
  const EntitySlot* worm = nullptr;
  const EntitySlot* roller = nullptr;
  for (const EntitySlot& e : w->layout.entities) {
    if (e.plugin == "inchworm" && !worm) worm = &e;
    if (e.plugin == "roller") roller = &e;
  }
  ASSERT_TRUE(worm && roller);
  w->state.p(1, worm->block.first + 30) += 1e5;
  std::string message;
  ASSERT_FALSE(runs_stably(*w, kStretchCheckEvery, &message));
  const std::size_t cause = message.find("likely cause: ");
  ASSERT_NE(cause, std::string::npos) << message;
  EXPECT_NE(message.find("in entity '" + worm->name + "', d = 0.95", cause), std::string::npos) << message;
  EXPECT_EQ(message.find("'" + roller->name + "'"), std::string::npos) << message;
  // The Inchworm's limit, not the Roller's 0.0270.
  EXPECT_NE(message.find("stability limit 0.0951 "), std::string::npos) << message;
}

// With the rows cut into parts (1 or 2 threads: each part checks its rows in
// the commit job) or not (3 threads for two entities: one job for all), the
// lowest particle with a runaway bond is reported at the same step.
TEST(MethodsDivergence, RunawayStretchNamesTheLowestParticleForAnyThreadCount) {
  std::string first_message;
  for (const int threads : {1, 2, 3}) {
    auto w = shipped_world("two_inchworms.toml");
    w->set_threads(threads);
    ASSERT_EQ(w->row_parts().aligned, threads < 3);
    run(*w, 3);
    const Block second = w->layout.entities[1].block;
    w->state.p(1, second.first + 30) += 1e5;  // the later entity first...
    w->state.p(1, 40) += 1e5;                 // ...and the first: its particle is reported
    std::string message;
    ASSERT_FALSE(runs_stably(*w, kStretchCheckEvery, &message));
    EXPECT_NE(message.find("runaway stretch"), std::string::npos) << message;
    EXPECT_NE(message.find("during step 8 (from 7 steps done to 8): entity '" + w->layout.entities[0].name + "'"), std::string::npos) << message;
    EXPECT_EQ(w->step_count, kStretchCheckEvery);
    if (threads == 1) first_message = message;
    EXPECT_EQ(message, first_message) << threads << " threads";
  }
}

}  // namespace
}  // namespace sixmat::testing
