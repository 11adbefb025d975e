// RunFiles (core/io/run_files.hpp): outputs refused before any computation when they would
// overwrite an input or each other, written together at commit, removed otherwise; temporaries
// removed on SIGTERM (core/io/temp_registry.hpp).
#include "core/io/run_files.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <functional>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <sys/wait.h>
#include <unistd.h>

#include "core/io/temp_registry.hpp"
#include "core/util/errors.hpp"

namespace fs = std::filesystem;

namespace vizir {
namespace {

fs::path freshDir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / ("vizir_run_files_" + std::to_string(::getpid())) / name;
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool hasTemporary(const fs::path& dir) {
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().filename().string().find(".tmp.") != std::string::npos) return true;
  return false;
}

std::string refusal(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(RunFiles, RefusesAnOutputThatIsAnInputByIdentity) {
  const fs::path d = freshDir("identity");
  std::ofstream(d / "m.json") << "scenario";
  fs::create_symlink(d / "m.json", d / "link.json");
  fs::create_hard_link(d / "m.json", d / "hard.json");
  fs::create_directories(d / "sub");
  for (const fs::path& out : {d / "m.json", d / "link.json", d / "hard.json", d / "sub" / ".." / "m.json"}) {
    RunFiles files;
    files.input((d / "m.json").string());
    const std::string why = refusal([&] { files.output("out", out.string()); });
    EXPECT_NE(why.find("option --out " + out.string() + ": is an input of this run"), std::string::npos)
        << out << ": " << why;
  }
  EXPECT_EQ(slurp(d / "m.json"), "scenario");
  EXPECT_FALSE(hasTemporary(d));
}

TEST(RunFiles, RefusesTwoOutputsInOneFileEvenBeforeItExists) {
  const fs::path d = freshDir("twice");
  fs::create_directories(d / "sub");
  RunFiles files;
  files.output("out", (d / "x.csv").string());
  const std::string why = refusal([&] { files.output("summary", (d / "sub" / ".." / "x.csv").string()); });
  EXPECT_NE(why.find("is also the output of --out"), std::string::npos) << why;
}

TEST(RunFiles, RefusesNamesThatCannotBeWritten) {
  const fs::path d = freshDir("names");
  RunFiles files;
  EXPECT_NE(refusal([&] { files.output("out", ""); }).find("the file name is empty"), std::string::npos);
  EXPECT_NE(refusal([&] { files.output("out", d.string()); }).find("is a directory"), std::string::npos);
  EXPECT_NE(refusal([&] { files.output("out", (d / "no" / "x.csv").string()); }).find("does not exist"),
            std::string::npos);
  EXPECT_NE(refusal([&] { checkInputFile(d.string()); }).find("is a directory, not a file"), std::string::npos);
}

TEST(RunFiles, WritesEveryOutputTogetherOrNone) {
  const fs::path d = freshDir("together");
  {
    RunFiles files;
    files.output("out", (d / "a.csv").string());
    files.output("summary", (d / "b.json").string());
    files.write((d / "a.csv").string(), "a\n");
    files.write((d / "b.json").string(), "{}\n");
    EXPECT_FALSE(fs::exists(d / "a.csv"));  // not before commit
    files.commit();
  }
  EXPECT_EQ(slurp(d / "a.csv"), "a\n");
  EXPECT_EQ(slurp(d / "b.json"), "{}\n");
  {
    RunFiles files;  // an error before commit (a throw, a cancel): nothing appears
    files.output("out", (d / "c.csv").string());
    files.write((d / "c.csv").string(), "c\n");
  }
  EXPECT_FALSE(fs::exists(d / "c.csv"));
  // A failed write (/dev/full: "disk full") is found before any output is renamed.
  if (fs::exists("/dev/full")) {
    RunFiles files;
    files.output("out", (d / "d.csv").string());
    files.output("summary", "/dev/full");
    files.write((d / "d.csv").string(), "d\n");
    files.write("/dev/full", std::string(1 << 16, 'x'));
    EXPECT_THROW(files.commit(), std::runtime_error);
  }
  EXPECT_FALSE(fs::exists(d / "d.csv"));
  EXPECT_FALSE(hasTemporary(d));
}

TEST(RunFiles, SigtermRemovesTheTemporaries) {
  const fs::path d = freshDir("sigterm");
  const pid_t pid = ::fork();
  if (pid == 0) {  // child: a run with two open outputs, then SIGTERM
    RunFiles files;
    files.output("out", (d / "a.csv").string());
    files.output("summary", (d / "b.json").string());
    files.write((d / "a.csv").string(), "partial");
    std::raise(SIGTERM);
    std::_Exit(0);  // not reached
  }
  int status = 0;
  ASSERT_EQ(::waitpid(pid, &status, 0), pid);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_EQ(WTERMSIG(status), SIGTERM);  // the default action still ends the process
  EXPECT_TRUE(fs::is_empty(d)) << "temporaries left after SIGTERM";
}

}  // namespace
}  // namespace vizir
