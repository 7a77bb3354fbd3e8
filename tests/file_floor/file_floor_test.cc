// The file floor's promises (support/), each against the file a hostile
// user would plant: a FIFO, a symbolic link, a link to a folder outside, a
// file where a folder belongs.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <string>

#include "bounded_read.h"
#include "exit_codes.h"
#include "file_write.h"
#include "output_folder.h"
#include "run_lock.h"
#include "sixmat/errors.h"
#include "thread_count.h"

namespace sixmat {
namespace {

namespace fs = std::filesystem;

class FileFloor : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("sixmat_file_floor_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "outside");
    fs::create_directories(dir_ / "out");
    put(dir_ / "outside/precious.txt", "precious\n");
  }
  void TearDown() override { fs::remove_all(dir_); }
  static void put(const fs::path& f, const std::string& text) { std::ofstream(f) << text; }
  static std::string text_of(const fs::path& f) {
    std::ifstream in(f);
    return std::string(std::istreambuf_iterator<char>(in), {});
  }
  std::string precious() const { return text_of(dir_ / "outside/precious.txt"); }
  int temporaries() const {
    int n = 0;
    for (const auto& e : fs::recursive_directory_iterator(dir_))
      n += e.path().filename().string().find(".tmp.") != std::string::npos;
    return n;
  }
  fs::path dir_;
};

template <class F>
std::string error_of(F&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST_F(FileFloor, AWholeFileReplacesARegularFileAtomically) {
  put(dir_ / "out/a.csv", "old");
  write_file_durably(dir_ / "out/a.csv", "new");
  EXPECT_EQ(text_of(dir_ / "out/a.csv"), "new");
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(FileFloor, AFifoIsNeitherWrittenNorReplaced) {
  const fs::path fifo = dir_ / "out/fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_NE(error_of([&] { write_file_durably(fifo, "x"); }).find("is a FIFO, not a regular file"),
            std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  const OutputFolder out(dir_ / "out", false);
  EXPECT_THROW(out.write_file("fifo", "x"), OutputPathError);
  // Opened for appending (a metrics file, a trajectory): refused, never blocking for a reader.
  EXPECT_NE(error_of([&] { out.open_for_writing("fifo", true); }).find("is a FIFO"),
            std::string::npos);
  EXPECT_LT(std::chrono::steady_clock::now() - t0, std::chrono::seconds(5));
  EXPECT_TRUE(fs::is_fifo(fifo));
  EXPECT_EQ(temporaries(), 0);
}

TEST_F(FileFloor, ALinkIsNeitherFollowedNorReplaced) {
  const fs::path link = dir_ / "out/link.csv";
  fs::create_symlink(dir_ / "outside/precious.txt", link);
  EXPECT_NE(error_of([&] {
              write_file_durably(link, "x");
            }).find("is a symbolic link, not a regular file"),
            std::string::npos);
  const OutputFolder out(dir_ / "out", false);
  EXPECT_NE(
      error_of([&] { out.write_file("link.csv", "x"); }).find("link.csv is a symbolic link (to "),
      std::string::npos);
  // A folder link inside the output folder leads nowhere either.
  fs::create_directory_symlink(dir_ / "outside", dir_ / "out/escape");
  EXPECT_NE(
      error_of([&] { out.write_file("escape/p.png", "x"); }).find("escape is a symbolic link"),
      std::string::npos);
  EXPECT_NE(error_of([&] {
              out.open_for_writing("escape/t.csv", false);
            }).find("escape is a symbolic link"),
            std::string::npos);
  EXPECT_TRUE(fs::is_symlink(link));
  EXPECT_EQ(precious(), "precious\n");
  EXPECT_EQ(std::distance(fs::directory_iterator(dir_ / "outside"), fs::directory_iterator()), 1);
}

TEST_F(FileFloor, AnOutputFolderUnderAFileIsNamed) {
  put(dir_ / "afile", "text");
  const std::string why = error_of([&] { OutputFolder(dir_ / "afile/sub", false); });
  EXPECT_NE(why.find((dir_ / "afile/sub").string() + ": cannot create the output folder: " +
                     (dir_ / "afile").string() + " is a file, not a folder"),
            std::string::npos)
      << why;
}

TEST_F(FileFloor, ReadsRefuseAFifoWithoutWaiting) {
  const fs::path fifo = dir_ / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0644), 0);
  EXPECT_NE(error_of([&] {
              read_bounded_file(fifo, 100, "the sweep file");
            }).find("a pipe (FIFO), not a regular file"),
            std::string::npos);
  EXPECT_THROW(regular_file_size(fifo, "the trajectory"), FileReadError);
  EXPECT_THROW(regular_file_size(dir_, "the trajectory"), FileReadError);
  put(dir_ / "t.xyz", "12345");
  EXPECT_EQ(regular_file_size(dir_ / "t.xyz", "the trajectory"), 5u);
}

TEST(ThreadCount, ZeroToTheLimitIsTakenTheRestRefused) {
  EXPECT_EQ(checked_thread_count(0, "--threads"), 0);
  EXPECT_EQ(checked_thread_count(1, "--threads"), 1);
  EXPECT_EQ(checked_thread_count(kMaxThreads, "--threads"), 256);
  for (long long k : {-1LL, 257LL, 1000LL, -2147483649LL}) {
    EXPECT_FALSE(thread_count_problem(k).empty()) << k;
    EXPECT_THROW(checked_thread_count(k, "--threads"), InputError) << k;
  }
  EXPECT_EQ(thread_count_problem(-1),
            "'threads' = -1 is out of range: it must be between 0 and 256 (0: automatic)");
}

TEST(ExitCodes, BadInputIsTwoTheRestOne) {
  EXPECT_EQ(exit_code_of(InputError({"w.toml:1:1: x"})), kExitBadInput);
  EXPECT_EQ(exit_code_of(CheckpointError("c")), kExitBadInput);
  EXPECT_EQ(exit_code_of(OutputPathError("o")), kExitBadInput);
  EXPECT_EQ(exit_code_of(LockError("l")), kExitBadInput);
  EXPECT_EQ(exit_code_of(FileReadError("f", false, 0)), kExitBadInput);
  EXPECT_EQ(exit_code_of(SimulationError("diverged")), kExitRuntimeFailure);
  EXPECT_EQ(exit_code_of(std::runtime_error("disk full")), kExitRuntimeFailure);
}

}  // namespace
}  // namespace sixmat
