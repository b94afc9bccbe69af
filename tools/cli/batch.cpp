// `osm run DIR`: every scenario below DIR, each in its own `osm run FILE --quiet --progress`
// process (up to --jobs at once), with a progress bar (the scenarios running, their sim time,
// the ETA from the sim seconds done so far), a summary table — pass/fail (or the signal that
// ended a run), sim seconds, wall seconds, real-time factor — and, with --junit, a JUnit XML file
// for CI systems (each run's narrative in its <system-out>). Wall time is read here, outside every
// engine: each scenario's run stays deterministic.
#include "tools/cli/batch.hpp"
#include "engine/base/errors.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <fcntl.h>
#include <poll.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include "engine/base/output_file.hpp"
#include "engine/base/utf8.hpp"
#include "sim/scenario.hpp"
#include "tools/cli/scenario_files.hpp"

namespace osm::cli {
namespace {

using Clock = std::chrono::steady_clock;

struct Job {
  std::string file;
  double duration_s = 0;  // of the run and the runs it comes after
  pid_t pid = -1;
  int out = -1;            // the child's stdout
  std::string pending;     // a partial line
  double sim_s = 0;        // progress of the run now going
  double done_runs_s = 0;  // earlier runs of an `after:` chain, finished
  Clock::time_point started;
  double wall_s = 0;
  int status = -1;  // the child's exit status once it ended (2 if a signal ended it)
  int signal = 0;   // the signal that ended it, if one did
  std::vector<std::string> failed;  // its FAILED lines
  std::string summary;              // its last line ("N of M expectations met; …")
  std::string output;               // everything it printed but progress: its narrative
};

double chain_duration(const sim::Scenario& s) {
  double d = s.duration_s;
  for (const sim::Scenario* a = s.after.get(); a != nullptr; a = a->after.get()) d += a->duration_s;
  return d;
}

void start(Job& j, const BatchOptions& o) {
  int fds[2];
  // (close-on-exec: a run inherits no other run's pipe, only its own as stdout and stderr)
  if (pipe2(fds, O_CLOEXEC) != 0) {
    throw RuntimeError(std::string("cannot make a pipe: ") + std::strerror(errno));
  }
  j.started = Clock::now();
  j.pid = fork();
  if (j.pid < 0) throw RuntimeError("cannot start a process");
  if (j.pid == 0) {
    dup2(fds[1], STDOUT_FILENO);
    dup2(fds[1], STDERR_FILENO);
    close(fds[0]);
    close(fds[1]);
    std::vector<std::string> args = {"osm", "run", j.file, "--progress"};
    if (o.seed) args.insert(args.end(), {"--seed", std::to_string(*o.seed)});
    std::vector<char*> argv;
    for (auto& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    execv("/proc/self/exe", argv.data());
    _exit(127);
  }
  close(fds[1]);
  j.out = fds[0];
}

// One line the child printed.
void take(Job& j, const std::string& line) {
  double now = 0, of = 0;
  if (std::sscanf(line.c_str(), "@progress %lf %lf", &now, &of) == 2) {
    if (now < j.sim_s) j.done_runs_s += j.sim_s;  // the next run of an `after:` chain began
    j.sim_s = now;
    return;
  }
  // What the child tells the batch (tools/cli/run.cpp with --progress): `@failed LINE` for each
  // unmet expectation (narrated in its output already), `@summary LINE` at the end.
  if (line.starts_with("@failed ")) {
    j.failed.push_back(line.substr(8));
    return;
  }
  const std::string said = line.starts_with("@summary ") ? line.substr(9) : line;
  if (said.size() != line.size()) j.summary = said;
  j.output += said + "\n";
}

bool read_from(Job& j) {
  char buf[4096];
  const ssize_t n = read(j.out, buf, sizeof buf);
  if (n <= 0) return false;
  j.pending.append(buf, static_cast<std::size_t>(n));
  for (std::size_t nl; (nl = j.pending.find('\n')) != std::string::npos;) {
    take(j, j.pending.substr(0, nl));
    j.pending.erase(0, nl + 1);
  }
  return true;
}

std::string clock_text(double s) {
  char buf[32];
  const int t = static_cast<int>(s + 0.5);
  if (t >= 3600) {
    std::snprintf(buf, sizeof buf, "%dh%02dm", t / 3600, t / 60 % 60);
  } else {
    std::snprintf(buf, sizeof buf, "%dm%02ds", t / 60, t % 60);
  }
  return buf;
}

std::string shown(const std::string& file, const std::string& dir) {
  const std::string rel = std::filesystem::path(file).lexically_relative(dir).string();
  return rel.empty() || rel.starts_with("..") ? file : rel;
}

// "pass", "FAIL", the signal that ended the run ("SIGSEGV"), or "ERROR" (it could not run).
std::string result_of(const Job& j) {
  if (j.signal != 0) {
    const char* abbrev = sigabbrev_np(j.signal);
    return abbrev ? std::string("SIG") + abbrev : "signal " + std::to_string(j.signal);
  }
  return j.status == 0 ? "pass" : j.status == 1 ? "FAIL" : "ERROR";
}

// What a run that did not end with a result said: its signal, or its last line.
std::string why_not(const Job& j) {
  if (j.signal != 0) {
    return "ended by " + result_of(j) + " (" + strsignal(j.signal) + ") after " +
           std::to_string(static_cast<int>(j.done_runs_s + j.sim_s)) + " simulated s";
  }
  std::string last = j.output;
  while (!last.empty() && last.back() == '\n') last.pop_back();
  return last.substr(last.rfind('\n') + 1);
}

// The bar, redrawn in place on a terminal; elsewhere (a CI log) one line per finished scenario.
void progress_bar(const std::vector<Job>& jobs, std::size_t finished, double total_s,
                  Clock::time_point began, const std::string& dir, bool tty, const Job* ended) {
  double done = 0;
  std::string running;
  for (const Job& j : jobs) {
    if (j.status >= 0) {
      done += j.duration_s;
    } else if (j.pid > 0) {
      done += j.done_runs_s + j.sim_s;
      char part[160];
      std::snprintf(part, sizeof part, " %s %.0f/%.0f s",
                    std::filesystem::path(j.file).stem().c_str(), j.done_runs_s + j.sim_s,
                    j.duration_s);
      running += part;
    }
  }
  const double wall = std::chrono::duration<double>(Clock::now() - began).count();
  const double share = total_s > 0 ? std::min(1.0, done / total_s) : 1.0;
  constexpr int kWidth = 24;
  std::string bar(static_cast<std::size_t>(share * kWidth), '=');
  bar.resize(kWidth, ' ');
  const std::string eta = done > 0 && wall > 0.5 ? clock_text((total_s - done) * wall / done) : "?";
  if (tty) {
    std::fprintf(stderr, "\r\033[K[%s] %zu/%zu  ETA %s |%s", bar.c_str(), finished, jobs.size(),
                 eta.c_str(), running.c_str());
  } else if (ended != nullptr) {
    std::fprintf(stderr, "[%s] %zu/%zu  %-5s %s  ETA %s\n", bar.c_str(), finished, jobs.size(),
                 result_of(*ended).c_str(), shown(ended->file, dir).c_str(), eta.c_str());
  }
  std::fflush(stderr);
}

// Text as XML 1.0 takes it: markup characters escaped, bytes that are not UTF-8 replaced by
// U+FFFD, control characters (which XML 1.0 cannot hold, not even escaped) left out.
std::string xml_escaped(const std::string& s) {
  std::string out;
  for (std::size_t at = 0; at < s.size();) {
    char32_t code = 0;
    const std::size_t n = utf8_sequence(s, at, code);
    if (n == 0) {
      out += "\xEF\xBF\xBD";
      ++at;
      continue;
    }
    switch (code) {
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '&': out += "&amp;"; break;
      case '"': out += "&quot;"; break;
      default:
        if (code >= 0x20 || code == '\n' || code == '\t') out.append(s, at, n);
    }
    at += n;
  }
  return out;
}

// The moment the batch began, as JUnit's `timestamp` has it (local time, ISO 8601).
std::string iso_time(std::time_t t) {
  std::tm local{};
  localtime_r(&t, &local);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &local);
  return buf;
}

// This machine's name, as JUnit's `hostname` has it.
std::string host_name() {
  char name[256] = {};
  if (gethostname(name, sizeof name - 1) != 0) return "localhost";
  return name;
}

// std::runtime_error if it cannot be written whole.
void write_junit(const std::string& path, const std::vector<Job>& jobs, const std::string& dir,
                 double wall_s, std::time_t began, const BatchOptions& o) {
  const auto failures =
      std::count_if(jobs.begin(), jobs.end(), [](const Job& j) { return j.status == 1; });
  const auto errors =
      std::count_if(jobs.begin(), jobs.end(), [](const Job& j) { return j.status > 1; });
  // A scenario directly in DIR is of the folder DIR names.
  std::filesystem::path folder = std::filesystem::absolute(dir).lexically_normal();
  if (folder.filename().empty()) folder = folder.parent_path();  // DIR/ names DIR
  const std::string top = folder.filename().string();
  std::ostringstream out;
  char time[32];
  std::snprintf(time, sizeof time, "%.3f", wall_s);
  out << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
      << "<testsuites name=\"osm\" tests=\"" << jobs.size() << "\" failures=\"" << failures
      << "\" errors=\"" << errors << "\" time=\"" << time << "\">\n"
      << "  <testsuite name=\"" << xml_escaped(top) << "\" tests=\"" << jobs.size()
      << "\" failures=\"" << failures << "\" errors=\"" << errors << "\" skipped=\"0\" time=\""
      << time << "\" timestamp=\"" << iso_time(began) << "\" hostname=\""
      << xml_escaped(host_name()) << "\">\n";
  if (o.shards > 1) {
    out << "    <properties>\n      <property name=\"shard\" value=\"" << o.shard << "/" << o.shards
        << "\"/>\n    </properties>\n";
  }
  for (const Job& j : jobs) {
    const std::filesystem::path rel = shown(j.file, dir);
    std::string classname = rel.parent_path().string();
    std::replace(classname.begin(), classname.end(), '/', '.');
    std::snprintf(time, sizeof time, "%.3f", j.wall_s);
    out << "    <testcase classname=\"" << xml_escaped(classname.empty() ? top : classname)
        << "\" name=\"" << xml_escaped(rel.filename().string()) << "\" time=\"" << time << "\">\n";
    if (j.status == 1) {
      std::string text;
      for (const std::string& f : j.failed) text += f + "\n";
      out << "      <failure type=\"expectations not met\" message=\"" << xml_escaped(j.summary)
          << "\">" << xml_escaped(text) << "</failure>\n";
    } else if (j.status != 0) {
      out << "      <error type=\"" << (j.signal != 0 ? result_of(j) : "could not run")
          << "\" message=\"" << xml_escaped(why_not(j)) << "\">" << xml_escaped(j.output)
          << "</error>\n";
    }
    out << "      <system-out>" << xml_escaped(j.output) << "</system-out>\n    </testcase>\n";
  }
  out << "  </testsuite>\n</testsuites>\n";
  write_whole(path, out.str());
}

}  // namespace

std::vector<std::string> shard_of(const std::vector<std::string>& files,
                                  const std::vector<double>& durations_s, int shard, int shards) {
  std::vector<std::size_t> order(files.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return durations_s[a] > durations_s[b]; });
  std::vector<double> load(static_cast<std::size_t>(std::max(1, shards)), 0.0);
  std::vector<bool> taken(files.size(), false);
  for (const std::size_t i : order) {
    const auto least =
        static_cast<std::size_t>(std::min_element(load.begin(), load.end()) - load.begin());
    load[least] += durations_s[i];
    taken[i] = static_cast<int>(least) == shard - 1;
  }
  std::vector<std::string> mine;
  for (std::size_t i = 0; i < files.size(); ++i) {
    if (taken[i]) mine.push_back(files[i]);
  }
  return mine;
}

// How many runs go at once: as many as asked, but no more than the process's descriptor limit
// leaves room for (each run holds a pipe here; a few are kept for the batch's own files).
int runs_at_once(int asked) {
  constexpr rlim_t kKept = 8, kPerRun = 2;
  rlimit limit{};
  if (getrlimit(RLIMIT_NOFILE, &limit) != 0 || limit.rlim_cur == RLIM_INFINITY) return asked;
  const rlim_t room = limit.rlim_cur > kKept ? (limit.rlim_cur - kKept) / kPerRun : 0;
  const int fits = static_cast<int>(std::max<rlim_t>(1, std::min<rlim_t>(room, 1 << 20)));
  if (fits >= asked) return asked;
  std::fprintf(stderr, "osm run: %llu file descriptors allowed (ulimit -n): %d at once, not %d\n",
               static_cast<unsigned long long>(limit.rlim_cur), fits, asked);
  return fits;
}

int run_batch(const std::string& dir, const BatchOptions& asked) {
  BatchOptions o = asked;
  o.jobs = runs_at_once(std::max(1, asked.jobs));
  const ScenarioFiles found = scenario_files_below(dir);
  for (const std::string& why : found.skipped) {
    std::fprintf(stderr, "osm run: skipped %s\n", why.c_str());
  }
  if (found.files.empty()) {
    std::fprintf(stderr, "osm run: no scenarios (*.yaml) below %s\n", dir.c_str());
    return 2;
  }
  std::vector<double> durations;
  for (const std::string& file : found.files) {
    try {
      durations.push_back(chain_duration(sim::load_scenario(file)));
    } catch (const std::exception&) {
      durations.push_back(0);  // its own run says what is wrong with it
    }
  }
  const std::vector<std::string> mine = shard_of(found.files, durations, o.shard, o.shards);
  std::vector<Job> jobs(mine.size());
  double total_s = 0;
  for (std::size_t i = 0; i < jobs.size(); ++i) {
    jobs[i].file = mine[i];
    const auto at = std::find(found.files.begin(), found.files.end(), mine[i]);
    jobs[i].duration_s = durations[static_cast<std::size_t>(at - found.files.begin())];
    total_s += jobs[i].duration_s;
  }
  if (o.shards > 1) {
    std::fprintf(stderr, "osm run: shard %d of %d: %zu of %zu scenarios\n", o.shard, o.shards,
                 jobs.size(), found.files.size());
  }
  const bool tty = isatty(STDERR_FILENO) != 0;
  const Clock::time_point began = Clock::now();
  const std::time_t began_at = std::time(nullptr);
  std::size_t next = 0, finished = 0;
  std::vector<pollfd> fds;
  std::vector<std::size_t> owner;
  while (finished < jobs.size()) {
    std::size_t running = 0;
    for (const Job& j : jobs) running += j.pid > 0 && j.status < 0;
    while (running < static_cast<std::size_t>(std::max(1, o.jobs)) && next < jobs.size()) {
      start(jobs[next++], o);
      ++running;
    }
    fds.clear();
    owner.clear();
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      if (jobs[i].out >= 0) {
        fds.push_back({jobs[i].out, POLLIN, 0});
        owner.push_back(i);
      }
    }
    poll(fds.data(), fds.size(), 500);
    const Job* ended = nullptr;
    for (std::size_t k = 0; k < fds.size(); ++k) {
      if ((fds[k].revents & (POLLIN | POLLHUP | POLLERR)) == 0) continue;
      Job& j = jobs[owner[k]];
      if (read_from(j)) continue;
      close(j.out);  // its output ended: the child is done
      j.out = -1;
      if (!j.pending.empty()) take(j, j.pending);
      int raw = 0;
      waitpid(j.pid, &raw, 0);
      j.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 2;
      j.signal = WIFSIGNALED(raw) ? WTERMSIG(raw) : 0;
      j.wall_s = std::chrono::duration<double>(Clock::now() - j.started).count();
      ++finished;
      ended = &j;
      if (!tty) progress_bar(jobs, finished, total_s, began, dir, tty, ended);
    }
    if (tty) progress_bar(jobs, finished, total_s, began, dir, tty, ended);
  }
  if (tty) std::fputs("\n", stderr);
  const double wall = std::chrono::duration<double>(Clock::now() - began).count();

  std::size_t width = 8;
  for (const Job& j : jobs) width = std::max(width, shown(j.file, dir).size());
  std::printf("%-*s  %-6s %8s %8s %8s\n", static_cast<int>(width), "scenario", "result", "sim s",
              "wall s", "x real");
  std::size_t passed = 0, failed = 0, errors = 0;
  for (const Job& j : jobs) {
    (j.status == 0 ? passed : j.status == 1 ? failed : errors) += 1;
    std::printf("%-*s  %-6s %8.1f %8.1f %8.1f\n", static_cast<int>(width),
                shown(j.file, dir).c_str(), result_of(j).c_str(), j.duration_s, j.wall_s,
                j.wall_s > 0 ? j.duration_s / j.wall_s : 0.0);
  }
  std::printf(
      "%zu scenarios: %zu passed, %zu failed, %zu could not run; %.1f s simulated in "
      "%.1f s (%.1f x real time, %d jobs)\n",
      jobs.size(), passed, failed, errors, total_s, wall, wall > 0 ? total_s / wall : 0.0,
      std::max(1, o.jobs));
  for (const Job& j : jobs) {
    for (const std::string& f : j.failed) std::printf("%s\n", f.c_str());
    if (j.signal != 0) std::printf("%s: %s\n", j.file.c_str(), why_not(j).c_str());
    if (j.status > 1 && j.signal == 0) std::printf("%s: %s", j.file.c_str(), j.output.c_str());
  }
  if (!o.junit.empty()) {
    try {
      write_junit(o.junit, jobs, dir, wall, began_at, o);
    } catch (const std::exception& e) {
      std::fprintf(stderr, "osm run: %s\n", e.what());
      return 2;
    }
  }
  return errors > 0 ? 2 : failed > 0 ? 1 : 0;
}

}  // namespace osm::cli
