// The output folder (-o): --overwrite deletes a folder recursively, so it must only ever delete
// one that tlsph wrote, and never the case file or the working directory. Found by an audit:
// `-o . --overwrite` deleted the case file and every other file of the working directory.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "framework/errors.hpp"
#include "framework/output/output_folder.hpp"
#include "scratch_path.hpp"

namespace fs = std::filesystem;
using tlsph::InputError;
using tlsph::kOutputFolderMarker;
using tlsph::prepareOutputFolder;

namespace {

// A fresh folder holding the given files (name -> content).
fs::path folderWith(const std::string& name, const std::vector<std::string>& files) {
  const fs::path d = tlsph::testing::scratchPath(name);
  fs::remove_all(d);
  fs::create_directories(d);
  for (const auto& f : files) std::ofstream(d / f) << "content of " << f << "\n";
  return d;
}

std::string messageOf(const std::string& dir, bool overwrite, const std::string& caseFile = "") {
  try {
    prepareOutputFolder(dir, overwrite, caseFile);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(OutputFolder, NewFolderIsCreatedAndMarked) {
  const fs::path d = tlsph::testing::scratchPath("new_out");
  fs::remove_all(d);
  prepareOutputFolder(d.string(), false, "");
  EXPECT_TRUE(fs::is_directory(d));
  EXPECT_TRUE(fs::exists(d / kOutputFolderMarker));
}

TEST(OutputFolder, NonEmptyFolderNeedsOverwrite) {
  const fs::path d = folderWith("occupied", {kOutputFolderMarker, "history.csv"});
  const std::string m = messageOf(d.string(), false);
  EXPECT_NE(m.find("exists and is not empty"), std::string::npos) << m;
  EXPECT_NE(m.find("--overwrite"), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(d / "history.csv"));
}

TEST(OutputFolder, OverwriteReplacesAFolderTlsphWrote) {
  // Marked by a run of this version, or a summary.json of an older version's run.
  for (const std::string& sign : {std::string(kOutputFolderMarker), std::string("summary.json")}) {
    const fs::path d = folderWith("ours", {sign, "history.csv"});
    fs::create_directories(d / "frames");
    std::ofstream(d / "frames" / "rod_000000.vtu") << "frame";
    prepareOutputFolder(d.string(), true, "");
    EXPECT_FALSE(fs::exists(d / "history.csv")) << sign;
    EXPECT_FALSE(fs::exists(d / "frames")) << sign;
    EXPECT_TRUE(fs::exists(d / kOutputFolderMarker)) << sign;
  }
}

TEST(OutputFolder, OverwriteRefusesAFolderTlsphDidNotWrite) {
  const fs::path d = folderWith("theirs", {"notes.txt", "history.csv"});
  const std::string m = messageOf(d.string(), true);
  EXPECT_NE(m.find("-o " + d.string()), std::string::npos) << m;
  EXPECT_NE(m.find("replaces only a folder tlsph wrote"), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(d / "notes.txt"));
  EXPECT_TRUE(fs::exists(d / "history.csv"));
}

TEST(OutputFolder, OverwriteNeverDeletesTheCaseFile) {
  // Even a marked folder: the case file inside it would go with it.
  const fs::path d = folderWith("holds_case", {kOutputFolderMarker, "case.yaml"});
  const std::string m = messageOf(d.string(), true, (d / "case.yaml").string());
  EXPECT_NE(m.find("would delete the case file"), std::string::npos) << m;
  EXPECT_TRUE(fs::exists(d / "case.yaml"));
}

TEST(OutputFolder, OverwriteNeverDeletesTheWorkingDirectory) {
  const fs::path d = folderWith("cwd", {kOutputFolderMarker, "keep.txt"});
  fs::create_directories(d / "sub");
  const fs::path before = fs::current_path();
  fs::current_path(d / "sub");
  const std::string asDot = messageOf("..", true);  // a folder holding the working directory
  const std::string asPath = messageOf(d.string(), true);
  fs::current_path(before);
  EXPECT_NE(asDot.find("would delete the working directory"), std::string::npos) << asDot;
  EXPECT_NE(asPath.find("would delete the working directory"), std::string::npos) << asPath;
  EXPECT_TRUE(fs::exists(d / "keep.txt"));
}

TEST(OutputFolder, AFileIsNotAFolder) {
  const fs::path d = folderWith("has_file", {"afile"});
  const std::string m = messageOf((d / "afile").string(), true);
  EXPECT_NE(m.find("found a file, expected an output folder"), std::string::npos) << m;
  EXPECT_TRUE(fs::is_regular_file(d / "afile"));
}

TEST(OutputFolder, UncreatableFolderIsAnInputError) {
  const std::string m = messageOf("/proc/tlsph_cannot_be_here", false);
  EXPECT_NE(m.find("-o /proc/tlsph_cannot_be_here: cannot prepare the output folder"),
            std::string::npos)
      << m;
}
