// Runs the trussmorph binary (TRUSSMORPH_CLI) as a child process for CLI tests, capturing its
// stdout, stderr and exit status; ScratchDir gives each test a directory for the files it writes.
//   ScratchDir dir;  CliRun run = runTrussmorph({"generate", "tower", "3", "-o", dir.file("t.json")});
//   CHECK(run.status == 0);  CHECK(run.err.empty());
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

#ifndef TRUSSMORPH_CLI
#error "run_cli.hpp needs TRUSSMORPH_CLI, the path of the trussmorph binary (see tests/CMakeLists.txt)"
#endif

namespace trussmorph::testing {

inline const std::string kTestData = TRUSSMORPH_TEST_DATA;  // tests/data

// A fresh empty directory under the system temp directory, removed with its contents.
class ScratchDir {
 public:
  ScratchDir() {
    std::string pattern = (std::filesystem::temp_directory_path() / "trussmorph-test-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
    path_ = pattern;
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;
  ~ScratchDir() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }

  const std::filesystem::path& path() const { return path_; }
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

struct CliRun {
  int status = -1;  // the exit status, or 128 + signal number when killed by a signal
  std::string out;
  std::string err;
};

// `arg` as one word for /bin/sh.
inline std::string shellQuote(const std::string& arg) {
  std::string quoted = "'";
  for (char c : arg) quoted += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return quoted + "'";
}

inline std::string readWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Writes `text` as the whole file (bytes as they are).
inline void writeWholeFile(const std::filesystem::path& path, const std::string& text) {
  std::ofstream(path, std::ios::binary) << text;
}

// Runs `trussmorph args...` with stdin from /dev/null and waits for it.
inline CliRun runTrussmorph(const std::vector<std::string>& args) {
  const ScratchDir capture;
  std::string command = shellQuote(TRUSSMORPH_CLI);
  for (const std::string& a : args) command.append(" ").append(shellQuote(a));
  command.append(" </dev/null >").append(shellQuote(capture.file("stdout")));
  command.append(" 2>").append(shellQuote(capture.file("stderr")));
  const int raw = std::system(command.c_str());
  if (raw == -1) throw std::runtime_error("cannot run: " + command);
  CliRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  run.out = readWholeFile(capture.file("stdout"));
  run.err = readWholeFile(capture.file("stderr"));
  return run;
}

}  // namespace trussmorph::testing
