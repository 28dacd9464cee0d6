// atomic_file: outputs are replaced whole or not at all.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "framework/output/atomic_file.hpp"
#include "test_output_scene.hpp"

namespace tlsph {
namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(OutputAtomic, TextIsWrittenAndNoTemporaryRemains) {
  testing::ScratchDir dir;
  const std::string path = dir.file("a.txt");
  writeTextAtomically(path, "first\n");
  writeTextAtomically(path, "second, longer content\n");
  EXPECT_EQ(slurp(path), "second, longer content\n");
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(OutputAtomic, TemporaryNameCarriesThePid) {
  EXPECT_EQ(temporaryPath("/x/y.vtu"), "/x/y.vtu.tmp-" + std::to_string(::getpid()));
}

TEST(OutputAtomic, WriterWritesToTheTemporaryNotTheTarget) {
  testing::ScratchDir dir;
  const std::string path = dir.file("b.bin");
  writeAtomically(path, [&](const std::string& tmp) {
    EXPECT_EQ(tmp, temporaryPath(path));
    EXPECT_FALSE(std::filesystem::exists(path));
    std::ofstream(tmp) << "data";
  });
  EXPECT_EQ(slurp(path), "data");
}

// A writer that dies half-way (exception after writing part of the file): the previous
// complete file is untouched and the partial temporary is removed.
TEST(OutputAtomic, ThrowingWriterLeavesThePreviousFileUntouched) {
  testing::ScratchDir dir;
  const std::string path = dir.file("c.csv");
  writeTextAtomically(path, "complete,file\n1,2\n");
  EXPECT_THROW(writeAtomically(path,
                               [](const std::string& tmp) {
                                 std::ofstream out(tmp);
                                 out << "trunc";
                                 out.flush();
                                 throw std::runtime_error("simulated crash mid-write");
                               }),
               std::runtime_error);
  EXPECT_EQ(slurp(path), "complete,file\n1,2\n");
  EXPECT_TRUE(dir.temporaries().empty());
}

TEST(OutputAtomic, UnwritableDirectoryNamesTheFile) {
  testing::ScratchDir dir;
  const std::string path = dir.file("missing/sub/d.txt");
  try {
    writeTextAtomically(path, "x");
    FAIL() << "expected an error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("missing/sub/d.txt"), std::string::npos) << e.what();
  }
}

TEST(OutputAtomic, AppendRecordAddsWholeLines) {
  testing::ScratchDir dir;
  const std::string path = dir.file("h.csv");
  writeTextAtomically(path, "a\n");
  appendRecord(path, "b\n");
  appendRecord(path, "c\n");
  EXPECT_EQ(slurp(path), "a\nb\nc\n");
  EXPECT_THROW(appendRecord(dir.file("absent.csv"), "x\n"), std::runtime_error);
}

}  // namespace
}  // namespace tlsph
