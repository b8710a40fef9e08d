// The one checked writer against hostile folders (issue 30): temporaries of unique names made
// with O_EXCL | O_NOFOLLOW (a planted FILE.partial, file or symbolic link, is never followed),
// two writers of one file never splice it, a failed write removes its temporary, a killed
// writer leaves no half file; the overlap check, the folder lock and run ids.

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "rubble/core/file.hpp"
#include "test_support.hpp"

namespace rubble {
namespace {

namespace fs = std::filesystem;

std::set<std::string> names_in(const fs::path& dir) {
  std::set<std::string> out;
  for (const auto& e : fs::directory_iterator(dir)) out.insert(e.path().filename().string());
  return out;
}

std::string read(const fs::path& p) { return read_file_text(p, 1u << 30).value(); }

TEST(FileWriter, APlantedPartialFileOrLinkIsNeverFollowedNorTouched) {
  const auto dir = test::scratch_dir("writer-planted");
  // The old writer opened a.png.partial with O_TRUNC and followed a link there to any file.
  ASSERT_TRUE(write_file_text(dir / "victim.txt", "the user's data"));
  fs::create_symlink(dir / "victim.txt", dir / "a.png.partial");
  ASSERT_TRUE(write_file_text(dir / "b.txt.partial", "another user's file"));
  fs::create_symlink(dir / "nowhere", dir / "c.txt.partial");  // dangling: O_CREAT would make it
  ASSERT_TRUE(write_file_text(dir / "a.png", "picture"));
  ASSERT_TRUE(write_file_text(dir / "b.txt", "text"));
  ASSERT_TRUE(write_file_text(dir / "c.txt", "more"));
  EXPECT_EQ(read(dir / "victim.txt"), "the user's data");
  EXPECT_EQ(read(dir / "a.png"), "picture");
  EXPECT_EQ(read(dir / "b.txt"), "text");
  EXPECT_EQ(read(dir / "c.txt"), "more");
  EXPECT_TRUE(fs::is_symlink(dir / "a.png.partial"));
  EXPECT_EQ(read(dir / "b.txt.partial"), "another user's file");
  EXPECT_FALSE(fs::exists(dir / "nowhere"));
  EXPECT_EQ(names_in(dir), (std::set<std::string>{"victim.txt", "a.png.partial", "b.txt.partial", "c.txt.partial",
                                                  "a.png", "b.txt", "c.txt"}))
      << "no temporary is left beside a written file";
  fs::remove_all(dir);
}

TEST(FileWriter, TwoWritersOfOneFileNeverSpliceIt) {
  const auto dir = test::scratch_dir("writer-race");
  const fs::path target = dir / "cost.json";
  // Different lengths: a splice of the two (the old shared FILE.partial) is neither.
  const std::string a(3u << 20, 'a'), b((2u << 20) + 17, 'b');
  for (int round = 0; round < 10; ++round) {
    bool ok_a = false, ok_b = false;
    std::thread ta([&] { ok_a = write_file_text(target, a).ok(); });
    std::thread tb([&] { ok_b = write_file_text(target, b).ok(); });
    ta.join();
    tb.join();
    EXPECT_TRUE(ok_a && ok_b);
    const std::string got = read(target);
    EXPECT_TRUE(got == a || got == b) << "round " << round << ": a file of " << got.size() << " bytes, neither writer's";
  }
  EXPECT_EQ(names_in(dir), std::set<std::string>{"cost.json"});
  fs::remove_all(dir);
}

// A write that fails half-way (here the file size limit: EFBIG) keeps the old file and leaves
// no temporary, in a child process so the limit stays there.
TEST(FileWriter, AFailedWriteKeepsTheOldFileAndRemovesItsTemporary) {
  const auto dir = test::scratch_dir("writer-efbig");
  ASSERT_TRUE(write_file_text(dir / "report.md", "old report"));
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::signal(SIGXFSZ, SIG_IGN);
    const rlimit limit{4096, 4096};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    const auto r = write_file_text(dir / "report.md", std::string(100000, 'x'));
    ::_exit(!r && r.error().message.find("File too large") != std::string::npos ? 0 : 1);
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0) << "the write must fail with the reason";
  EXPECT_EQ(read(dir / "report.md"), "old report");
  EXPECT_EQ(names_in(dir), std::set<std::string>{"report.md"});
  fs::remove_all(dir);
}

// A writer killed (SIGKILL) at any moment leaves the old file or the new one, whole, and no
// temporary: the bytes go to a file of no name (O_TMPFILE) until they are complete and synced.
TEST(FileWriter, AKilledWriterLeavesNoHalfFileAndNoTemporary) {
  const auto dir = test::scratch_dir("writer-kill");
  const int probe = ::open(dir.c_str(), O_TMPFILE | O_WRONLY | O_CLOEXEC, 0644);
  if (probe < 0) GTEST_SKIP() << "this file system has no O_TMPFILE; the named temporary is the fallback";
  ::close(probe);
  const std::string big(16u << 20, 'k');
  ASSERT_TRUE(write_file_text(dir / "frames.csv", big));
  int leftovers = 0;
  for (int kill_after_ms : {5, 20, 45}) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      for (;;)
        if (!write_file_text(dir / "frames.csv", big)) ::_exit(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms));
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFSIGNALED(status));
    EXPECT_EQ(fs::file_size(dir / "frames.csv"), big.size());
    for (const std::string& name : names_in(dir))
      if (name != "frames.csv") {
        // Only the microseconds between naming a complete temporary and its rename can leave
        // one (about one kill in a thousand), and then whole: never half a file.
        EXPECT_EQ(fs::file_size(dir / name), big.size()) << name;
        ++leftovers;
        fs::remove(dir / name);
      }
  }
  EXPECT_LE(leftovers, 1) << "a kill while writing must leave no temporary";
  fs::remove_all(dir);
}

TEST(FileWriter, OverlappingOutputsAreRefusedNamingBoth) {
  const auto dir = test::scratch_dir("writer-overlap");
  fs::create_directories(dir / "out");
  fs::create_symlink(dir / "out", dir / "link");
  ASSERT_TRUE(write_file_text(dir / "scene.json", "{}"));
  fs::create_hard_link(dir / "scene.json", dir / "hard.json");
  const std::vector<NamedPath> outputs{{"the run's cost.json", dir / "out" / "cost.json"},
                                       {"the run's screenshot.png", dir / "out" / "screenshot.png"}};
  EXPECT_TRUE(check_outputs_distinct(outputs, {{"the scene file", dir / "scene.json"}}));
  for (const fs::path& record : {dir / "out" / "cost.json", dir / "out" / ".." / "out" / "screenshot.png",
                                 dir / "link" / "cost.json"}) {
    auto with = outputs;
    with.push_back({"--record", record});
    auto r = check_outputs_distinct(with);
    ASSERT_FALSE(r) << record;
    EXPECT_NE(r.error().message.find("--record " + record.string() + " is the same file as the run's"), std::string::npos)
        << r.error().message;
  }
  auto onto_input = check_outputs_distinct({{"--record", dir / "hard.json"}}, {{"the scene file", dir / "scene.json"}});
  ASSERT_FALSE(onto_input);
  EXPECT_NE(onto_input.error().message.find("which this run reads"), std::string::npos) << onto_input.error().message;
  fs::remove_all(dir);
}

TEST(FileWriter, AFolderLockKeepsASecondHolderOutAndEndsWithItsHolder) {
  const auto dir = test::scratch_dir("writer-lock");
  {
    auto first = FolderLock::acquire(dir, "a perception session");
    ASSERT_TRUE(first) << first.error().message;
    auto second = FolderLock::acquire(dir, "a perception session");
    ASSERT_FALSE(second);
    EXPECT_NE(second.error().message.find("another rubble process is using this folder for a perception session"),
              std::string::npos)
        << second.error().message;
    // Another process is refused too (flock is per open file, so a fork's own open conflicts).
    const pid_t pid = ::fork();
    if (pid == 0) ::_exit(FolderLock::acquire(dir, "x") ? 1 : 0);
    int status = 0;
    ::waitpid(pid, &status, 0);
    EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0);
  }
  EXPECT_TRUE(FolderLock::acquire(dir, "a perception session")) << "released with its holder";
  EXPECT_TRUE(names_in(dir).empty()) << "the lock adds no file";
  auto missing = FolderLock::acquire(dir / "missing", "x");
  EXPECT_FALSE(missing);
  fs::remove_all(dir);
}

TEST(FileWriter, RunIdsMadeInOneSecondAreAllDifferent) {
  std::set<std::string> ids;
  for (int i = 0; i < 2000; ++i) ids.insert(unique_run_id());
  EXPECT_EQ(ids.size(), 2000u);
  // And across processes started together (same second; the pid and the random bits differ).
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  std::vector<pid_t> children;
  for (int c = 0; c < 3; ++c) {
    const pid_t pid = ::fork();
    if (pid == 0) {
      const std::string id = unique_run_id() + "\n";
      (void)!::write(fds[1], id.data(), id.size());
      ::_exit(0);
    }
    children.push_back(pid);
  }
  ::close(fds[1]);
  for (const pid_t pid : children) ::waitpid(pid, nullptr, 0);
  std::string text;
  char buf[512];
  for (ssize_t n; (n = ::read(fds[0], buf, sizeof buf)) > 0;) text.append(buf, static_cast<std::size_t>(n));
  ::close(fds[0]);
  std::set<std::string> from_children;
  for (std::size_t at = 0, nl; (nl = text.find('\n', at)) != std::string::npos; at = nl + 1)
    from_children.insert(text.substr(at, nl - at));
  EXPECT_EQ(from_children.size(), 3u) << text;
}

}  // namespace
}  // namespace rubble
