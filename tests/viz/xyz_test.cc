// Extended XYZ as sixmat writes it, read back by sixmat's own reader and by ASE.
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "simulation_of.h"
#include "sixmat/trajectory_writer.h"
#include "viz_test_util.h"
#include "xyz_reader.h"

namespace sixmat::viz {
namespace {

using test::ScratchDir;

/// Writes `frames` frames of the chain scene, `every` steps apart; keeps every written state.
std::vector<Eigen::Matrix3Xd> write_chain_trajectory(
    const std::filesystem::path& file, int frames, int every,
    std::vector<Eigen::Matrix3Xd>* velocities = nullptr) {
  Simulation sim = sixmat::testing::simulation_of(sixmat::testing::chain_scene(400));
  TrajectoryWriter out(file, false);
  std::vector<Eigen::Matrix3Xd> states;
  for (int f = 0; f < frames; ++f) {
    if (f > 0) sim.step(every);
    out.write_frame(sim);
    states.push_back(sim.positions());
    if (velocities) velocities->push_back(sim.velocities());
  }
  return states;
}

double relative(double a, double b) { return std::abs(a - b) / std::max(1.0, std::abs(b)); }

TEST(XyzReader, RoundTripThroughSixmatsWriter) {
  ScratchDir dir;
  const auto file = dir / "chain.xyz";
  std::vector<Eigen::Matrix3Xd> vel;
  const std::vector<Eigen::Matrix3Xd> states = write_chain_trajectory(file, 4, 25, &vel);
  EXPECT_EQ(XyzReader::count_frames(file), 4);

  XyzReader reader(file);
  XyzFrame f;
  int frames = 0;
  while (reader.next(f)) {
    ASSERT_LT(frames, 4);
    EXPECT_EQ(f.index, frames);
    EXPECT_EQ(f.step, 25 * frames);
    EXPECT_NEAR(f.time, 0.25 * frames, 1e-12);
    ASSERT_EQ(f.size(), 62);  // the moving particles; terrain apart
    for (int k = 0; k < f.size(); ++k) {
      EXPECT_EQ(reader.entity_names()[f.entity[k]], "chain");
      EXPECT_EQ(f.local[k], k);
      EXPECT_EQ(reader.species_names()[f.species[k]], "test_body");
      for (int d = 0; d < 3; ++d) {
        EXPECT_LE(relative(f.pos(d, k), states[frames](d, k)), 1e-9)
            << "frame " << frames << " particle " << k;
        EXPECT_LE(relative(f.vel(d, k), vel[frames](d, k)), 1e-9);
      }
    }
    // The terrain comes from chain_terrain.xyz, which the frames name, and stays.
    ASSERT_EQ(reader.terrain().size(), states[0].cols() - 62);
    for (int k = 0; k < reader.terrain().size(); ++k) {
      for (int d = 0; d < 3; ++d)
        EXPECT_LE(relative(reader.terrain().pos(d, k), states[0](d, 62 + k)), 1e-9);
    }
    ++frames;
  }
  EXPECT_EQ(frames, 4);
}

/// A Python with ASE importable, or "" (PATH's python3 may be a virtualenv without it).
std::string python_with_ase() {
  for (const char* py : {"python3", "/usr/bin/python3"}) {
    const std::string cmd = std::string(py) + " -c 'import ase.io' >/dev/null 2>&1";
    if (std::system(cmd.c_str()) == 0) return py;
  }
  return "";
}

TEST(XyzReader, AseReadsSixmatsTrajectories) {
  const std::string py = python_with_ase();
  if (py.empty()) GTEST_SKIP() << "python3 with ASE (python3-ase) is not installed";
  ScratchDir dir;
  const auto file = dir / "chain.xyz";
  const auto states = write_chain_trajectory(file, 3, 20);
  const auto script = dir / "read.py";
  std::ofstream(script)
      << "import sys, ase.io\n"
         "frames = ase.io.read(sys.argv[1], index=':')\n"
         "print(len(frames))\n"
         "for a in frames:\n"
         "    print(len(a), ' '.join(repr(float(x)) for x in a.positions[:62].ravel()))\n";
  const std::string cmd = py + " " + script.string() + " " + file.string() + " 2>&1";
  FILE* pipe = ::popen(cmd.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string out;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, pipe)) out += buf;
  ASSERT_EQ(::pclose(pipe), 0) << "ASE could not read the trajectory (ASE takes the species column "
                                  "as chemical symbols; sixmat's part names belong in part:S:1):\n"
                               << out;
  std::istringstream in(out);
  int frames = 0;
  in >> frames;
  ASSERT_EQ(frames, 3) << out;
  for (int f = 0; f < frames; ++f) {
    int count = 0;
    in >> count;
    EXPECT_EQ(count, 62) << "frame " << f;  // the same particles in every frame, terrain apart
    for (int k = 0; k < 62; ++k) {
      for (int d = 0; d < 3; ++d) {
        double x = 0;
        in >> x;
        EXPECT_LE(relative(x, states[f](d, k)), 1e-9) << "frame " << f << " particle " << k;
      }
    }
  }
}

std::string read_error(const std::string& text, const std::filesystem::path& file) {
  std::ofstream(file) << text;
  try {
    XyzReader r(file);
    XyzFrame f;
    while (r.next(f)) {
    }
  } catch (const XyzError& e) {
    return e.what();
  }
  return "";
}

TEST(XyzReader, ErrorsNameFileAndLine) {
  ScratchDir dir;
  const auto file = dir / "bad.xyz";
  const std::string head = "Properties=species:S:1:pos:R:3 step=0\n";
  EXPECT_EQ(read_error("2\n" + head + "a 1 2 3\nb 1 2\n", file),
            file.string() + ":4: expected 4 columns, found 3");
  EXPECT_EQ(read_error("2\n" + head + "a 1 2 3\nb 1 y 3\n", file),
            file.string() + ":4: position 'y' is not a number");
  EXPECT_EQ(read_error("3\n" + head + "a 1 2 3\n", file),
            file.string() + ":3: frame 0 (line 1) ends after 1 of its 3 particle rows");
  EXPECT_EQ(read_error("two\n", file),
            file.string() + ":1: expected the particle count of frame 0, found 'two'");
  EXPECT_EQ(read_error("1\nProperties=species:S:1:pos:R:2\na 1 2\n", file),
            file.string() + ":2: Properties: 'pos' must be R:3, not R:2");
  EXPECT_NE(read_error("1\nProperties=pos:R:3\n1 2 3\n", file).find("lacks species"),
            std::string::npos);
  EXPECT_THROW(XyzReader(dir / "missing.xyz"), XyzError);
}

TEST(XyzReader, PartColumnNamesTheKindAndBlankLinesAreSkipped) {
  ScratchDir dir;
  const auto file = dir / "ase_style.xyz";
  std::ofstream(file)
      << "2\nProperties=species:S:1:pos:R:3:part:S:1 step=7 time=0.07 pbc=\"F F F\"\n"
         "X 1 2 3 roller_wheel\nX 4 5 6 terrain\n\n"
         "1\nProperties=species:S:1:pos:R:3:part:S:1 step=8\nX 1.5 2 3 roller_wheel\n\n";
  XyzReader r(file);
  XyzFrame f;
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f.step, 7);
  ASSERT_EQ(f.size(), 1);
  EXPECT_EQ(r.species_names()[f.species[0]], "roller_wheel");
  EXPECT_EQ(r.terrain().size(), 1);
  ASSERT_TRUE(r.next(f));
  EXPECT_EQ(f.step, 8);
  EXPECT_DOUBLE_EQ(f.pos(0, 0), 1.5);
  EXPECT_EQ(r.terrain().size(), 1);
  EXPECT_FALSE(r.next(f));
}

// The rows' numbers read back to the state's doubles, bit for bit, in the
// fewest digits that do (no trailing digits beyond them), and the velocities
// are written twice (velo, then momenta), the same text.
TEST(XyzReader, RowsHoldTheStateToTheBit) {
  ScratchDir dir;
  const auto file = dir / "chain.xyz";
  std::vector<Eigen::Matrix3Xd> vel;
  const auto states = write_chain_trajectory(file, 2, 30, &vel);
  std::ifstream in(file);
  std::string line;
  for (int skip = 0; skip < 62 + 2 + 2; ++skip) std::getline(in, line);  // frame 0 and the next header
  int moving = 0;
  for (int k = 0; k < 62; ++k) {
    ASSERT_TRUE(std::getline(in, line));
    std::istringstream row(line);
    std::string species, field;
    row >> species;
    std::vector<std::string> numbers;
    for (int c = 0; c < 9 && row >> field; ++c) numbers.push_back(field);
    ASSERT_EQ(numbers.size(), 9u) << line;
    for (int d = 0; d < 3; ++d) {
      const std::string& p = numbers[static_cast<std::size_t>(d)];
      const std::string& v = numbers[static_cast<std::size_t>(3 + d)];
      EXPECT_EQ(std::strtod(p.c_str(), nullptr), states[1](d, k)) << line;
      EXPECT_EQ(std::strtod(v.c_str(), nullptr), vel[1](d, k)) << line;
      EXPECT_EQ(numbers[static_cast<std::size_t>(6 + d)], v) << line;
      char shortest[40];
      for (int digits = 1; digits <= 17; ++digits) {  // the fewest digits %g needs to read back
        std::snprintf(shortest, sizeof shortest, "%.*g", digits, states[1](d, k));
        if (std::strtod(shortest, nullptr) == states[1](d, k)) break;
      }
      const auto digits_of = [](const std::string& s) {
        std::size_t n = 0;
        for (char c : s.substr(0, s.find_first_of("eE"))) n += c >= '0' && c <= '9';
        return n;
      };
      EXPECT_LE(digits_of(p), digits_of(shortest) + 1) << p << " against " << shortest;
      if (vel[1](d, k) != 0.0) ++moving;
    }
  }
  EXPECT_GT(moving, 0);
}

TEST(XyzReader, RefusesANetcdfTrajectorySayingSo) {
  ScratchDir dir;
  const auto file = dir / "run.xyz";
  std::ofstream(file, std::ios::binary) << std::string("CDF\x02\0\0\0\x01", 8);
  try {
    XyzReader r(file);
    FAIL() << "read a NetCDF file as XYZ";
  } catch (const XyzError& e) {
    EXPECT_NE(std::string(e.what()).find("is a NetCDF trajectory"), std::string::npos) << e.what();
  }
}

TEST(XyzReader, TheTerrainFileIsWrittenOnceWithIdsAfterTheMovingParticles) {
  ScratchDir dir;
  const auto file = dir / "chain.xyz";
  const auto states = write_chain_trajectory(file, 3, 10);
  ASSERT_TRUE(std::filesystem::exists(dir / "chain_terrain.xyz"));
  std::ifstream in(file);
  std::string count, header;
  std::getline(in, count);
  std::getline(in, header);
  EXPECT_EQ(count, "62");
  EXPECT_NE(header.find("Properties=species:S:1:pos:R:3:velo:R:3:momenta:R:3:masses:R:1:id:I:1:"
                        "radius:R:1:part_id:I:1:part:S:1:entity_id:I:1:entity:S:1:local:I:1 "),
            std::string::npos)
      << header;
  EXPECT_NE(header.find(" terrain_file=chain_terrain.xyz "), std::string::npos) << header;
  std::string row;
  std::getline(in, row);
  // species H (part type 1), momenta = velo, mass 1, id 0, radius 1, part 1, entity 0.
  EXPECT_EQ(row.substr(0, 2), "H ") << row;
  EXPECT_NE(row.find(" 1 0 1 1 test_body 0 chain 0"), std::string::npos) << row;
  // The terrain file: one frame of the static particles, ids from 62 on.
  XyzReader t(dir / "chain_terrain.xyz");
  XyzFrame f;
  ASSERT_TRUE(t.next(f));
  EXPECT_EQ(f.size(), 0);
  EXPECT_EQ(t.terrain().size(), states[0].cols() - 62);
  EXPECT_FALSE(t.next(f));
  std::ifstream tin(dir / "chain_terrain.xyz");
  std::getline(tin, count);
  std::getline(tin, header);
  std::getline(tin, row);
  EXPECT_EQ(row.substr(0, 3), "He ") << row;  // the terrain's type follows the parts'
  EXPECT_NE(row.find(" 62 1 2 terrain -1 terrain 0"), std::string::npos) << row;
}

// Files written before the momenta column (velocities in `vel`, the
// terrain in the first frame only) read as before; a missing terrain file
// is a warning, not an error.
TEST(XyzReader, ReadsOlderFilesAndMissesATerrainFileGently) {
  ScratchDir dir;
  const auto old_file = dir / "old.xyz";
  std::ofstream(old_file)
      << "2\nProperties=species:S:1:pos:R:3:vel:R:3:part:S:1:entity:S:1:local:I:1 step=0 terrain=T\n"
         "X 1 2 3 0.5 0 0 worm_body worm 0\nX 4 5 6 0 0 0 terrain terrain 0\n"
         "1\nProperties=species:S:1:pos:R:3:vel:R:3:part:S:1:entity:S:1:local:I:1 step=5 terrain=F\n"
         "X 1.5 2 3 0.25 0 0 worm_body worm 0\n";
  XyzReader r(old_file);
  XyzFrame f;
  ASSERT_TRUE(r.next(f));
  EXPECT_DOUBLE_EQ(f.vel(0, 0), 0.5);
  ASSERT_TRUE(r.next(f));
  EXPECT_DOUBLE_EQ(f.vel(0, 0), 0.25);
  EXPECT_EQ(r.terrain().size(), 1);
  EXPECT_TRUE(r.terrain_warning().empty());

  const auto lost = dir / "lost.xyz";
  std::ofstream(lost) << "1\nProperties=species:S:1:pos:R:3:momenta:R:3 step=0 terrain_file=gone.xyz\n"
                         "X 1 2 3 7 0 0\n";
  XyzReader l(lost);
  ASSERT_TRUE(l.next(f));
  EXPECT_DOUBLE_EQ(f.vel(0, 0), 7.0);
  EXPECT_EQ(l.terrain().size(), 0);
  EXPECT_NE(l.terrain_warning().find("gone.xyz: the trajectory's terrain file is missing"), std::string::npos)
      << l.terrain_warning();
  const auto sneaky = dir / "sneaky.xyz";
  std::ofstream(sneaky) << "1\nProperties=species:S:1:pos:R:3 terrain_file=../../etc/passwd\nX 1 2 3\n";
  XyzReader n(sneaky);
  ASSERT_TRUE(n.next(f));
  EXPECT_NE(n.terrain_warning().find("is not a file name in the trajectory's folder"), std::string::npos);
}

TEST(XyzReader, CommentLinePairs) {
  const auto kv = parse_comment_line("Properties=species:S:1 step=3 pbc=\"F F F\" flag");
  ASSERT_EQ(kv.size(), 4u);
  EXPECT_EQ(kv[0].second, "species:S:1");
  EXPECT_EQ(kv[1].first, "step");
  EXPECT_EQ(kv[2].second, "F F F");
  EXPECT_EQ(kv[3].first, "flag");
}

}  // namespace
}  // namespace sixmat::viz
