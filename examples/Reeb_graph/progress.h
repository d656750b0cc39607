// Progress of the reeb_graph tool on stderr: the step and how far it is, shown only when the
// step has taken more than a second and stderr is a terminal (and --quiet is not given).

#ifndef REEB_GRAPH_EXAMPLE_PROGRESS_H
#define REEB_GRAPH_EXAMPLE_PROGRESS_H

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <mutex>
#include <string>
#include <thread>

#include <unistd.h>

// A thread wakes up five times a second and redraws one line "reeb_graph: <step> <x>% (<s> s)"
// when the current step has run for more than a second; the line is erased when the step ends.
class Progress_display
{
public:
  explicit Progress_display(bool quiet) : enabled_(!quiet && ::isatty(STDERR_FILENO) == 1)
  {
    if(enabled_) thread_ = std::thread([this] { loop(); });
  }
  ~Progress_display()
  {
    if(!enabled_) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
    erase();
  }
  Progress_display(const Progress_display&) = delete;
  Progress_display& operator=(const Progress_display&) = delete;

  // a new step (fraction < 0: unknown), or how far the current one is
  void step(const std::string& name, double fraction = -1)
  {
    if(!enabled_) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if(name != name_) { erase(); name_ = name; start_ = std::chrono::steady_clock::now(); }
    fraction_ = fraction;
  }
  void done() { step("", -1); }

private:
  void loop()
  {
    std::unique_lock<std::mutex> lock(mutex_);
    while(!stop_) {
      wake_.wait_for(lock, std::chrono::milliseconds(200));
      if(stop_) break;
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
      if(name_.empty() || seconds < 1) { if(shown_) erase(); continue; }
      char line[160];
      if(fraction_ >= 0)
        std::snprintf(line, sizeof line, "\rreeb_graph: %s %3.0f%% (%.0f s)\033[K", name_.c_str(), 100 * fraction_, seconds);
      else
        std::snprintf(line, sizeof line, "\rreeb_graph: %s... (%.0f s)\033[K", name_.c_str(), seconds);
      std::fputs(line, stderr);
      std::fflush(stderr);
      shown_ = true;
    }
  }
  void erase()
  {
    if(!shown_) return;
    std::fputs("\r\033[K", stderr);
    std::fflush(stderr);
    shown_ = false;
  }

  const bool enabled_;
  std::thread thread_;
  std::mutex mutex_;
  std::condition_variable wake_;
  bool stop_ = false, shown_ = false;
  std::string name_;
  double fraction_ = -1;
  std::chrono::steady_clock::time_point start_ = std::chrono::steady_clock::now();
};

#endif // REEB_GRAPH_EXAMPLE_PROGRESS_H
