// Pictures read back: size, entity pixels where the camera puts them, overlay
// lines in their colours, and no picture of an empty view.
#include "simulation_of.h"
#include "camera.h"
#include "palette.h"
#include "part_colours.h"
#include "picture_of_world.h"
#include "renderer.h"
#include "viewer_adapter.h"
#include "viz_test_util.h"

namespace sixmat::viz {
namespace {

using test::Png;
using test::ScratchDir;

TEST(Camera, PresetsPutTravelToTheRight) {
  const Eigen::Vector3d o = Eigen::Vector3d::Zero();
  for (const std::string& v : view_names()) {
    CameraSpec spec;
    spec.view = v;
    spec.centre = o;
    spec.scale = 10;
    const Camera c = Camera::fit(spec, Eigen::Matrix3Xd(3, 0), 1.0, 200, 100);
    EXPECT_GT(c.project({0, 0, 1}).x(), c.project(o).x() + 5) << v;  // +z to the right
    EXPECT_NEAR(c.project(o).x(), 100, 1e-9);
    EXPECT_NEAR(c.project(o).y(), 50, 1e-9);
  }
  const Camera top(o, view_angles("top"), 10, 200, 100);
  EXPECT_NEAR(top.project({1, 0, 0}).y(), 40, 1e-9);    // +x up
  EXPECT_GT(top.nearness({0, 1, 0}), top.nearness(o));  // looking down -y: higher is nearer
  const Camera side(o, view_angles("side"), 10, 200, 100);
  EXPECT_NEAR(side.project({0, 1, 0}).y(), 40, 1e-9);     // +y up
  EXPECT_LT(side.nearness({1, 0, 0}), side.nearness(o));  // looking along +x
  EXPECT_THROW(view_angles("diagonal"), std::invalid_argument);
}

TEST(Camera, FitHoldsTheContentWithItsMargin) {
  Eigen::Matrix3Xd pts(3, 2);
  pts << 0, 0, 0, 0, 0, 40;  // 40 along z, the screen's width in every preset
  CameraSpec spec;
  spec.view = "top";
  const Camera c = Camera::fit(spec, pts, 1.0, 420, 300);
  const double left = c.project(pts.col(0)).x() - c.scale(),
               right = c.project(pts.col(1)).x() + c.scale();
  EXPECT_NEAR(left, 420 * spec.margin, 1e-6);
  EXPECT_NEAR(right, 420 * (1 - spec.margin), 1e-6);
}

TEST(Renderer, PictureHasTheSizeAskedAndEntityPixelsWhereProjected) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  PictureSpec spec;
  spec.camera.view = "top";
  spec.width = 640;
  spec.height = 360;
  spec.fit = Fit::All;  // the camera Camera::fit gives below
  write_world_picture(sim, {}, dir / "top.png", spec);
  spec.render.legend = false;  // nothing over the particles
  write_world_picture(sim, {}, dir / "top_nolegend.png", spec);
  Png png(dir / "top_nolegend.png");
  ASSERT_TRUE(png.ok());
  EXPECT_EQ(png.width(), 640);
  EXPECT_EQ(png.height(), 360);
  EXPECT_TRUE(Png(dir / "top.png").ok());

  // The same camera over the terrain alone gives each pixel's colour without the entity.
  const Scene full = scene_of_world(sim, "t");
  const Camera cam = Camera::fit(spec.camera, scene_content(full), 1.0, 640, 360);
  Scene ground;
  const Eigen::Index moving = sim.moving();
  ground.add_particles(full.pos.rightCols(full.size() - moving), ground.species_index("terrain"));
  RenderOptions bare;
  bare.legend = false;
  write_picture(ground, cam, dir / "ground.png", bare);
  Png without(dir / "ground.png");
  const Rgb body = species_colour("demo_body");
  for (int k = 4; k < moving; k += 4) {  // particle 0 is where the overlay lines start
    const Eigen::Vector2d q = cam.project(sim.positions().col(k));
    const int x = static_cast<int>(q.x()), y = static_cast<int>(q.y());
    const Eigen::Vector3d with_entity = png.pixel(x, y), background = without.pixel(x, y);
    EXPECT_GT((with_entity - background).norm(), 0.2)
        << "particle " << k << " at " << x << ", " << y;
    // Orange-ish: more red than blue, like the body colour.
    EXPECT_GT(with_entity.x() - with_entity.z(), 0.5 * (body.r - body.b)) << "particle " << k;
  }
}

// Two entities of one plugin, each a body and a head.
Simulation two_snakes() {
  WorldBuilder b;
  b.add_entity("snake", "demo", std::make_shared<test::BeamChain>());
  b.add_entity("eel", "demo", std::make_shared<test::BeamChain>());
  b.add_terrain("ground", "terrain",
                std::make_shared<sixmat::testing::PointsTerrain>(sixmat::testing::flat_points(30, 30)));
  return sixmat::testing::simulation_of(b.build(WorldSettings{}));
}

double distance(Rgb a, Rgb b) { return std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b); }

TEST(Colours, ByEntityAndPartWithALegendRowForEach) {
  const Simulation sim = two_snakes();
  const Scene scene = scene_of_world(sim, "t");
  const auto colour = [&](const std::string& label) {
    for (std::size_t s = 0; s < scene.species_names.size(); ++s) {
      if (scene.species_names[s] == label) return scene.colour_of(static_cast<int>(s));
    }
    ADD_FAILURE() << "no species " << label;
    return Rgb{};
  };
  EXPECT_EQ(scene.species_names.size(), 5u);  // two parts of each snake, and the terrain
  const Rgb snake_body = colour("snake: demo_body"), snake_head = colour("snake: demo_head");
  const Rgb eel_body = colour("eel: demo_body"), eel_head = colour("eel: demo_head");
  for (const auto& [a, b] : {std::pair{snake_body, eel_body}, std::pair{snake_body, snake_head},
                             std::pair{eel_body, eel_head}, std::pair{snake_head, eel_head}}) {
    EXPECT_GT(distance(a, b), 0.3);
  }
  // Each particle carries its own entity's colour.
  const ComponentInfo& eel = sim.entities()[1];
  EXPECT_EQ(scene.species_names[scene.species[eel.first]], "eel: demo_body");
  EXPECT_EQ(scene.species_names[scene.species[eel.first + 19]], "eel: demo_head");
  // The viewer's parts are the same, in the same colours.
  const viewer::ViewerData d = viewer_data_of_world(sim, "t");
  bool found = false;
  for (const viewer::ViewerPart& p : d.parts) {
    if (p.name != "eel: demo_head") continue;
    found = true;
    EXPECT_FLOAT_EQ(p.colour[0], static_cast<float>(eel_head.r));
    EXPECT_FLOAT_EQ(p.colour[2], static_cast<float>(eel_head.b));
  }
  EXPECT_TRUE(found);
  EXPECT_EQ(d.parts[d.moving_part[eel.first + 19]].name, "eel: demo_head");
  EXPECT_EQ(d.parts[d.moving_part[0]].name, "snake: demo_body");
}

TEST(Colours, ACrowdIsColouredByPartAlone) {
  PartColours many(kColoursPerEntityUpTo + 1);
  EXPECT_EQ(many.of(0, "a", "demo_body").first, "demo_body");
  EXPECT_EQ(distance(many.of(3, "d", "demo_body").second, species_colour("demo_body")), 0.0);
  PartColours few(2);
  EXPECT_EQ(few.of(1, "b", "demo_body").first, "b: demo_body");
}

TEST(Renderer, OverlayLinesAreDrawnInHitAndMissColours) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  EXPECT_TRUE(scene_of_world(sim, "before").overlays.empty());  // no React yet at step 0
  sim.step(1);
  const Scene scene = scene_of_world(sim, "beams");
  ASSERT_EQ(scene.overlays.size(), 2u);
  CameraSpec cs;
  cs.view = "three_quarter";
  const Camera cam = Camera::fit(cs, scene_content(scene), 1.0, 800, 500);
  RenderOptions opt;
  opt.legend = false;
  opt.annotations = false;
  write_picture(scene, cam, dir / "beams.png", opt);
  Png png(dir / "beams.png");
  ASSERT_TRUE(png.ok());
  for (const OverlayLine& line : scene.overlays) {
    const Eigen::Vector2d a =
        cam.project(Eigen::Vector3d(line.from[0], line.from[1], line.from[2]));
    const Eigen::Vector2d b = cam.project(Eigen::Vector3d(line.to[0], line.to[1], line.to[2]));
    int coloured = 0, samples = 0;
    for (double t = 0.35; t <= 0.95; t += 0.05, ++samples) {
      const Eigen::Vector2d q = a + t * (b - a);
      const Eigen::Vector3d c =
          png.pixel(static_cast<int>(std::lround(q.x())), static_cast<int>(std::lround(q.y())));
      const bool green = c.y() > c.x() + 0.3 && c.y() > c.z() + 0.3;
      const bool red = c.x() > c.y() + 0.4 && c.x() > c.z() + 0.4;
      coloured += line.hit ? green : red;
    }
    EXPECT_GE(coloured, samples * 8 / 10) << (line.hit ? "hit" : "miss") << " line";
  }
}

TEST(Renderer, EmptyViewIsAnErrorAndWritesNothing) {
  ScratchDir dir;
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  PictureSpec spec;
  spec.camera.view = "top";
  spec.camera.centre = Eigen::Vector3d(1000, 0, 1000);
  spec.camera.scale = 20;
  try {
    write_world_picture(sim, {}, dir / "empty.png", spec);
    FAIL() << "an empty view must not make a picture";
  } catch (const NothingToDraw& e) {
    EXPECT_NE(std::string(e.what()).find("nothing to draw in view top"), std::string::npos)
        << e.what();
  }
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.png"));
}

TEST(Renderer, TracksAndPartsReachTheScene) {
  Simulation sim = sixmat::testing::simulation_of(test::beam_world());
  WorldTracks tracks;
  tracks.record(sim);
  Eigen::Matrix3Xd raised = sim.positions().leftCols(sim.moving());
  raised.row(2).array() += 3;
  sim.set_positions(0, raised);
  tracks.record(sim);
  const Scene s = scene_of_world(sim, "t", tracks.tracks(sim));
  ASSERT_EQ(s.tracks.size(), 1u);
  EXPECT_EQ(s.tracks[0].name, "snake");
  ASSERT_EQ(s.tracks[0].points.cols(), 2);
  EXPECT_NEAR(s.tracks[0].points(2, 1) - s.tracks[0].points(2, 0), 3.0, 1e-12);
  EXPECT_EQ(s.species_names[s.species[19]], "snake: demo_head");
  EXPECT_EQ(s.species_names[s.species[0]], "snake: demo_body");
  EXPECT_EQ(s.species_names[s.species[sim.moving()]], "terrain");
}

}  // namespace
}  // namespace sixmat::viz
