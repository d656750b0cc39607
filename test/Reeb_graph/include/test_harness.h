// A minimal test harness: TEST_CASE registers a function, CHECK records failures,
// main() runs the cases (all, or those whose name contains argv[1]) and ends with
// the line "N passed, N failed" that CI reads.
#ifndef REEB_GRAPH_TEST_HARNESS_H
#define REEB_GRAPH_TEST_HARNESS_H

#include <CGAL/Reeb_graph/Reeb_graph_types.h>

#include <chrono>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace test_harness {

struct Case { std::string name; std::function<void()> run; };
inline std::vector<Case>& cases() { static std::vector<Case> c; return c; }
inline int& failures_in_case() { static int n = 0; return n; }
struct Registrar { Registrar(const char* n, std::function<void()> f) { cases().push_back({n, std::move(f)}); } };

inline void report_failure(const char* file, int line, const std::string& what)
{
  ++failures_in_case();
  std::cerr << file << ":" << line << ": CHECK failed: " << what << std::endl;
}

// Runs f and returns the message of the Reeb_graph_error it throws ("" if none; another
// exception type is a failure).
template <class F>
std::string error_of(F&& f)
{
  try { f(); }
  catch(const CGAL::Reeb_graph_error& e) { return std::string(e.what()).empty() ? "(empty message)" : e.what(); }
  catch(const std::exception& e) { report_failure(__FILE__, __LINE__, std::string("not a Reeb_graph_error: ") + e.what()); return "(wrong type)"; }
  return "";
}

// Directory of the shared real meshes, or "" when absent (tests using it then skip).
inline std::string shared_mesh_dir()
{
  const char* env = std::getenv("REEB_GRAPH_SHARED_MESHES");
  std::vector<std::string> candidates;
  if(env) candidates.push_back(env);
#ifdef REEB_GRAPH_SOURCE_DIR
  candidates.push_back(std::string(REEB_GRAPH_SOURCE_DIR) + "/../shared/data/meshes");
#endif
  for(const std::string& d : candidates) {
    std::ifstream probe(d + "/MANIFEST.tsv");
    if(probe) return d;
  }
  return "";
}

inline int run_all(int argc, char** argv)
{
  const std::string filter = argc > 1 ? argv[1] : "";
  int passed = 0, failed = 0;
  for(const Case& c : cases()) {
    if(!filter.empty() && c.name.find(filter) == std::string::npos) continue;
    failures_in_case() = 0;
    const auto t0 = std::chrono::steady_clock::now();
    try { c.run(); }
    catch(const std::exception& e) { report_failure(c.name.c_str(), 0, std::string("exception: ") + e.what()); }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if(failures_in_case() == 0) { ++passed; std::cout << "[pass] " << c.name << " (" << s << " s)" << std::endl; }
    else { ++failed; std::cout << "[FAIL] " << c.name << " (" << failures_in_case() << " checks failed)" << std::endl; }
  }
  std::cout << passed << " passed, " << failed << " failed" << std::endl;
  return failed == 0 && passed > 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

} // namespace test_harness

#define RG_CONCAT2(a, b) a##b
#define RG_CONCAT(a, b) RG_CONCAT2(a, b)
#define TEST_CASE(name)                                                                   \
  static void RG_CONCAT(test_fn_, __LINE__)();                                            \
  static test_harness::Registrar RG_CONCAT(test_reg_, __LINE__)(name, &RG_CONCAT(test_fn_, __LINE__)); \
  static void RG_CONCAT(test_fn_, __LINE__)()

#define CHECK(cond) do { if(!(cond)) test_harness::report_failure(__FILE__, __LINE__, #cond); } while(0)
// A CHECK that prints a context string when it fails.
#define CHECK_CTX(cond, ctx) do { if(!(cond)) test_harness::report_failure(__FILE__, __LINE__, \
  std::string(#cond) + "  [" + (ctx) + "]"); } while(0)
#define CHECK_EQUAL(a, b) do { const auto& va_ = (a); const auto& vb_ = (b); if(!(va_ == vb_)) { \
  std::ostringstream os_; os_ << #a << " == " << #b << " (" << va_ << " vs " << vb_ << ")";             \
  test_harness::report_failure(__FILE__, __LINE__, os_.str()); } } while(0)

#define TEST_MAIN() int main(int argc, char** argv) { return test_harness::run_all(argc, argv); }

#endif
