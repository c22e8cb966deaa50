// Output paths (util/output_path.h, util/atomic_file.h): links written through, pipes written
// as streams or refused, folders and sockets refused, outputs inside inputs refused, file modes
// kept, and temporaries of dead processes removed.
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/un.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <sstream>
#include <stdexcept>

#include "testing.h"
#include "util/atomic_file.h"
#include "util/output_path.h"

namespace hl {
namespace {

namespace fs = std::filesystem;

std::string read(const fs::path& p) {
  std::ifstream f(p, std::ios::binary);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

template <class F>
std::string errorOf(F f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

TEST(OutputPath, ASymbolicLinkIsWrittenThroughAndStays) {
  test::TempDir tmp;
  const fs::path target = tmp.path() / "real.csv", link = tmp.path() / "link.csv";
  std::ofstream(target) << "old";
  fs::create_symlink("real.csv", link);  // relative, as `ln -s` makes them
  writeFileAtomic(link, "new");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(read(target), "new");
  EXPECT_EQ(std::distance(fs::directory_iterator(tmp.path()), fs::directory_iterator()), 2);  // no temporary left
  // A chain of links: both links stay, the file at its end is replaced.
  fs::create_symlink("link.csv", tmp.path() / "link2.csv");
  writeFileAtomic(tmp.path() / "link2.csv", "newer");
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(tmp.path() / "link2.csv")));
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
  EXPECT_EQ(read(target), "newer");
}

TEST(OutputPath, ADanglingLinkIsRefusedNamingIt) {
  test::TempDir tmp;
  const fs::path link = tmp.path() / "link.csv";
  fs::create_symlink(tmp.path() / "missing" / "x.csv", link);
  const std::string e = errorOf([&] { writeFileAtomic(link, "x"); });
  EXPECT_NE(e.find(link.string()), std::string::npos) << e;
  EXPECT_NE(e.find("does not exist"), std::string::npos) << e;
  EXPECT_TRUE(fs::is_symlink(fs::symlink_status(link)));
}

TEST(OutputPath, APipeIsAStreamOnlyWhereAStreamIsMeant) {
  test::TempDir tmp;
  const fs::path fifo = tmp.path() / "pipe";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string e = errorOf([&] { resolveOutput("--out", fifo, OutputUse::File); });
  EXPECT_NE(e.find("--out " + fifo.string() + " is a named pipe"), std::string::npos) << e;
  auto reader = std::async(std::launch::async, [&] { return read(fifo); });
  writeOutput(fifo, "streamed\n");
  EXPECT_EQ(reader.get(), "streamed\n");
  EXPECT_TRUE(fs::is_fifo(fifo));  // not replaced by a regular file
  EXPECT_TRUE(resolveOutput("--out", "/dev/null", OutputUse::FileOrStream).stream);
  EXPECT_THROW(resolveOutput("--out", "/dev/null", OutputUse::File), std::invalid_argument);
}

TEST(OutputPath, FoldersAndSocketsAreRefused) {
  test::TempDir tmp;
  const std::string e = errorOf([&] { writeOutput(tmp.path(), "x"); });
  EXPECT_NE(e.find("is a folder, not a regular file"), std::string::npos) << e;
  const fs::path sock = tmp.path() / "s";
  const int fd = ::socket(AF_UNIX, SOCK_STREAM, 0);
  sockaddr_un addr{};
  addr.sun_family = AF_UNIX;
  std::snprintf(addr.sun_path, sizeof addr.sun_path, "%s", sock.c_str());
  ASSERT_EQ(::bind(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  const std::string s = errorOf([&] { writeOutput(sock, "x"); });
  ::close(fd);
  EXPECT_NE(s.find("is a socket"), std::string::npos) << s;
  EXPECT_TRUE(fs::is_socket(sock));
}

TEST(OutputPath, AReplacedFileKeepsItsMode) {
  test::TempDir tmp;
  const fs::path f = tmp.path() / "private.json";
  std::ofstream(f) << "old";
  fs::permissions(f, fs::perms::owner_read | fs::perms::owner_write);
  writeFileAtomic(f, "new");
  EXPECT_EQ(read(f), "new");
  EXPECT_EQ(fs::status(f).permissions() & fs::perms::all, fs::perms::owner_read | fs::perms::owner_write);
}

TEST(OutputPath, TemporariesOfDeadProcessesAreRemovedByTheNextWrite) {
  test::TempDir tmp;
  const long dead = test::deadPid();
  const fs::path out = tmp.path() / "field.csv";
  const fs::path stale = tmp.path() / (".field.csv.tmp-" + std::to_string(dead));
  const fs::path partial = tmp.path() / (".field.csv.partial-" + std::to_string(dead));
  const fs::path mine = tmp.path() / (".field.csv.partial-" + std::to_string(::getpid()));
  const fs::path other = tmp.path() / (".other.csv.tmp-" + std::to_string(dead));
  std::ofstream(stale) << "half";
  fs::create_directory(partial);
  std::ofstream(partial / "a.png") << "x";
  fs::create_directory(mine);      // a live process's (this one's): kept
  std::ofstream(other) << "half";  // another output's: not this write's business
  writeFileAtomic(out, "rows");
  EXPECT_FALSE(fs::exists(stale));
  EXPECT_FALSE(fs::exists(partial));
  EXPECT_TRUE(fs::exists(mine));
  EXPECT_TRUE(fs::exists(other));
  EXPECT_EQ(read(out), "rows");
  EXPECT_TRUE(processAlive(::getpid()));
  EXPECT_FALSE(processAlive(dead));
}

TEST(OutputPath, AFailedWriteLeavesNoTemporary) {
  test::TempDir tmp;
  const fs::path out = tmp.path() / "missing-folder" / "x.csv";
  const std::string e = errorOf([&] { writeFileAtomic(out, "x"); });
  EXPECT_NE(e.find("cannot write " + out.string()), std::string::npos) << e;
  EXPECT_TRUE(fs::is_empty(tmp.path()));
  // writeFileNew never replaces: a second write of the same name fails and keeps the first.
  writeFileNew(tmp.path() / "a.png", "first");
  EXPECT_THROW(writeFileNew(tmp.path() / "a.png", "second"), std::runtime_error);
  EXPECT_EQ(read(tmp.path() / "a.png"), "first");
}

TEST(OutputPath, OutputsInsideInputsAreRefused) {
  test::TempDir tmp;
  const fs::path ds = tmp.path() / "ds";
  fs::create_directories(ds / "sub");
  fs::create_symlink(ds, tmp.path() / "alias");
  EXPECT_TRUE(pathWithin(ds / "snapshots.csv", ds));
  EXPECT_TRUE(pathWithin(ds, ds));
  EXPECT_TRUE(pathWithin(ds / "sub" / ".." / "x", ds));
  EXPECT_TRUE(pathWithin(tmp.path() / "alias" / "x.csv", ds));   // through a link
  EXPECT_TRUE(pathWithin(ds / "new" / "deeper" / "x.csv", ds));  // not existing yet
  EXPECT_FALSE(pathWithin(tmp.path() / "ds2" / "x.csv", ds));    // a sibling with a common prefix
  EXPECT_FALSE(pathWithin(tmp.path(), ds));
  const std::string e = errorOf([&] { refuseOutputInside("--out", ds / "snapshots.csv", ds); });
  EXPECT_NE(e.find("--out " + (ds / "snapshots.csv").string() + " is inside the dataset " + ds.string()),
            std::string::npos)
      << e;
  const std::string same = errorOf([&] { refuseOutputInside("--out", tmp.path() / "alias", ds); });
  EXPECT_NE(same.find("is the dataset"), std::string::npos) << same;
  EXPECT_NO_THROW(refuseOutputInside("--out", tmp.path() / "out.csv", ds));
}

}  // namespace
}  // namespace hl
