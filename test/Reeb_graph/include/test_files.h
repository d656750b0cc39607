// Files for the tests that read and write them: a private temporary folder, removed at exit,
// and whole-file writes and reads.

#ifndef REEB_GRAPH_TEST_FILES_H
#define REEB_GRAPH_TEST_FILES_H

#include "test_harness.h"

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace test_files {

namespace fs = std::filesystem;

// One folder per test process (pid and a random number: processes may run at once).
struct Temp_dir
{
  fs::path dir;
  Temp_dir()
  {
    std::random_device rd;
    dir = fs::temp_directory_path() /
          ("reeb_graph_test_" + std::to_string(::getpid()) + "_" + std::to_string(rd() % 1000000));
    fs::create_directories(dir);
  }
  ~Temp_dir() { std::error_code ec; fs::remove_all(dir, ec); }
};

inline const fs::path& tmp_dir() { static Temp_dir d; return d.dir; }

// Writes `bytes` to tmp_dir()/name and returns the path.
inline std::string write_file(const std::string& name, const std::string& bytes)
{
  const fs::path p = tmp_dir() / name;
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), std::streamsize(bytes.size()));
  return p.string();
}

inline std::string read_bytes(const std::string& path)
{
  std::ifstream in(path, std::ios::binary);
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

} // namespace test_files

#endif
