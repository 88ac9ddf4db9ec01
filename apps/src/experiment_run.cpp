// Experiment runner (see header). Workers are fork(2)ed children, one per episode: the child
// runs the episode, writes its path file atomically, sends its CSV line through a pipe and
// _exit()s; the parent polls the pipes, appends each line to episodes.csv and fsyncs. BARN score:
// Perille et al., "Benchmarking Metric Ground Navigation" (SSRR 2020) and the-barn-challenge's
// run.py (score = success * OT / clip(AT, 2 OT, 8 OT)).
#include "turf/apps/experiment_run.hpp"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <tuple>

#include "turf/apps/serial_bus_bridge.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::apps {
namespace {

using scenarios::ConfigError;
namespace fs = std::filesystem;

/// Exit codes of a worker.
constexpr int kWorkerOk = 0;
constexpr int kWorkerError = 1;
constexpr int kWorkerStopped = 3;

using Key = std::tuple<std::string, std::string, std::string, std::uint64_t>;

Key keyOf(const EpisodeRow& r) {
  return {r.arm, r.scenario, r.start, r.seed};
}

Key keyOf(const ExperimentPlan& plan, const PlannedEpisode& e) {
  return {plan.arms[e.arm].name, plan.scenarios[e.scenario].label, e.start, e.seed};
}

std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::stringstream ss(line);
  while (std::getline(ss, cell, ',')) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

/// printf-formatted number; a value that rounds to zero is written without a minus sign.
std::string fmt(const char* f, double v) {
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  std::string s = b;
  if (s[0] == '-' && s.find_first_not_of("-0.") == std::string::npos) s.erase(0, 1);
  return s;
}

void writeAll(int fd, const std::string& s) {
  std::size_t off = 0;
  while (off < s.size()) {
    const ssize_t n = ::write(fd, s.data() + off, s.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(std::string("write failed: ") + std::strerror(errno));
    off += static_cast<std::size_t>(n);
  }
}

/// A running worker.
struct Worker {
  pid_t pid = -1;
  int fd = -1;              // read end of its pipe
  std::size_t episode = 0;  // index into the plan's episodes
  std::string out;          // what it sent so far
};

/// Runs one episode in the child and never returns.
[[noreturn]] void workerMain(const ExperimentPlan& plan, const PlannedEpisode& e,
                             const RunOptions& options, int fd) {
  int code = kWorkerOk;
  try {
    const PlanScenario& ps = plan.scenarios[e.scenario];
    scenarios::EpisodeOptions o;
    o.start = e.start;
    o.seed = e.seed;
    o.overrides.planner = plan.arms[e.arm].planner;
    o.overrides.planner_params = plan.arms[e.arm].planner_params;
    o.overrides.behaviour = plan.arms[e.arm].behaviour;
    o.overrides.default_lut_path = plan.default_lut_path;
    o.duration_s = plan.duration_s;
    o.stop = options.stop;
    const ExperimentArm& arm = plan.arms[e.arm];
    if (arm.via_bus) o.backend = serialBusBackendFactory(SerialBusOptions{});
    scenarios::Scenario adjusted;
    if (arm.adjust) {
      adjusted = ps.scenario;
      arm.adjust(adjusted);
    }
    const scenarios::EpisodeResult r =
        scenarios::runEpisode(arm.adjust ? adjusted : ps.scenario, o);
    if (r.stopped) {
      code = kWorkerStopped;
    } else {
      const EpisodeRow row = makeEpisodeRow(plan, e, r);
      std::string path = "x_m,y_m\n";
      for (const auto& p : r.poses)
        path += fmt("%.3f", p.truth.x_m) + "," + fmt("%.3f", p.truth.y_m) + "\n";
      core::writeFileAtomically(
          episodePathFile(options.paths_dir.empty() ? options.dir : options.paths_dir, row), path);
      writeAll(fd, row.line + "\n");
    }
  } catch (const std::exception& ex) {
    try {
      writeAll(fd, std::string("ERROR ") + ex.what() + "\n");
    } catch (...) {
    }
    code = kWorkerError;
  } catch (...) {
    code = kWorkerError;
  }
  ::close(fd);
  ::_exit(code);
}

/// Reads DIR/episodes.csv (if any): the rows of finished episodes. A last line cut short (no
/// newline: the process died mid-append) is dropped. Throws ConfigError for a foreign file.
std::vector<EpisodeRow> readExisting(const fs::path& file) {
  std::vector<EpisodeRow> rows;
  std::error_code ec;
  if (!fs::exists(file, ec)) return rows;
  std::ifstream in(file, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  const std::string text = ss.str();
  std::size_t pos = 0;
  int line_no = 0;
  while (pos < text.size()) {
    const std::size_t nl = text.find('\n', pos);
    if (nl == std::string::npos) break;  // torn last line
    const std::string line = text.substr(pos, nl - pos);
    pos = nl + 1;
    ++line_no;
    if (line_no == 1) {
      if (line != episodesCsvHeader())
        throw ConfigError(file.string() +
                          ":1: not an episodes.csv of this turf version (its columns: '" + line +
                          "'; this version writes '" + episodesCsvHeader() +
                          "'); refusing to mix rows of two formats: use another --out, or "
                          "remove the directory to run the experiment again");
      continue;
    }
    if (line.empty()) continue;
    rows.push_back(parseEpisodeRow(line, file.string() + ":" + std::to_string(line_no)));
  }
  return rows;
}

/// Records the plan's fingerprint in DIR, or refuses a DIR holding another experiment.
void claimDirectory(const ExperimentPlan& plan, const fs::path& dir) {
  const fs::path fp_file = dir / "experiment.fingerprint";
  const std::string fp = planFingerprint(plan);
  std::error_code ec;
  if (fs::exists(fp_file, ec)) {
    std::ifstream in(fp_file);
    std::string old;
    std::getline(in, old);
    if (old != fp)
      throw ConfigError("--out " + dir.string() +
                        ": holds results of a different experiment "
                        "(fingerprint " +
                        old + ", this one " + fp +
                        "; see experiment.resolved.txt there); use another --out or remove it");
    return;
  }
  if (fs::exists(dir / "episodes.csv", ec))
    throw ConfigError("--out " + dir.string() +
                      ": has an episodes.csv but no "
                      "experiment.fingerprint; refusing to mix results (use another --out)");
  core::writeFileAtomically(dir / "experiment.resolved.txt", resolvedPlanText(plan));
  core::writeFileAtomically(fp_file, fp + "\n");
}

/// Order in which missing episodes are launched: pairs first (seed-major, arms interleaved), so
/// a partial run already has paired episodes of every arm.
std::vector<std::size_t> launchOrder(const std::vector<PlannedEpisode>& eps, std::size_t arms) {
  const std::size_t block = eps.size() / std::max<std::size_t>(1, arms);  // episodes per arm
  std::vector<std::size_t> order(eps.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return std::make_pair(eps[a].index % block, eps[a].arm) <
           std::make_pair(eps[b].index % block, eps[b].arm);
  });
  return order;
}

}  // namespace

double barnScore(bool reached, double time_to_goal_s, double straight_distance_m) {
  if (!reached || straight_distance_m <= 0.0) return 0.0;
  const double ot = straight_distance_m / kBarnReferenceSpeed_m_s;
  return ot / std::clamp(time_to_goal_s, 2.0 * ot, 8.0 * ot);
}

const std::string& episodesCsvHeader() {
  static const std::string h =
      "arm,planner,scenario,start,seed,outcome,time_to_goal_s,path_length_m,min_clearance_m,"
      "mean_clearance_m,contacts,time_stuck_s,sim_time_s,camera_frames,barn_score,replans,"
      "behaviour,ball_to_goal_m,ball_post_contacts,layout,replan_wall_median_ms,"
      "replan_wall_max_ms";
  return h;
}

EpisodeRow makeEpisodeRow(const ExperimentPlan& plan, const PlannedEpisode& e,
                          const scenarios::EpisodeResult& r) {
  EpisodeRow row;
  row.arm = plan.arms[e.arm].name;
  row.planner = plan.arms[e.arm].planner;
  row.scenario = plan.scenarios[e.scenario].label;
  row.start = e.start;
  row.seed = e.seed;
  row.outcome = scenarios::toString(r.outcome);
  row.time_to_goal_s = r.time_to_goal_s;
  row.path_length_m = r.path_length_m;
  row.min_clearance_m = std::isfinite(r.min_clearance_m) ? r.min_clearance_m : -1.0;
  row.contacts = r.contacts;
  row.sim_time_s = r.sim_time_s;
  row.camera_frames = r.camera_frames;
  const scenarios::Scenario& s = plan.scenarios[e.scenario].scenario;
  const hal::Pose2 start = scenarios::findStart(s, e.start);
  const double straight = (s.goal_m - start.position()).norm();
  row.barn_score =
      barnScore(r.outcome == scenarios::Outcome::Reached, r.time_to_goal_s.value_or(0.0), straight);
  if (std::isfinite(r.mean_clearance_m)) row.mean_clearance_m = r.mean_clearance_m;
  row.time_stuck_s = r.time_stuck_s;
  row.replans = static_cast<int>(r.replan_wall_s.size());
  row.behaviour = r.behaviour;
  row.ball_to_goal_m = r.ball_to_goal_m;
  row.ball_post_contacts = r.ball_post_contacts;
  if (const auto& k = plan.scenarios[e.scenario].layout) {
    char name[16];
    std::snprintf(name, sizeof name, "L%03d", *k);
    row.layout = name;
  }
  if (!r.replan_wall_s.empty()) {
    std::vector<double> ms = r.replan_wall_s;
    for (double& v : ms) v *= 1000.0;
    std::sort(ms.begin(), ms.end());
    const std::size_t n = ms.size();
    row.replan_wall_median_ms = n % 2 ? ms[n / 2] : 0.5 * (ms[n / 2 - 1] + ms[n / 2]);
    row.replan_wall_max_ms = ms.back();
  }
  const auto opt = [](const char* f, const std::optional<double>& v) {
    return v ? fmt(f, *v) : std::string();
  };
  std::ostringstream os;
  os << row.arm << ',' << row.planner << ',' << row.scenario << ',' << row.start << ',' << row.seed
     << ',' << row.outcome << ',' << opt("%.3f", row.time_to_goal_s) << ','
     << fmt("%.4f", row.path_length_m) << ',' << fmt("%.4f", row.min_clearance_m) << ','
     << opt("%.4f", row.mean_clearance_m) << ',' << row.contacts << ','
     << fmt("%.3f", row.time_stuck_s) << ',' << fmt("%.3f", row.sim_time_s) << ','
     << row.camera_frames << ',' << fmt("%.4f", row.barn_score) << ',' << row.replans << ','
     << row.behaviour << ',' << opt("%.4f", row.ball_to_goal_m) << ',' << row.ball_post_contacts
     << ',' << row.layout << ',' << opt("%.4f", row.replan_wall_median_ms) << ','
     << opt("%.4f", row.replan_wall_max_ms);
  row.line = os.str();
  return row;
}

std::string reproducibleColumns(const std::string& line) {
  std::size_t pos = 0;
  for (std::size_t c = 0; c < kEpisodeCsvReproducibleColumns; ++c) {
    pos = line.find(',', pos);
    if (pos == std::string::npos) return line;
    ++pos;
  }
  return line.substr(0, pos - 1);
}

EpisodeRow parseEpisodeRow(const std::string& line, const std::string& origin) {
  const std::vector<std::string> c = splitCsv(line);
  if (c.size() != kEpisodeCsvColumns)
    throw ConfigError(origin + ": expected " + std::to_string(kEpisodeCsvColumns) +
                      " columns, found " + std::to_string(c.size()));
  EpisodeRow r;
  r.arm = c[0];
  r.planner = c[1];
  r.scenario = c[2];
  r.start = c[3];
  r.seed = scenarios::parseSeed(c[4], origin);
  r.outcome = c[5];
  const auto num = [&](const std::string& t, const char* col) {
    double v = 0.0;
    if (!core::parse::real(t, v))
      throw ConfigError(origin + ": column " + col + ": not a number '" + t + "'");
    return v;
  };
  if (!c[6].empty()) r.time_to_goal_s = num(c[6], "time_to_goal_s");
  r.path_length_m = num(c[7], "path_length_m");
  r.min_clearance_m = num(c[8], "min_clearance_m");
  if (!c[9].empty()) r.mean_clearance_m = num(c[9], "mean_clearance_m");
  r.contacts = static_cast<int>(num(c[10], "contacts"));
  r.time_stuck_s = num(c[11], "time_stuck_s");
  r.sim_time_s = num(c[12], "sim_time_s");
  r.camera_frames = static_cast<long>(num(c[13], "camera_frames"));
  r.barn_score = num(c[14], "barn_score");
  r.replans = static_cast<int>(num(c[15], "replans"));
  if (c[16] != "navigate" && c[16] != "dribble")
    throw ConfigError(origin + ": column behaviour: unknown behaviour '" + c[16] + "'");
  r.behaviour = c[16];
  if (!c[17].empty()) r.ball_to_goal_m = num(c[17], "ball_to_goal_m");
  r.ball_post_contacts = static_cast<int>(num(c[18], "ball_post_contacts"));
  r.layout = c[19];
  if (!c[20].empty()) r.replan_wall_median_ms = num(c[20], "replan_wall_median_ms");
  if (!c[21].empty()) r.replan_wall_max_ms = num(c[21], "replan_wall_max_ms");
  r.line = line;
  return r;
}

int defaultJobs() {
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

fs::path shardDirectory(const fs::path& dir, int k, int n) {
  return dir / ("shard_" + std::to_string(k) + "_of_" + std::to_string(n));
}

RunReport mergeShards(const ExperimentPlan& plan, const fs::path& dir) {
  const std::vector<PlannedEpisode> eps = planEpisodes(plan);
  std::map<Key, std::size_t> index_of;
  for (const PlannedEpisode& e : eps) index_of[keyOf(plan, e)] = e.index;
  std::vector<std::optional<EpisodeRow>> done(eps.size());
  const std::string fp = planFingerprint(plan);
  int shards = 0;
  std::error_code ec;
  std::vector<fs::path> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    int k = 0, n = 0;
    char tail = 0;
    if (!entry.is_directory() || std::sscanf(name.c_str(), "shard_%d_of_%d%c", &k, &n, &tail) != 2)
      continue;
    if (shards != 0 && n != shards)
      throw ConfigError(dir.string() + ": shards of different counts (" + std::to_string(shards) +
                        " and " + std::to_string(n) + "); remove the stale ones");
    shards = n;
    found.push_back(entry.path());
  }
  if (found.empty()) throw ConfigError(dir.string() + ": no shard_K_of_N directories to merge");
  std::sort(found.begin(), found.end());
  claimDirectory(plan, dir);  // refuses a DIR of another experiment
  // rows already merged (or run locally) in DIR are kept
  for (EpisodeRow& r : readExisting(dir / "episodes.csv")) {
    const auto it = index_of.find(keyOf(r));
    if (it != index_of.end() && !done[it->second]) done[it->second] = std::move(r);
  }
  for (const fs::path& sd : found) {
    std::ifstream in(sd / "experiment.fingerprint");
    std::string got;
    std::getline(in, got);
    if (got != fp)
      throw ConfigError(sd.string() + ": holds another experiment (fingerprint '" + got +
                        "', this one " + fp + ")");
    for (EpisodeRow& r : readExisting(sd / "episodes.csv")) {
      const auto it = index_of.find(keyOf(r));
      if (it == index_of.end())
        throw ConfigError(sd.string() + ": episode (" + r.arm + ", " + r.scenario + ", " + r.start +
                          ", " + std::to_string(r.seed) + ") is not part of this experiment");
      if (done[it->second]) {
        // the same episode run twice (a requeued task): only the wall-clock columns may differ
        if (reproducibleColumns(done[it->second]->line) == reproducibleColumns(r.line)) continue;
        throw ConfigError(sd.string() + ": episode (" + r.arm + ", " + r.scenario + ", " + r.start +
                          ", " + std::to_string(r.seed) +
                          ") has a different result elsewhere (shards are not deterministic?)");
      }
      done[it->second] = std::move(r);
    }
  }
  RunReport report;
  report.total = eps.size();
  std::string text = episodesCsvHeader() + "\n";
  for (auto& r : done) {
    if (!r) continue;
    text += r->line + "\n";
    report.rows.push_back(std::move(*r));
  }
  report.resumed = report.rows.size();
  core::writeFileAtomically(dir / "episodes.csv", text);
  return report;
}

fs::path episodePathFile(const fs::path& dir, const EpisodeRow& row) {
  return dir / "paths" / row.arm /
         (row.scenario + "_" + row.start + "_seed" + std::to_string(row.seed) + ".csv");
}

RunReport runPlan(const ExperimentPlan& plan, const RunOptions& options) {
  if (options.jobs < 1) throw ConfigError("--jobs: must be at least 1");
  if (options.shard_count < 1 || options.shard_index < 0 ||
      options.shard_index >= options.shard_count)
    throw ConfigError("--shard: must be in [0, --shards)");
  const fs::path dir = options.dir;
  fs::create_directories(dir);
  claimDirectory(plan, dir);
  const fs::path csv = dir / "episodes.csv";

  const std::vector<PlannedEpisode> eps = planEpisodes(plan);
  std::map<Key, std::size_t> index_of;
  for (const PlannedEpisode& e : eps) index_of[keyOf(plan, e)] = e.index;

  const auto inShard = [&](std::size_t i) {
    return static_cast<int>(i % static_cast<std::size_t>(options.shard_count)) ==
           options.shard_index;
  };
  RunReport report;
  for (std::size_t i = 0; i < eps.size(); ++i) report.total += inShard(i);
  std::vector<std::optional<EpisodeRow>> done(eps.size());
  for (EpisodeRow& r : readExisting(csv)) {
    const auto it = index_of.find(keyOf(r));
    if (it == index_of.end() || !inShard(it->second))
      throw ConfigError(csv.string() + ": episode (" + r.arm + ", " + r.scenario + ", " + r.start +
                        ", " + std::to_string(r.seed) + ") is not part of this experiment" +
                        (options.shard_count > 1 ? " shard" : ""));
    if (!done[it->second]) {
      done[it->second] = std::move(r);
      ++report.resumed;
    }
  }
  // Start the append log afresh from what was read (drops a torn last line), atomically.
  {
    std::string text = episodesCsvHeader() + "\n";
    for (const auto& r : done)
      if (r) text += r->line + "\n";
    core::writeFileAtomically(csv, text);
  }
  const int log_fd = ::open(csv.c_str(), O_WRONLY | O_APPEND | O_CLOEXEC);
  if (log_fd < 0) throw std::runtime_error(csv.string() + ": cannot open for appending");

  ExperimentProgress prog;
  prog.total = report.total;
  prog.resumed = report.resumed;
  for (const auto& r : done)
    if (r && r->outcome != "reached") ++prog.not_reached;
  const auto t0 = std::chrono::steady_clock::now();
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto stopRequested = [&] { return options.stop && options.stop(); };

  std::vector<std::size_t> pending;
  for (const std::size_t i : launchOrder(eps, plan.arms.size()))
    if (!done[i] && inShard(i)) pending.push_back(i);
  std::size_t next = 0;
  std::vector<Worker> running;
  auto last_tick = std::chrono::steady_clock::now();

  const auto report_progress = [&](const EpisodeRow* last, const std::string& err) {
    if (!options.progress) return;
    prog.ran = report.ran;
    prog.errors = report.errors.size();
    prog.running = running.size();
    prog.elapsed_s = elapsed();
    prog.last = last;
    prog.last_error = err;
    options.progress(prog);
    last_tick = std::chrono::steady_clock::now();
  };

  const auto finish = [&](Worker& w, int status) {
    const PlannedEpisode& e = eps[w.episode];
    const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == kWorkerOk;
    const bool stopped = WIFEXITED(status) && WEXITSTATUS(status) == kWorkerStopped;
    if (ok && !w.out.empty() && w.out.back() == '\n') {
      const std::string line = w.out.substr(0, w.out.size() - 1);
      EpisodeRow row = parseEpisodeRow(line, "worker");
      writeAll(log_fd, line + "\n");
      ::fsync(log_fd);
      if (row.outcome != "reached") ++prog.not_reached;
      done[w.episode] = std::move(row);
      ++report.ran;
      report_progress(&*done[w.episode], "");
    } else if (stopped || report.interrupted) {
      // an interrupted episode is not a result
    } else {
      std::string msg = w.out;
      if (msg.rfind("ERROR ", 0) == 0) msg = msg.substr(6);
      while (!msg.empty() && msg.back() == '\n') msg.pop_back();
      if (WIFSIGNALED(status)) msg = "worker killed by signal " + std::to_string(WTERMSIG(status));
      if (msg.empty()) msg = "worker failed";
      msg = plan.arms[e.arm].name + " " + plan.scenarios[e.scenario].label + " " + e.start +
            " seed " + std::to_string(e.seed) + ": " + msg;
      report.errors.push_back(msg);
      report_progress(nullptr, msg);
    }
  };

  try {
    while (true) {
      if (!report.interrupted && stopRequested()) {
        report.interrupted = true;
        for (const Worker& w : running) ::kill(w.pid, SIGTERM);
      }
      while (!report.interrupted && static_cast<int>(running.size()) < options.jobs &&
             next < pending.size()) {
        int fds[2];
        if (::pipe(fds) != 0) throw std::runtime_error("pipe failed");
        std::fflush(stdout);
        std::fflush(stderr);
        const std::size_t ep = pending[next++];
        const pid_t pid = ::fork();
        if (pid < 0) throw std::runtime_error("fork failed");
        if (pid == 0) {
          ::close(fds[0]);
          ::close(log_fd);
          for (const Worker& w : running) ::close(w.fd);
          workerMain(plan, eps[ep], options, fds[1]);
        }
        ::close(fds[1]);
        running.push_back({pid, fds[0], ep, {}});
      }
      if (running.empty()) break;

      std::vector<pollfd> pfds;
      for (const Worker& w : running) pfds.push_back({w.fd, POLLIN, 0});
      const int n = ::poll(pfds.data(), pfds.size(), 200);
      if (n < 0 && errno != EINTR) throw std::runtime_error("poll failed");
      for (std::size_t i = running.size(); i-- > 0;) {
        if (n <= 0 || !(pfds[i].revents & (POLLIN | POLLHUP | POLLERR))) continue;
        Worker& w = running[i];
        char buf[4096];
        const ssize_t got = ::read(w.fd, buf, sizeof buf);
        if (got > 0) {
          w.out.append(buf, static_cast<std::size_t>(got));
          continue;
        }
        if (got < 0 && errno == EINTR) continue;
        // EOF: the worker is done
        ::close(w.fd);
        int status = 0;
        while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
        }
        Worker finished = std::move(w);
        running.erase(running.begin() + static_cast<std::ptrdiff_t>(i));
        finish(finished, status);
      }
      if (std::chrono::steady_clock::now() - last_tick > std::chrono::seconds(1))
        report_progress(nullptr, "");
    }
  } catch (...) {
    // never leave workers behind: stop and reap the ones still running, then report the fault
    for (const Worker& w : running) {
      ::kill(w.pid, SIGTERM);
      ::close(w.fd);
      int status = 0;
      while (::waitpid(w.pid, &status, 0) < 0 && errno == EINTR) {
      }
    }
    ::close(log_fd);
    throw;
  }
  ::close(log_fd);

  // Canonical order, atomically: the same bytes however the run was split.
  std::string text = episodesCsvHeader() + "\n";
  for (auto& r : done) {
    if (!r) continue;
    text += r->line + "\n";
    report.rows.push_back(std::move(*r));
  }
  core::writeFileAtomically(csv, text);
  return report;
}

}  // namespace turf::apps
