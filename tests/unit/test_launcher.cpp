// The `tlsph` launcher (app/launcher.c): it runs `tlsph-main` from its own directory with the
// same arguments and environment, glibc's huge-page malloc tunable added
// unless the user named it or set TLSPH_HUGE_PAGES=0, and says what is missing if there is no
// tlsph-main beside it. Reference: what a stand-in tlsph-main (a shell script beside a copy of
// the launcher) records of its arguments and environment. (The copy runs from the system's
// temp directory: a temp directory mounted noexec fails these tests with exit code 126.)
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "framework/huge_pages_tunable.h"
#include "scratch_path.hpp"

namespace {

namespace fs = std::filesystem;

struct Launch {
  int exitCode;
  std::string recorded;  // what the stand-in wrote: one line per argument, then the variable
  std::string stderrText;
};

class LauncherTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = tlsph::testing::scratchPath(info->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    fs::copy_file(TLSPH_BINARY, dir_ / "tlsph");
    fs::permissions(dir_ / "tlsph", fs::perms::owner_all);
  }
  void TearDown() override { fs::remove_all(dir_); }
  // A tlsph-main that records "$0" (its path: a script does not see the argv[0] it was given)
  // and its arguments, one per line, then GLIBC_TUNABLES, and exits with `code`.
  void standIn(int code) {
    std::ofstream f(dir_ / "tlsph-main");
    f << "#!/bin/sh\n"
         "for a in \"$0\" \"$@\"; do echo \"arg:$a\"; done > \"" << (dir_ / "recorded").string()
      << "\"\n"
         "echo \"tunables:${GLIBC_TUNABLES-<unset>}\" >> \"" << (dir_ / "recorded").string()
      << "\"\n"
         "exit " << code << "\n";
    f.close();
    fs::permissions(dir_ / "tlsph-main", fs::perms::owner_all);
  }
  // Runs the launcher copy with `env` (shell assignments) and the arguments `args` (quoted).
  Launch run(const std::string& env, const std::string& args) {
    const std::string cmd = "cd '" + dir_.string() + "' && env -u GLIBC_TUNABLES -u " +
                            "TLSPH_HUGE_PAGES " + env + " ./tlsph " + args + " 2> stderr.txt";
    const int status = std::system(cmd.c_str());
    Launch l{WIFEXITED(status) ? WEXITSTATUS(status) : -1, read("recorded"), read("stderr.txt")};
    fs::remove(dir_ / "recorded");
    return l;
  }
  std::string read(const std::string& name) const {
    std::ifstream f(dir_ / name);
    std::stringstream s;
    s << f.rdbuf();
    return s.str();
  }
  fs::path dir_;
};

TEST_F(LauncherTest, RunsTlsphMainWithTheArgumentsAndTheHugePageTunable) {
  standIn(3);
  const Launch l = run("", "run 'a case.yaml' --set x=1");
  EXPECT_EQ(l.exitCode, 3);  // tlsph-main's own: the launcher is replaced, not a parent
  EXPECT_EQ(l.recorded,
            "arg:" + (dir_ / "tlsph-main").string() +
                "\narg:run\narg:a case.yaml\narg:--set\narg:x=1\n"
                "tunables:glibc.malloc.hugetlb=1\n");
}

TEST_F(LauncherTest, KeepsTheUsersTunablesAndHonoursTheOptOut) {
  standIn(0);
  EXPECT_NE(run("GLIBC_TUNABLES=glibc.malloc.check=0", "x").recorded.find(
                "tunables:glibc.malloc.check=0:glibc.malloc.hugetlb=1\n"),
            std::string::npos);
  EXPECT_NE(run("GLIBC_TUNABLES=glibc.malloc.hugetlb=0", "x").recorded.find(
                "tunables:glibc.malloc.hugetlb=0\n"),
            std::string::npos);
  EXPECT_NE(run("TLSPH_HUGE_PAGES=0", "x").recorded.find("tunables:<unset>\n"),
            std::string::npos);
  EXPECT_NE(run("TLSPH_HUGE_PAGES=1", "x").recorded.find("tunables:glibc.malloc.hugetlb=1\n"),
            std::string::npos);
  EXPECT_NE(run("GLIBC_TUNABLES=", "x").recorded.find("tunables:glibc.malloc.hugetlb=1\n"),
            std::string::npos);
}

// The decision itself (framework/huge_pages_tunable.h), which tlsph-main's own re-execution
// uses too: the same cases, without a process.
TEST(HugePageTunable, AddedUnlessOptedOutOrNamed) {
  EXPECT_TRUE(tlsphShouldRequestHugePages(nullptr, nullptr));
  EXPECT_TRUE(tlsphShouldRequestHugePages("", "1"));
  EXPECT_TRUE(tlsphShouldRequestHugePages("glibc.malloc.check=0", nullptr));
  EXPECT_FALSE(tlsphShouldRequestHugePages(nullptr, "0"));
  EXPECT_FALSE(tlsphShouldRequestHugePages("glibc.malloc.hugetlb=0", nullptr));
  for (const char* current : {static_cast<const char*>(nullptr), "", "glibc.malloc.check=0"}) {
    char* value = tlsphTunablesWithHugePages(current);
    ASSERT_NE(value, nullptr);
    EXPECT_EQ(std::string(value), current && *current
                                      ? std::string(current) + ":glibc.malloc.hugetlb=1"
                                      : std::string("glibc.malloc.hugetlb=1"));
    std::free(value);
  }
  const std::string longValue(5000, 'a');  // longer than any fixed buffer would be
  char* value = tlsphTunablesWithHugePages(longValue.c_str());
  ASSERT_NE(value, nullptr);
  EXPECT_EQ(std::string(value), longValue + ":glibc.malloc.hugetlb=1");
  std::free(value);
}

TEST_F(LauncherTest, NamesTheMissingProgram) {
  const Launch l = run("", "--version");
  EXPECT_EQ(l.exitCode, 127);
  EXPECT_NE(l.stderrText.find((dir_ / "tlsph-main").string()), std::string::npos)
      << l.stderrText;
  EXPECT_NE(l.stderrText.find("copy tlsph-main"), std::string::npos) << l.stderrText;
}

}  // namespace
