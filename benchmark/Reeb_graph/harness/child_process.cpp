// Copyright (c) 2026 The Reeb_graph developers.
// SPDX-License-Identifier: GPL-3.0-or-later

#include "child_process.h"

#include "format.h"
#include "measurement.h"

#include <malloc.h>
#include <poll.h>
#include <sched.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <stdexcept>

namespace bench {

namespace {

bool write_all(int fd, const std::string& s)
{
  std::size_t done = 0;
  while(done < s.size()) {
    const ssize_t w = ::write(fd, s.data() + done, s.size() - done);
    if(w < 0) { if(errno == EINTR) continue; return false; }
    done += std::size_t(w);
  }
  return true;
}

int children_cpu = -1;

} // namespace

std::optional<int> pin_children_to_cpu(int cpu)
{
  if(cpu != any_cpu) {
    cpu_set_t allowed;
    if(sched_getaffinity(0, sizeof allowed, &allowed) != 0) return std::nullopt;
    if(cpu == first_cpu)
      for(cpu = 0; cpu < CPU_SETSIZE && !CPU_ISSET(cpu, &allowed); ++cpu) {}
    if(cpu < 0 || cpu >= CPU_SETSIZE || !CPU_ISSET(cpu, &allowed)) return std::nullopt;
  }
  children_cpu = cpu;
  return cpu;
}

Child_result run_in_child(const std::function<void(Kv&)>& job, double budget_s, double mem_limit_gb, bool all_cpus)
{
  int fds[2];
  if(pipe(fds) != 0) { Child_result r; r.status = "error"; r.message = "pipe failed"; return r; }
  std::cout.flush(); std::cerr.flush(); std::fflush(nullptr);
  malloc_trim(0);   // the parent's free heap pages are not part of the child's baseline either
  const pid_t pid = fork();
  if(pid < 0) { Child_result r; r.status = "error"; r.message = "fork failed"; return r; }
  if(pid == 0) {
    ::close(fds[0]);
    if(children_cpu != any_cpu && !all_cpus) {
      cpu_set_t one;
      CPU_ZERO(&one);
      CPU_SET(children_cpu, &one);
      sched_setaffinity(0, sizeof one, &one);
    }
    if(mem_limit_gb > 0) {
      const long vm_kb = status_kb("VmSize:");
      struct rlimit rl;
      rl.rlim_cur = rl.rlim_max = rlim_t(vm_kb) * 1024 + rlim_t(mem_limit_gb * 1073741824.0);
      setrlimit(RLIMIT_AS, &rl);
    }
    std::string out;
    try {
      Kv kv;
      job(kv);
      out = kv.os.str() + "status ok\n";
    } catch(const std::bad_alloc&) {
      out = "status oom\nmessage out of memory (cap " + std::to_string(mem_limit_gb) + " GB above the parent)\n";
    } catch(const std::exception& e) {
      out = "status error\nmessage " + one_line(e.what()) + "\n";
    }
    write_all(fds[1], out);
    ::close(fds[1]);
    _exit(0);
  }
  ::close(fds[1]);
  Child_result r;
  std::string data;
  const double deadline = now_seconds() + budget_s;
  bool stopped = false;
  char buf[1 << 16];
  for(;;) {
    const double left = deadline - now_seconds();
    if(left <= 0) { stopped = true; break; }
    struct pollfd p = {fds[0], POLLIN, 0};
    const int k = poll(&p, 1, int(std::min(left, 1.0) * 1000) + 1);
    if(k < 0) { if(errno == EINTR) continue; break; }
    if(k == 0) continue;
    const ssize_t got = ::read(fds[0], buf, sizeof buf);
    if(got < 0) { if(errno == EINTR) continue; break; }
    if(got == 0) break;
    data.append(buf, std::size_t(got));
  }
  if(stopped) kill(pid, SIGKILL);
  ::close(fds[0]);
  int st = 0;
  struct rusage ru;
  std::memset(&ru, 0, sizeof ru);
  wait4(pid, &st, 0, &ru);
  r.maxrss_kb = long(ru.ru_maxrss);
  std::istringstream in(data);
  std::string line;
  while(std::getline(in, line)) {
    const auto sp = line.find(' ');
    if(sp == std::string::npos) r.kv[line] = "";
    else r.kv[line.substr(0, sp)] = line.substr(sp + 1);
  }
  if(stopped) { r.status = "stopped"; r.message = "stopped past " + std::to_string(int(budget_s)) + " s"; }
  else if(WIFSIGNALED(st)) {
    r.status = "crashed";
    std::ostringstream os;
    os << strsignal(WTERMSIG(st)) << " at a peak resident set of " << std::fixed << std::setprecision(1)
       << double(r.maxrss_kb) / 1048576.0 << " GB";
    if(mem_limit_gb > 0) os << " (address space capped at " << mem_limit_gb << " GB above the parent: probably out of memory)";
    r.message = os.str();
  }
  else if(r.kv.count("status")) { r.status = r.kv["status"]; r.message = r.kv["message"]; }
  else { r.status = "crashed"; r.message = "no result"; }
  return r;
}

} // namespace bench
