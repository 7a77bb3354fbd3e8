// Shared by the viz tests: scratch folders, a chain entity that reports
// overlay lines and observables, and PNG pixels read back with Cairo.
#pragma once

#include <cairo.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <memory>
#include <string>

#include "scenes.h"

namespace sixmat::viz::test {

/// An empty folder for one test, removed at the end.
class ScratchDir {
 public:
  ScratchDir() {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    path_ = std::filesystem::temp_directory_path() /
            ("sixmat_viz_" + std::string(info->test_suite_name()) + "_" + info->name() + "_" +
             std::to_string(::getpid()));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() { std::filesystem::remove_all(path_); }
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }

 private:
  std::filesystem::path path_;
};

/// A chain (tests/support) whose last particle is a "head", that reports one
/// hit and one missed line from its first particle, and two observables.
class BeamChain : public sixmat::testing::ChainEntity {
 public:
  BeamChain() : ChainEntity(20, 0.5, 1.2, Eigen::Vector3d(5, 4, 12)) {}
  const char* part_name(int i) const override { return i == 19 ? "head" : "body"; }
  int overlay_count() const override { return 2; }
  OverlayLine overlay(int k) const override {
    OverlayLine l;
    l.from[0] = 5, l.from[1] = 4, l.from[2] = 12;
    l.to[0] = k == 0 ? 15 : -5, l.to[1] = 2, l.to[2] = k == 0 ? 20 : 4;
    l.hit = k == 0 ? 1 : 0;
    return l;
  }
  int observable_count() const override { return 2; }
  const char* observable_name(int k) const override { return k == 0 ? "phase" : "w_l"; }
  double observable(int k) const override { return k == 0 ? 1.0 : -1.0; }
};

/// A world of one BeamChain named "snake" over a 30 x 30 flat grid at y = 2.
inline std::unique_ptr<World> beam_world() {
  WorldBuilder b;
  b.add_entity("snake", "demo", std::make_shared<BeamChain>());
  b.add_terrain(
      "ground", "terrain",
      std::make_shared<sixmat::testing::PointsTerrain>(sixmat::testing::flat_points(30, 30)));
  return b.build(WorldSettings{});
}

/// A PNG read back; pixel(x, y) as 0..1 RGB.
class Png {
 public:
  explicit Png(const std::filesystem::path& file)
      : s_(cairo_image_surface_create_from_png(file.c_str())) {}
  ~Png() { cairo_surface_destroy(s_); }
  bool ok() const { return cairo_surface_status(s_) == CAIRO_STATUS_SUCCESS; }
  int width() const { return cairo_image_surface_get_width(s_); }
  int height() const { return cairo_image_surface_get_height(s_); }
  Eigen::Vector3d pixel(int x, int y) const {
    cairo_surface_flush(s_);
    const unsigned char* row =
        cairo_image_surface_get_data(s_) + y * cairo_image_surface_get_stride(s_);
    const std::uint32_t v = reinterpret_cast<const std::uint32_t*>(row)[x];
    return Eigen::Vector3d((v >> 16) & 255, (v >> 8) & 255, v & 255) / 255.0;
  }

 private:
  cairo_surface_t* s_;
};

}  // namespace sixmat::viz::test
