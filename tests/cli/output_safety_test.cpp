// Commands never lose data through their outputs: an output equal to or inside the dataset
// being read is refused before any work, `convert --force` never deletes its source, stale
// partial folders of killed runs are removed (and said so), and a folder or pipe given as a
// file output is refused while `match --out` streams into a pipe.
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <map>
#include <sstream>

#include "cli_runner.h"
#include "testing.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

// Every file under `dir` with its bytes: what must stay unchanged.
std::map<std::string, std::string> contents(const fs::path& dir) {
  std::map<std::string, std::string> m;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) m[fs::relative(e.path(), dir).string()] = test::readText(e.path());
  return m;
}

class OutputSafety : public ::testing::Test {
 protected:
  void SetUp() override {
    ds_ = tmp_.path() / "lab";
    fs::copy(test::sourceRoot() / "datasets/lab-stereo", ds_, fs::copy_options::recursive);
    before_ = contents(ds_);
  }
  void expectDatasetUnchanged() { EXPECT_EQ(contents(ds_), before_); }
  std::string ds() const { return ds_.string(); }

  test::TempDir tmp_;
  fs::path ds_;
  std::map<std::string, std::string> before_;
};

TEST_F(OutputSafety, MatchRefusesOutputsInsideTheDataset) {
  for (const auto& [option, file] :
       {std::pair{"--out", "snapshots.csv"}, std::pair{"--draw", "g_0_0_strip.png"}, std::pair{"--out", "new.json"}}) {
    const auto r = test::runCli({"match", ds(), "--home", "home", "--current", "g_0_0", option, (ds_ / file).string()});
    EXPECT_EQ(r.code, 2) << option << " " << file;
    EXPECT_NE(r.err.find(std::string(option) + " " + (ds_ / file).string() + " is inside the dataset"),
              std::string::npos)
        << r.err;
  }
  expectDatasetUnchanged();
  EXPECT_FALSE(fs::exists(ds_ / "new.json"));
}

TEST_F(OutputSafety, FieldAndPlaybackRefuseOutputsInsideTheDataset) {
  for (const fs::path& out : {ds_ / "snapshots.csv", ds_ / "results" / "field.csv"}) {
    const auto r = test::runCli({"field", ds(), "--home", "home", "--method", "rigid", "--out", out.string()});
    EXPECT_EQ(r.code, 2) << out;
    EXPECT_NE(r.err.find("is inside the dataset"), std::string::npos) << r.err;
  }
  const auto plot = test::runCli({"field", ds(), "--home", "home", "--method", "rigid", "--out",
                                  (tmp_.path() / "f.csv").string(), "--plot", (ds_ / "q.svg").string()});
  EXPECT_EQ(plot.code, 2);
  EXPECT_NE(plot.err.find("--plot " + (ds_ / "q.svg").string() + " is inside the dataset"), std::string::npos)
      << plot.err;
  const auto pb = test::runCli({"playback", ds(), "--home", "home", "--start", "g_0_0", "--method", "rigid", "--out",
                                (ds_ / "run").string(), "--no-cache"});
  EXPECT_EQ(pb.code, 2);
  EXPECT_NE(pb.err.find("is inside the dataset"), std::string::npos) << pb.err;
  expectDatasetUnchanged();
  EXPECT_FALSE(fs::exists(ds_ / "results"));
  EXPECT_FALSE(fs::exists(ds_ / "run"));
  EXPECT_FALSE(fs::exists(tmp_.path() / "f.csv"));
}

TEST_F(OutputSafety, ConvertNeverTouchesItsSource) {
  // DST = the folder holding SRC, with --force: replacing it would delete SRC.
  const auto parent = test::runCli({"convert", ds(), tmp_.path().string(), "--force"});
  EXPECT_EQ(parent.code, 2);
  EXPECT_NE(parent.err.find("contains the source dataset"), std::string::npos) << parent.err;
  const auto inside = test::runCli({"convert", ds(), (ds_ / "copy").string()});
  EXPECT_EQ(inside.code, 2);
  EXPECT_NE(inside.err.find("is inside the source dataset"), std::string::npos) << inside.err;
  const auto same = test::runCli({"convert", ds(), ds(), "--force"});
  EXPECT_EQ(same.code, 2);
  EXPECT_NE(same.err.find("is the source dataset"), std::string::npos) << same.err;
  expectDatasetUnchanged();
  // --force replaces a dataset folder, never a file or a link.
  const fs::path file = tmp_.path() / "notes.txt";
  std::ofstream(file) << "mine";
  const auto f = test::runCli({"convert", ds(), file.string(), "--force"});
  EXPECT_EQ(f.code, 2);
  EXPECT_NE(f.err.find("is a regular file, not a dataset folder"), std::string::npos) << f.err;
  EXPECT_EQ(test::readText(file), "mine");
}

TEST_F(OutputSafety, StalePartialFoldersOfKilledRunsAreRemovedAndSaid) {
  const long dead = test::deadPid();
  const fs::path out = tmp_.path() / "native";
  const fs::path partial = tmp_.path() / (".native.partial-" + std::to_string(dead));
  const fs::path old = tmp_.path() / (".native.old-" + std::to_string(dead));
  fs::create_directories(partial);
  std::ofstream(partial / "home_strip.png") << "half an image";
  fs::create_directories(old);
  const auto r = test::runCli({"convert", ds(), out.string(), "--quiet"});
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_FALSE(fs::exists(old));
  EXPECT_NE(r.err.find("convert: removed " + partial.string() + ", left by an interrupted run"), std::string::npos)
      << r.err;
  EXPECT_TRUE(fs::exists(out / "dataset.yaml"));
  for (const auto& e : fs::directory_iterator(tmp_.path()))
    EXPECT_NE(e.path().filename().string().front(), '.') << "debris: " << e.path();
}

TEST_F(OutputSafety, FileOutputsRefuseFoldersAndPipesAndMatchStreamsIntoAPipe) {
  const fs::path dir = tmp_.path() / "adir";
  fs::create_directory(dir);
  const auto f = test::runCli({"field", ds(), "--home", "home", "--method", "rigid", "--out", dir.string()});
  EXPECT_EQ(f.code, 2);
  EXPECT_NE(f.err.find("--out " + dir.string() + " is a folder"), std::string::npos) << f.err;
  const fs::path fifo = tmp_.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const auto p = test::runCli({"field", ds(), "--home", "home", "--method", "rigid", "--out", fifo.string()});
  EXPECT_EQ(p.code, 2);
  EXPECT_NE(p.err.find("--out " + fifo.string() + " is a named pipe"), std::string::npos) << p.err;
  EXPECT_TRUE(fs::is_fifo(fifo));
  // match --out is a single file a user may pipe on: written as a stream.
  auto reader = std::async(std::launch::async, [&] { return test::readText(fifo); });
  const auto m = test::runCli({"match", ds(), "--home", "home", "--current", "g_0_0", "--out", fifo.string()});
  EXPECT_EQ(m.code, 0) << m.err;
  EXPECT_NE(reader.get().find("\"matches\""), std::string::npos);
  EXPECT_TRUE(fs::is_fifo(fifo));
  // A link to a file: written through, the link stays.
  const fs::path real = tmp_.path() / "real.json", link = tmp_.path() / "link.json";
  std::ofstream(real) << "{}";
  fs::create_symlink(real, link);
  const auto l = test::runCli({"match", ds(), "--home", "home", "--current", "g_0_0", "--out", link.string()});
  EXPECT_EQ(l.code, 0) << l.err;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_NE(test::readText(real).find("\"matches\""), std::string::npos);
}

}  // namespace
}  // namespace hl
