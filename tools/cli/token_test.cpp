// `osm token-test`: gives the simulated robot the Token Test (thesis §5.2) as a clinician would —
// each item of the items file (sim/token_test.hpp) said in turn on a fresh board of its part's
// tokens, laid out from the seed and the item, and scored by its rule — and prints a table per
// part, each failed item with what the robot did instead (or --json). Items run in --jobs
// worker processes, each reporting a line per item to this one, which shows the progress.
// `osm corpus` gives a corpus of what people say (scenarios/language/) the same way, each item
// on its own board, counted by kind.
#include <poll.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "engine/base/output_file.hpp"
#include "engine/trace/trace.hpp"
#include "sim/judge.hpp"
#include "sim/token_test.hpp"
#include "tools/cli/args.hpp"
#include "tools/cli/commands.hpp"
#include "tools/cli/scenario_setup.hpp"
#include "tools/report/overlay.hpp"
#include "tools/report/report.hpp"

namespace osm::cli {
namespace {

constexpr const char* kUsage =
    "usage: osm token-test [--seed S] [--parts I,II,...] [--items FILE] [--jobs N]\n"
    "                      [--report DIR] [--json]\n"
    "\n"
    "Gives the simulated robot the Token Test: each item of the items file (default\n"
    "scenarios/token_test/items.txt; a line is PART | what is said | rule) said on a fresh board\n"
    "of its part's tokens (Parts I, III, V: the 10 large ones; II, IV: all 20), laid out at\n"
    "random from the seed (default 1) and the item, and scored by the item's rule (the scenario\n"
    "format's expectations: what was touched, lifted, where it was put, what was said).\n"
    "As the test's instructions mean it, \"pick up\" is a lift and a put-down where the token\n"
    "was (every item runs with the scenario field pick_up: show).\n"
    "Prints the items passed of those given for each part and each failed item with what the\n"
    "robot did instead.\n"
    "  --parts P   only these parts (I, II, III, IV, V; comma-separated)\n"
    "  --jobs N    run N items at once, in worker processes (default 1)\n"
    "  --report DIR  an HTML report of every item (DIR/PART-N/index.html), and DIR/index.html\n"
    "  --json      print one JSON object: passed, given, parts [{part, passed, given}],\n"
    "              items [{part, number, text, passed, did}]\n"
    "Exit status: 0 every item passed, 1 an item failed, 2 bad usage or a bad items file.\n";

constexpr const char* kCorpusUsage =
    "usage: osm corpus [FILE] [--seed S] [--kinds K,...] [--jobs N] [--report DIR] [--json]\n"
    "\n"
    "Gives the simulated robot a corpus of what people say (default\n"
    "scenarios/language/corpus.txt; a line is KIND | BOARD | what is said | rule, see\n"
    "scenarios/language/README.md): each item said on a fresh Token Test board of its own, laid\n"
    "out from the seed (default 1) and the item, and scored by its rule. A pick-up holds.\n"
    "Prints the items passed of those given for each kind and each failed item with what the\n"
    "robot did instead.\n"
    "  --kinds K   only these kinds (comma-separated)\n"
    "  --jobs N    run N items at once, in worker processes (default 1)\n"
    "  --report DIR  an HTML report of every item (DIR/KIND-N/index.html), and DIR/index.html\n"
    "  --json      print one JSON object: passed, given, kinds [{kind, passed, given}],\n"
    "              items [{kind, number, line, text, passed, did}]\n"
    "Exit status: 0 every item passed, 1 an item failed, 2 bad usage or a bad corpus file.\n";

struct Options {
  std::uint32_t seed = 1;
  std::string items = std::string(OSM_SOURCE_DIR) + "/scenarios/token_test/items.txt";
  std::vector<std::string> parts = sim::kTokenTestParts;
  int jobs = 1;
  std::string report_dir;
  bool json = false;
  // What is given: the Token Test (its parts) or a corpus (its kinds).
  const char* title = "Token Test";
  const char* group = "part";
  const char* command = "token-test";
};

struct Scored {
  bool passed = false;
  std::string did;  // what the robot did, for a person: touched, lifted, said, each unmet rule
  double sim_s = 0;
  bool ran = true;  // false: the item could not be run (`did` says why)
};

// The report of an item's run, the belief overlay drawn on each frame.
struct ItemReport : sim::RunObserver {
  ItemReport(const std::string& dir, const sim::Scenario& s) : report(dir, s, s.seed) {}
  void record(const Traced& e) override { report.record(e); }
  void frame(const Engine& e, const hal::Frame& f, const hal::Intrinsics& k) override {
    report.frame(f.taken, report::belief_overlay(e, f, k));
  }
  report::Report report;
};

std::string item_dir(const sim::TokenTestItem& item) {
  return item.part + "-" + std::to_string(item.number);
}

// The seed an item's board is laid out from: the test's seed and the item, so that every item has
// a board of its own and the same seed gives the same boards.
std::uint32_t board_seed(std::uint32_t seed, const sim::TokenTestItem& item) {
  return seed * 1000u + static_cast<std::uint32_t>(item.line);
}

Scored administer(const sim::TokenTestItem& item, const Options& o) {
  const sim::Scenario s = sim::token_test_scenario(item, o.items, board_seed(o.seed, item));
  static const sim::InstallBehaviors install = trisk_behaviors();  // the models loaded once
  static const hal::RobotModel model = scenario_model(s);
  sim::RunOptions run;
  run.install = install;
  std::optional<ItemReport> pictures;
  if (!o.report_dir.empty()) {
    pictures.emplace(o.report_dir + "/" + item_dir(item), s);
    run.observers = {&*pictures};
  }
  const sim::RunReport r = sim::run_scenario(s, model, run);
  if (pictures) pictures->report.finish(r);
  Scored out{r.all_met(), {}, s.duration_s};
  std::string touched;
  for (const auto& t : r.touched) {
    touched += (touched.empty() ? "" : ", ") + t.id + " at " + sim::fixed(t.at_s, 1) + " s";
  }
  out.did = "touched [" + touched + "]";
  std::string said;
  for (const std::string& u : r.said) said += (said.empty() ? "\"" : " / \"") + u + "\"";
  out.did += ", said " + (said.empty() ? std::string("nothing") : said);
  for (const sim::Fall& f : r.fell) {
    out.did += ", " + f.id + " fell off the table at " + sim::fixed(f.at_s, 1) + " s";
  }
  for (const sim::ExpectationResult& e : r.results) {
    if (!e.met) out.did += "; not met: " + e.expectation->text + " (" + e.observed + ")";
  }
  return out;
}

// An item run, or why it could not be (an error of the input or the environment, never a
// failed rule): the worker goes on with its next item.
Scored administer_or_why(const sim::TokenTestItem& item, const Options& o) {
  try {
    return administer(item, o);
  } catch (const std::exception& e) {
    return Scored{false, std::string("could not be run: ") + e.what(), 0, false};
  }
}

// A worker's line for an item: "INDEX OUTCOME SIM_S DID" (OUTCOME 1 passed, 0 failed, 2 not
// run; DID without newlines).
std::string result_line(std::size_t index, const Scored& s) {
  std::string did = s.did;
  std::replace(did.begin(), did.end(), '\n', ' ');
  const char* outcome = !s.ran ? "2" : s.passed ? "1" : "0";
  return std::to_string(index) + " " + outcome + " " + std::to_string(s.sim_s) + " " + did + "\n";
}

struct Worker {
  pid_t pid = -1;
  int fd = -1;
  std::string pending;  // read, not yet a whole line
};

// Runs the items in `jobs` worker processes (item i in worker i mod jobs); calls done(index,
// result) as each line arrives.
template <class Done>
bool administer_all(const std::vector<const sim::TokenTestItem*>& items, const Options& o,
                    Done&& done) {
  const std::size_t jobs = std::min<std::size_t>(static_cast<std::size_t>(o.jobs), items.size());
  std::vector<Worker> workers(jobs);
  std::fflush(stdout);
  std::fflush(stderr);
  for (std::size_t w = 0; w < jobs; ++w) {
    int fds[2];
    if (pipe(fds) != 0) return false;
    const pid_t pid = fork();
    if (pid < 0) return false;
    if (pid == 0) {
      close(fds[0]);
      for (std::size_t i = w; i < items.size(); i += jobs) {
        const std::string line = result_line(i, administer_or_why(*items[i], o));
        if (write(fds[1], line.data(), line.size()) != static_cast<ssize_t>(line.size())) _exit(3);
      }
      _exit(0);
    }
    close(fds[1]);
    workers[w] = {pid, fds[0], {}};
  }
  std::size_t open = jobs;
  while (open > 0) {
    std::vector<pollfd> polled;
    for (const Worker& w : workers) {
      if (w.fd >= 0) polled.push_back({w.fd, POLLIN, 0});
    }
    if (poll(polled.data(), polled.size(), -1) < 0) return false;
    for (Worker& w : workers) {
      if (w.fd < 0) continue;
      const auto p =
          std::find_if(polled.begin(), polled.end(), [&](const pollfd& f) { return f.fd == w.fd; });
      if (p->revents == 0) continue;
      char buffer[4096];
      const ssize_t n = read(w.fd, buffer, sizeof buffer);
      if (n <= 0) {
        close(w.fd);
        w.fd = -1;
        --open;
        continue;
      }
      w.pending.append(buffer, static_cast<std::size_t>(n));
      for (std::size_t eol; (eol = w.pending.find('\n')) != std::string::npos;) {
        const std::string line = w.pending.substr(0, eol);
        w.pending.erase(0, eol + 1);
        std::size_t index = 0;
        int passed = 0, used = 0;
        double sim_s = 0;
        if (std::sscanf(line.c_str(), "%zu %d %lf %n", &index, &passed, &sim_s, &used) >= 3 &&
            index < items.size()) {
          done(index, Scored{passed == 1, line.substr(static_cast<std::size_t>(used)), sim_s,
                             passed != 2});
        }
      }
    }
  }
  bool all = true;
  for (const Worker& w : workers) {
    int status = 0;
    waitpid(w.pid, &status, 0);
    all = all && WIFEXITED(status) && WEXITSTATUS(status) == 0;
  }
  return all;
}

std::string json_text(std::string_view s) {
  std::string out;
  append_json_string(out, s);
  return out;
}

struct Tally {
  int passed = 0, given = 0;
};

// The items of `part` passed and given; of every part for "".
Tally tally(const std::vector<const sim::TokenTestItem*>& items,
            const std::vector<std::optional<Scored>>& scored, const std::string& part) {
  Tally t;
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (!part.empty() && items[i]->part != part) continue;
    ++t.given;
    t.passed += scored[i] && scored[i]->passed;
  }
  return t;
}

void print_json(const std::vector<const sim::TokenTestItem*>& items,
                const std::vector<std::optional<Scored>>& scored, const Options& o) {
  std::string parts, listed;
  for (const std::string& part : o.parts) {
    const Tally t = tally(items, scored, part);
    if (t.given == 0) continue;
    parts += std::string(parts.empty() ? "" : ",") + "{\"" + o.group + "\":" + json_text(part) +
             ",\"passed\":" + std::to_string(t.passed) + ",\"given\":" + std::to_string(t.given) +
             "}";
  }
  for (std::size_t i = 0; i < items.size(); ++i) {
    const bool ok = scored[i] && scored[i]->passed;
    listed += std::string(listed.empty() ? "" : ",") + "{\"" + o.group +
              "\":" + json_text(items[i]->part) +
              ",\"number\":" + std::to_string(items[i]->number) +
              ",\"line\":" + std::to_string(items[i]->line) +
              ",\"text\":" + json_text(items[i]->text) + ",\"passed\":" + (ok ? "true" : "false") +
              ",\"did\":" + json_text(scored[i] ? scored[i]->did : "(not run)") + "}";
  }
  const Tally all = tally(items, scored, "");
  std::printf("{\"seed\":%u,\"passed\":%d,\"given\":%d,\"%ss\":[%s],\"items\":[%s]}\n", o.seed,
              all.passed, all.given, o.group, parts.c_str(), listed.c_str());
}

void print_table(const std::vector<const sim::TokenTestItem*>& items,
                 const std::vector<std::optional<Scored>>& scored, const Options& o) {
  std::printf("%s, seed %u\n%-10s %s\n", o.title, o.seed, o.group, "passed / given");
  for (const std::string& part : o.parts) {
    const Tally t = tally(items, scored, part);
    if (t.given > 0) std::printf("%-10s %d / %d\n", part.c_str(), t.passed, t.given);
  }
  const Tally all = tally(items, scored, "");
  std::printf("%-10s %d / %d\n", "all", all.passed, all.given);
  for (std::size_t i = 0; i < items.size(); ++i) {
    if (scored[i] && scored[i]->passed) continue;
    std::printf("\nfailed %s %d (line %d): \"%s\"\n  did: %s\n", items[i]->part.c_str(),
                items[i]->number, items[i]->line, items[i]->text.c_str(),
                scored[i] ? scored[i]->did.c_str() : "(not run)");
  }
}

void write_index(const std::vector<const sim::TokenTestItem*>& items,
                 const std::vector<std::optional<Scored>>& scored, const Options& o) {
  auto escaped = [](const std::string& s) {
    std::string out;
    for (char c : s) out += c == '<' ? "&lt;" : c == '&' ? "&amp;" : std::string(1, c);
    return out;
  };
  const std::string title = std::string(o.title) + ", seed " + std::to_string(o.seed);
  std::string page = "<!doctype html><meta charset=utf-8><title>" + title + "</title>\n<h1>" +
                     title + "</h1><table><tr><th>item<th>said<th>passed<th>did\n";
  for (std::size_t i = 0; i < items.size(); ++i) {
    const bool ok = scored[i] && scored[i]->passed;
    const std::string name = items[i]->part + " " + std::to_string(items[i]->number);
    page += "<tr><td><a href=\"" + item_dir(*items[i]) + "/index.html\">" + name + "</a><td>" +
            escaped(items[i]->text) + "<td>" + (ok ? "yes" : "no") + "<td>" +
            escaped(scored[i] ? scored[i]->did : "(not run)") + "\n";
  }
  write_whole(o.report_dir + "/index.html", page + "</table>\n");
}

// Gives the items of the chosen parts (kinds), in their order; the exit status.
int give(const std::vector<sim::TokenTestItem>& all, Options& o, const Args& command) {
  std::vector<const sim::TokenTestItem*> items;
  for (const std::string& part : o.parts) {  // in the test's order
    for (const sim::TokenTestItem& item : all) {
      if (item.part == part) items.push_back(&item);
    }
  }
  if (items.empty())
    return command.refuse(std::string("the items file has no item of those ") + o.group + "s");

  if (!o.report_dir.empty()) {  // before any item is run
    std::error_code ec;
    std::filesystem::create_directories(o.report_dir, ec);
    if (!std::filesystem::is_directory(o.report_dir, ec) ||
        access(o.report_dir.c_str(), W_OK) != 0) {
      return command.refuse("--report: cannot make or write the folder " + o.report_dir);
    }
  }
  std::vector<std::optional<Scored>> scored(items.size());
  std::size_t finished = 0;
  const bool ran = administer_all(items, o, [&](std::size_t i, Scored s) {
    ++finished;
    std::fprintf(stderr, "[%zu/%zu] %s %d %s  %s\n", finished, items.size(), items[i]->part.c_str(),
                 items[i]->number, s.passed ? "passed" : "FAILED", items[i]->text.c_str());
    scored[i] = std::move(s);
  });
  if (!ran) std::fprintf(stderr, "osm %s: a worker ended before its items were done\n", o.command);
  if (!o.report_dir.empty()) write_index(items, scored, o);
  if (o.json) {
    print_json(items, scored, o);
  } else {
    print_table(items, scored, o);
  }
  // An item not run is not a failed rule: the input or the machine is at fault (exit 2).
  const bool all_ran =
      ran && std::all_of(scored.begin(), scored.end(),
                         [](const std::optional<Scored>& s) { return s && s->ran; });
  if (!all_ran) {
    std::fprintf(stderr, "osm %s: not every item could be run (\"could not be run\" above)\n",
                 o.command);
    return 2;
  }
  const bool every = std::all_of(scored.begin(), scored.end(),
                                 [](const std::optional<Scored>& s) { return s && s->passed; });
  return every ? 0 : 1;
}

// The groups named in `list` (comma-separated), each one of `known`; false when one is not.
bool chosen(const std::string& list, const std::vector<std::string>& known,
            std::vector<std::string>& out, std::string& wrong) {
  out.clear();
  for (std::size_t from = 0; from <= list.size();) {
    const std::size_t to = std::min(list.find(',', from), list.size());
    const std::string part = list.substr(from, to - from);
    if (std::find(known.begin(), known.end(), part) == known.end()) {
      wrong = part;
      return false;
    }
    out.push_back(part);
    from = to + 1;
  }
  return true;
}

void add_options(CLI::App& app, Options& o) {
  app.add_option("--seed", o.seed)->check(at_least(0));
  app.add_option("--jobs", o.jobs)->check(at_least(1));
  app.add_option("--report", o.report_dir);
  app.add_flag("--json", o.json);
}

}  // namespace

int token_test(std::span<const std::string_view> args) {
  Options o;
  std::string parts;
  Args command("token-test", kUsage);
  CLI::App& app = command.app();
  add_options(app, o);
  app.add_option("--parts", parts);
  app.add_option("--items", o.items);
  if (const std::optional<int> status = command.parse(args)) return *status;
  std::string wrong;
  if (!parts.empty() && !chosen(parts, sim::kTokenTestParts, o.parts, wrong)) {
    return command.refuse("--parts: '" + wrong + "' is none of I, II, III, IV, V");
  }
  std::vector<sim::TokenTestItem> all;
  try {
    all = sim::load_token_test_items(o.items);
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm token-test: %s\n", e.what());
    return 2;
  }
  return give(all, o, command);
}

int corpus(std::span<const std::string_view> args) {
  Options o;
  o.items = std::string(OSM_SOURCE_DIR) + "/scenarios/language/corpus.txt";
  o.title = "Corpus";
  o.group = "kind";
  o.command = "corpus";
  std::string kinds;
  Args command("corpus", kCorpusUsage);
  CLI::App& app = command.app();
  add_options(app, o);
  app.add_option("file", o.items);
  app.add_option("--kinds", kinds);
  if (const std::optional<int> status = command.parse(args)) return *status;
  std::vector<sim::TokenTestItem> all;
  try {
    all = sim::load_corpus_items(o.items);
  } catch (const sim::ScenarioError& e) {
    std::fprintf(stderr, "osm corpus: %s\n", e.what());
    return 2;
  }
  std::vector<std::string> every;  // the kinds, in the file's order
  for (const sim::TokenTestItem& item : all) {
    if (std::find(every.begin(), every.end(), item.part) == every.end()) every.push_back(item.part);
  }
  o.parts = every;
  std::string wrong;
  if (!kinds.empty() && !chosen(kinds, every, o.parts, wrong)) {
    return command.refuse("--kinds: the corpus has no kind '" + wrong + "'");
  }
  return give(all, o, command);
}

}  // namespace osm::cli
