// Experiment reports (see header). McNemar's exact test: Q. McNemar, Psychometrika 12 (1947)
// 153-157 (the binomial form on discordant pairs). Wilson interval: wilsonInterval() in
// experiment.cpp. OMPL's log format: ompl/ompl doc/markdown/benchmark.md (EBNF) as read by
// ompl_benchmark_statistics (run lines are values each followed by "; "). Wilcoxon
// signed-rank test: F. Wilcoxon, Biometrics Bulletin 1 (1945) 80-83; tie-corrected variance
// n(n+1)(2n+1)/24 - sum(t^3 - t)/48.
#include "turf/apps/experiment_report.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <sstream>
#include <stdexcept>

#include "turf/apps/experiment.hpp"
#include "turf/core/atomic_file.hpp"
#include "turf/scenarios/wiring.hpp"

namespace turf::apps {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string>& outcomeNames() {
  static const std::vector<std::string> n{"reached", "collision", "stuck",
                                          "fell",    "timeout",   "physics_error"};
  return n;
}

double median(std::vector<double> v) {
  if (v.empty()) return std::nan("");
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

GroupSummary summarise(const std::vector<const EpisodeRow*>& rows) {
  GroupSummary g;
  std::vector<double> times, clear, mean_clear, lengths, stuck, replan_median;
  double score = 0.0;
  for (const std::string& o : outcomeNames()) g.outcomes[o] = 0;
  for (const EpisodeRow* r : rows) {
    ++g.episodes;
    ++g.outcomes[r->outcome];
    if (r->outcome == "reached") ++g.reached;
    if (r->time_to_goal_s) times.push_back(*r->time_to_goal_s);
    clear.push_back(r->min_clearance_m);
    if (r->mean_clearance_m) mean_clear.push_back(*r->mean_clearance_m);
    lengths.push_back(r->path_length_m);
    stuck.push_back(r->time_stuck_s);
    score += r->barn_score;
    if (r->replan_wall_median_ms) replan_median.push_back(*r->replan_wall_median_ms);
    if (r->replan_wall_max_ms && !(*r->replan_wall_max_ms <= g.replan_wall_max_ms))
      g.replan_wall_max_ms = *r->replan_wall_max_ms;  // NaN start: the first one is taken
  }
  std::tie(g.reach_low, g.reach_high) = wilsonInterval(g.reached, g.episodes);
  g.time_to_goal_s = bootstrapMedian(times, kBootstrapSeed);
  g.min_clearance_m = bootstrapMedian(clear, kBootstrapSeed);
  g.mean_clearance_m = bootstrapMedian(mean_clear, kBootstrapSeed);
  g.path_length_m = bootstrapMedian(lengths, kBootstrapSeed);
  g.time_stuck_s = bootstrapMedian(stuck, kBootstrapSeed);
  g.mean_barn_score = g.episodes ? score / g.episodes : 0.0;
  g.replan_wall_median_ms = median(replan_median);
  return g;
}

std::string num(double v, const char* f = "%.3f") {
  if (std::isnan(v)) return "-";
  char b[64];
  std::snprintf(b, sizeof b, f, v);
  std::string t = b;  // a value that rounds to zero has no minus sign
  if (t[0] == '-' && t.find_first_not_of("-0.") == std::string::npos) t.erase(0, 1);
  return t;
}

/// "median (low-high)", or "-" when there are no values.
std::string withInterval(const MedianInterval& m, const char* f) {
  if (m.n == 0) return "-";
  return num(m.median, f) + " (" + num(m.low, f) + " to " + num(m.high, f) + ")";
}

nlohmann::json orNull(double v) {
  return std::isnan(v) ? nlohmann::json() : nlohmann::json(v);
}

/// {"n", "median", "bootstrap95": [low, high]} (nulls when n = 0).
nlohmann::json intervalJson(const MedianInterval& m) {
  return {{"n", m.n},
          {"median", orNull(m.median)},
          {"bootstrap95", nlohmann::json::array({orNull(m.low), orNull(m.high)})}};
}

nlohmann::json groupJson(const GroupSummary& g) {
  nlohmann::json j;
  j["arm"] = g.arm;
  j["planner"] = g.planner;
  if (!g.scenario.empty()) j["scenario"] = g.scenario;
  if (!g.start.empty()) j["start"] = g.start;
  j["episodes"] = g.episodes;
  j["reached"] = g.reached;
  j["outcomes"] = g.outcomes;
  j["reach_rate"] = g.episodes ? double(g.reached) / g.episodes : 0.0;
  j["reach_rate_wilson95"] = {g.reach_low, g.reach_high};
  j["median_time_to_goal_s"] = orNull(g.time_to_goal_s.median);
  j["median_min_clearance_m"] = orNull(g.min_clearance_m.median);
  j["median_mean_clearance_m"] = orNull(g.mean_clearance_m.median);
  j["median_path_length_m"] = orNull(g.path_length_m.median);
  j["median_time_stuck_s"] = orNull(g.time_stuck_s.median);
  j["time_to_goal_s"] = intervalJson(g.time_to_goal_s);
  j["min_clearance_m"] = intervalJson(g.min_clearance_m);
  j["mean_clearance_m"] = intervalJson(g.mean_clearance_m);
  j["path_length_m"] = intervalJson(g.path_length_m);
  j["time_stuck_s"] = intervalJson(g.time_stuck_s);
  j["mean_barn_score"] = g.mean_barn_score;
  j["replan_wall_median_ms"] = orNull(g.replan_wall_median_ms);
  j["replan_wall_max_ms"] = orNull(g.replan_wall_max_ms);
  return j;
}

std::string groupRow(const GroupSummary& g, bool cell) {
  std::ostringstream os;
  os << "| " << g.arm << " | " << g.planner << " | ";
  if (cell) os << g.scenario << " | " << g.start << " | ";
  os << g.episodes << " | ";
  for (const std::string& o : outcomeNames()) os << g.outcomes.at(o) << " | ";
  os << num(g.episodes ? double(g.reached) / g.episodes : 0.0, "%.2f") << " ("
     << num(g.reach_low, "%.2f") << "-" << num(g.reach_high, "%.2f") << ") | "
     << withInterval(g.time_to_goal_s, "%.2f") << " | " << withInterval(g.min_clearance_m, "%.3f")
     << " | " << withInterval(g.mean_clearance_m, "%.3f") << " | "
     << withInterval(g.path_length_m, "%.2f") << " | " << withInterval(g.time_stuck_s, "%.2f")
     << " | " << num(g.mean_barn_score) << " | " << num(g.replan_wall_median_ms, "%.3g") << " / "
     << num(g.replan_wall_max_ms, "%.3g") << " |\n";
  return os.str();
}

std::string groupHeader(bool cell) {
  std::string h = "| arm | planner | ";
  if (cell) h += "scenario | start | ";
  h += "n | reached | collision | stuck | fell | timeout | physics error | reach rate (Wilson 95%) "
       "| median time to goal s (95% CI) | median min clearance m (95% CI) | median mean "
       "clearance m (95% CI) | median path m (95% CI) | median time stuck s (95% CI) | mean BARN "
       "score | replan ms, median / max (wall clock) |\n|";
  const int cols = (cell ? 4 : 2) + 1 + 6 + 8;
  for (int i = 0; i < cols; ++i) h += "---|";
  return h + "\n";
}

// ---- paths plot -------------------------------------------------------------------------

}  // namespace

std::vector<scenarios::PlanarPoint> readEpisodePath(const fs::path& file) {
  std::vector<scenarios::PlanarPoint> out;
  std::ifstream in(file);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    double x = 0, y = 0;
    if (std::sscanf(line.c_str(), "%lf,%lf", &x, &y) == 2) out.push_back({x, y});
  }
  return out;
}

namespace {

std::vector<cv::Point2d> readPath(const fs::path& file) {
  std::vector<cv::Point2d> out;
  for (const scenarios::PlanarPoint& p : readEpisodePath(file)) out.emplace_back(p.x_m, p.y_m);
  return out;
}

const cv::Scalar& armColour(std::size_t i) {  // BGR, distinguishable on white
  static const std::vector<cv::Scalar> c{{200, 80, 20},  {20, 120, 230}, {40, 160, 40},
                                         {160, 40, 160}, {30, 30, 200},  {140, 140, 0},
                                         {90, 90, 90},   {0, 190, 240}};
  return c[i % c.size()];
}

void writePng(const cv::Mat& img, const fs::path& file) {
  std::vector<std::uint8_t> png;
  if (!cv::imencode(".png", img, png)) throw std::runtime_error(file.string() + ": cannot encode");
  core::writeFileAtomically(
      file, std::string_view(reinterpret_cast<const char*>(png.data()), png.size()));
}

/// Quantile q of sorted values (linear interpolation between order statistics).
double quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::nan("");
  const double pos = q * (sorted.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(lo + 1, sorted.size() - 1);
  return sorted[lo] + (pos - lo) * (sorted[hi] - sorted[lo]);
}

/// One box-plot panel (Tukey: box = quartiles, line = median, whiskers = furthest values within
/// 1.5 IQR, dots = the rest) of `values[a]` per arm, drawn into `img` at x offset `x0`.
void drawBoxPanel(cv::Mat& img, int x0, int width, const std::string& title,
                  const std::vector<std::vector<double>>& values, const ExperimentPlan& plan) {
  const int top = 50, bottom = img.rows - 70, left = x0 + 60;
  double lo = 1e300, hi = -1e300;
  for (const auto& v : values)
    for (const double x : v) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    }
  if (lo > hi) {
    lo = 0.0;
    hi = 1.0;
  }
  if (hi - lo < 1e-6) {
    lo -= 0.5;
    hi += 0.5;
  }
  const double pad = 0.05 * (hi - lo);
  lo -= pad;
  hi += pad;
  const auto py = [&](double v) {
    return bottom - static_cast<int>(std::lround((v - lo) / (hi - lo) * (bottom - top)));
  };
  const cv::Scalar axis(60, 60, 60), grid(225, 225, 225);
  // enough decimals that the six tick labels differ (a narrow range needs more than two)
  const int digits = std::clamp(static_cast<int>(std::ceil(-std::log10((hi - lo) / 5))), 1, 6);
  const std::string tick_format = "%." + std::to_string(digits) + "f";
  for (int k = 0; k <= 5; ++k) {
    const double v = lo + k * (hi - lo) / 5;
    cv::line(img, {left, py(v)}, {x0 + width - 10, py(v)}, grid, 1);
    cv::putText(img, num(v, tick_format.c_str()), {x0 + 5, py(v) + 4}, cv::FONT_HERSHEY_SIMPLEX,
                0.38, axis, 1, cv::LINE_AA);
  }
  cv::rectangle(img, {left, top}, {x0 + width - 10, bottom}, axis, 1);
  cv::putText(img, title, {x0 + 10, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  const int slot = (x0 + width - 10 - left) / std::max<int>(1, static_cast<int>(values.size()));
  for (std::size_t a = 0; a < values.size(); ++a) {
    const int cx = left + slot * static_cast<int>(a) + slot / 2, half = std::max(8, slot / 4);
    cv::putText(img, plan.arms[a].name, {cx - slot / 2 + 4, bottom + 18}, cv::FONT_HERSHEY_SIMPLEX,
                0.38, armColour(a), 1, cv::LINE_AA);
    cv::putText(img, "n=" + std::to_string(values[a].size()), {cx - slot / 2 + 4, bottom + 36},
                cv::FONT_HERSHEY_SIMPLEX, 0.38, axis, 1, cv::LINE_AA);
    std::vector<double> v = values[a];
    if (v.empty()) continue;
    std::sort(v.begin(), v.end());
    const double q1 = quantile(v, 0.25), q2 = quantile(v, 0.5), q3 = quantile(v, 0.75);
    const double iqr = q3 - q1;
    double wl = q1, wh = q3;
    for (const double x : v) {
      if (x >= q1 - 1.5 * iqr) wl = std::min(wl, x);
      if (x <= q3 + 1.5 * iqr) wh = std::max(wh, x);
    }
    cv::rectangle(img, {cx - half, py(q3)}, {cx + half, py(q1)}, armColour(a), 2);
    cv::line(img, {cx - half, py(q2)}, {cx + half, py(q2)}, cv::Scalar(0, 0, 0), 2);
    cv::line(img, {cx, py(q3)}, {cx, py(wh)}, armColour(a), 1);
    cv::line(img, {cx, py(q1)}, {cx, py(wl)}, armColour(a), 1);
    cv::line(img, {cx - half / 2, py(wh)}, {cx + half / 2, py(wh)}, armColour(a), 1);
    cv::line(img, {cx - half / 2, py(wl)}, {cx + half / 2, py(wl)}, armColour(a), 1);
    for (const double x : v)
      if (x < wl || x > wh) cv::circle(img, {cx, py(x)}, 2, armColour(a), cv::FILLED, cv::LINE_AA);
  }
}

/// boxplots.png: time to goal (reached episodes), minimum and mean clearance (all episodes)
/// per arm.
void writeBoxPlots(const ExperimentPlan& plan, const std::vector<EpisodeRow>& rows,
                   const fs::path& file) {
  const std::size_t arms = plan.arms.size();
  std::vector<std::vector<double>> times(arms), clear(arms), mean_clear(arms);
  for (const EpisodeRow& r : rows) {
    for (std::size_t a = 0; a < arms; ++a) {
      if (plan.arms[a].name != r.arm) continue;
      if (r.time_to_goal_s) times[a].push_back(*r.time_to_goal_s);
      clear[a].push_back(r.min_clearance_m);
      if (r.mean_clearance_m) mean_clear[a].push_back(*r.mean_clearance_m);
    }
  }
  const int panel = 140 + 110 * static_cast<int>(arms);
  cv::Mat img(460, 3 * panel, CV_8UC3, cv::Scalar(255, 255, 255));
  drawBoxPanel(img, 0, panel, "time to goal s (reached episodes)", times, plan);
  drawBoxPanel(img, panel, panel, "minimum clearance m (all episodes)", clear, plan);
  drawBoxPanel(img, 2 * panel, panel, "mean clearance m (time-averaged)", mean_clear, plan);
  writePng(img, file);
}

std::string hostName() {
  char h[256] = {};
  if (::gethostname(h, sizeof h - 1) != 0 || !h[0]) return "localhost";
  for (char* c = h; *c; ++c)
    if (*c == ' ') *c = '_';
  return h;
}

std::string nowText() {
  const std::time_t t = std::time(nullptr);
  char b[64];
  std::strftime(b, sizeof b, "%Y-%m-%d %H:%M:%S", std::localtime(&t));
  return b;
}

}  // namespace

void writePathsPlot(const ExperimentPlan& plan, std::size_t s, const std::string& start,
                    const std::vector<EpisodeRow>& rows, const fs::path& dir) {
  const scenarios::Scenario& sc = plan.scenarios[s].scenario;
  const std::string& label = plan.scenarios[s].label;
  std::vector<std::vector<std::pair<const EpisodeRow*, std::vector<cv::Point2d>>>> per_arm(
      plan.arms.size());
  double min_x = -0.5, max_x = sc.goal_m.x() + 0.5, min_y = -1.0, max_y = 1.0;
  const auto include = [&](double x, double y, double pad) {
    min_x = std::min(min_x, x - pad);
    max_x = std::max(max_x, x + pad);
    min_y = std::min(min_y, y - pad);
    max_y = std::max(max_y, y + pad);
  };
  for (const auto& p : sc.world.posts) include(p.position_m.x(), p.position_m.y(), 0.3);
  for (const EpisodeRow& r : rows) {
    if (r.scenario != label || r.start != start) continue;
    std::size_t a = 0;
    while (a < plan.arms.size() && plan.arms[a].name != r.arm) ++a;
    if (a == plan.arms.size()) continue;
    std::vector<cv::Point2d> path = readPath(episodePathFile(dir, r));
    for (const auto& p : path) include(p.x, p.y, 0.2);
    per_arm[a].emplace_back(&r, std::move(path));
  }
  // keep the plot a sane size whatever a path did
  min_x = std::max(min_x, -10.0);
  min_y = std::max(min_y, -10.0);
  max_x = std::min(max_x, 10.0);
  max_y = std::min(max_y, 10.0);
  const double ppm = 160.0;
  const int margin = 50, legend = 22 * static_cast<int>(plan.arms.size()) + 30;
  const auto px = [&](double x, double y) {
    return cv::Point(margin + static_cast<int>(std::lround((x - min_x) * ppm)),
                     margin + static_cast<int>(std::lround((max_y - y) * ppm)));
  };
  cv::Mat img(px(min_x, min_y).y + margin + legend, px(max_x, min_y).x + margin, CV_8UC3,
              cv::Scalar(255, 255, 255));
  const cv::Scalar grid(225, 225, 225), text(60, 60, 60);
  for (double x = std::ceil(min_x * 2) / 2; x <= max_x + 1e-9; x += 0.5) {
    cv::line(img, px(x, min_y), px(x, max_y), grid, 1);
    cv::putText(img, num(x, "%.1f"), px(x, min_y) + cv::Point(-12, 18), cv::FONT_HERSHEY_SIMPLEX,
                0.4, text, 1, cv::LINE_AA);
  }
  for (double y = std::ceil(min_y * 2) / 2; y <= max_y + 1e-9; y += 0.5) {
    cv::line(img, px(min_x, y), px(max_x, y), grid, 1);
    cv::putText(img, num(y, "%.1f"), px(min_x, y) + cv::Point(-38, 4), cv::FONT_HERSHEY_SIMPLEX,
                0.4, text, 1, cv::LINE_AA);
  }
  cv::rectangle(img, px(min_x, max_y), px(max_x, min_y), text, 1);
  for (const auto& p : sc.world.posts) {
    const cv::Scalar colour = p.is_goalpost ? cv::Scalar(60, 170, 40) : cv::Scalar(40, 40, 40);
    cv::circle(img, px(p.position_m.x(), p.position_m.y()),
               static_cast<int>(std::lround(p.radius_m * ppm)), colour, cv::FILLED, cv::LINE_AA);
  }
  const cv::Point goal = px(sc.goal_m.x(), sc.goal_m.y());
  cv::drawMarker(img, goal, cv::Scalar(0, 0, 220), cv::MARKER_CROSS, 18, 2);
  cv::circle(img, goal, static_cast<int>(sc.limits.goal_tolerance_m * ppm), cv::Scalar(0, 0, 220),
             1, cv::LINE_AA);
  for (std::size_t a = 0; a < per_arm.size(); ++a) {
    for (const auto& [row, path] : per_arm[a]) {
      std::vector<cv::Point> pts;
      for (const auto& p : path) pts.push_back(px(p.x, p.y));
      if (pts.size() >= 2) cv::polylines(img, pts, false, armColour(a), 1, cv::LINE_AA);
      if (!pts.empty() && row->outcome != "reached")
        cv::drawMarker(img, pts.back(), armColour(a), cv::MARKER_TILTED_CROSS, 10, 2);
    }
  }
  int y = img.rows - legend + 10;
  for (std::size_t a = 0; a < per_arm.size(); ++a) {
    int reached = 0;
    for (const auto& [row, path] : per_arm[a]) reached += row->outcome == "reached";
    char line[256];
    std::snprintf(line, sizeof line, "%s (%s): reached %d/%zu", plan.arms[a].name.c_str(),
                  plan.arms[a].planner.c_str(), reached, per_arm[a].size());
    cv::line(img, {margin, y - 4}, {margin + 30, y - 4}, armColour(a), 3);
    cv::putText(img, line, {margin + 40, y}, cv::FONT_HERSHEY_SIMPLEX, 0.45, cv::Scalar(0, 0, 0), 1,
                cv::LINE_AA);
    y += 22;
  }
  cv::putText(img, "x: episode ended without reaching the goal", {margin, y},
              cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(80, 80, 80), 1, cv::LINE_AA);
  const std::string title =
      plan.name + "  scenario=" + label + "  start=" + start + "  true paths of every arm and seed";
  cv::putText(img, title, {margin, 30}, cv::FONT_HERSHEY_SIMPLEX, 0.5, cv::Scalar(0, 0, 0), 1,
              cv::LINE_AA);
  writePng(img, dir / ("paths_" + label + "_" + start + ".png"));
}

MedianInterval bootstrapMedian(const std::vector<double>& values, std::uint64_t seed, int resamples,
                               double level) {
  if (resamples < 1) throw std::invalid_argument("bootstrapMedian: resamples must be >= 1");
  if (!(level > 0.0 && level < 1.0))
    throw std::invalid_argument("bootstrapMedian: level must be in (0, 1)");
  if (values.size() > 0xFFFFFFFFu) throw std::invalid_argument("bootstrapMedian: too many values");
  MedianInterval m;
  m.n = static_cast<int>(values.size());
  if (values.empty()) return m;
  m.median = median(values);
  const std::size_t n = values.size();
  std::uint64_t state = seed;
  const auto next = [&state] {  // SplitMix64 (Steele, Lea & Flood 2014)
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  };
  std::vector<double> sample(n), medians(static_cast<std::size_t>(resamples));
  for (double& med : medians) {
    for (double& v : sample) {
      // multiply-shift maps the top 32 random bits onto [0, n) (Lemire 2019; bias < n / 2^32)
      const auto k =
          static_cast<std::size_t>(((next() >> 32) * static_cast<std::uint64_t>(n)) >> 32);
      v = values[k];
    }
    // the median of the resample, in place (the middle order statistics, as median() does)
    const auto mid = sample.begin() + static_cast<std::ptrdiff_t>(n / 2);
    std::nth_element(sample.begin(), mid, sample.end());
    med = *mid;
    if (n % 2 == 0) med = 0.5 * (med + *std::max_element(sample.begin(), mid));
  }
  std::sort(medians.begin(), medians.end());
  m.low = quantile(medians, 0.5 * (1.0 - level));
  m.high = quantile(medians, 0.5 * (1.0 + level));
  return m;
}

double mcnemarExactP(int b, int c) {
  const int n = b + c;
  if (n <= 0) return 1.0;
  const int k = std::min(b, c);
  // P(X <= k) for X ~ Bin(n, 1/2), summed in log space for large n
  double sum = 0.0;
  for (int i = 0; i <= k; ++i)
    sum += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) -
                    n * std::log(2.0));
  return std::min(1.0, 2.0 * sum);
}

WilcoxonResult wilcoxonSignedRank(const std::vector<double>& differences) {
  WilcoxonResult r;
  std::vector<double> d;
  for (const double x : differences)
    if (std::abs(x) >= 1e-9) d.push_back(x);
  const int n = static_cast<int>(d.size());
  r.nonzero = n;
  if (n == 0) return r;
  std::vector<int> order(d.size());
  for (int i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(),
            [&](int a, int b) { return std::abs(d[a]) < std::abs(d[b]); });
  std::vector<int> rank2(d.size());  // doubled mean ranks (integers)
  double tie_term = 0.0;
  for (int i = 0; i < n;) {
    int j = i;
    while (j + 1 < n && std::abs(std::abs(d[order[j + 1]]) - std::abs(d[order[i]])) < 1e-9) ++j;
    for (int k = i; k <= j; ++k) rank2[order[k]] = (i + 1) + (j + 1);  // 2 x mean rank
    const double t = j - i + 1;
    tie_term += t * t * t - t;
    i = j + 1;
  }
  int w2 = 0;
  for (int i = 0; i < n; ++i)
    if (d[i] > 0) w2 += rank2[i];
  r.w_plus = w2 / 2.0;
  if (n <= 25) {
    // count of sign assignments per doubled rank sum
    const int max2 = n * (n + 1);
    std::vector<double> ways(static_cast<std::size_t>(max2) + 1, 0.0);
    ways[0] = 1.0;
    for (int i = 0; i < n; ++i)
      for (int s = max2; s >= rank2[i]; --s) ways[s] += ways[s - rank2[i]];
    double le = 0.0, ge = 0.0;
    for (int s = 0; s <= max2; ++s) {
      if (s <= w2) le += ways[s];
      if (s >= w2) ge += ways[s];
    }
    const double total = std::ldexp(1.0, n);
    r.p_value = std::min(1.0, 2.0 * std::min(le, ge) / total);
  } else {
    const double mean = n * (n + 1) / 4.0;
    const double var = n * (n + 1) * (2.0 * n + 1) / 24.0 - tie_term / 48.0;
    if (var <= 0) return r;
    const double diff = r.w_plus - mean;
    const double z = (diff - 0.5 * ((diff > 0) - (diff < 0))) / std::sqrt(var);
    r.p_value = std::min(1.0, std::erfc(std::abs(z) / std::sqrt(2.0)));
  }
  return r;
}

std::vector<GroupSummary> summariseArms(const ExperimentPlan& plan,
                                        const std::vector<EpisodeRow>& rows) {
  std::vector<GroupSummary> out;
  for (const ExperimentArm& a : plan.arms) {
    std::vector<const EpisodeRow*> g;
    for (const EpisodeRow& r : rows)
      if (r.arm == a.name) g.push_back(&r);
    GroupSummary s = summarise(g);
    s.arm = a.name;
    s.planner = a.planner;
    out.push_back(std::move(s));
  }
  return out;
}

std::vector<GroupSummary> summariseCells(const ExperimentPlan& plan,
                                         const std::vector<EpisodeRow>& rows) {
  std::vector<GroupSummary> out;
  for (const ExperimentArm& a : plan.arms) {
    for (std::size_t s = 0; s < plan.scenarios.size(); ++s) {
      for (const std::string& st : planStarts(plan, s)) {
        std::vector<const EpisodeRow*> g;
        for (const EpisodeRow& r : rows)
          if (r.arm == a.name && r.scenario == plan.scenarios[s].label && r.start == st)
            g.push_back(&r);
        GroupSummary sum = summarise(g);
        sum.arm = a.name;
        sum.planner = a.planner;
        sum.scenario = plan.scenarios[s].label;
        sum.start = st;
        out.push_back(std::move(sum));
      }
    }
  }
  return out;
}

std::vector<PairedComparison> compareArms(const ExperimentPlan& plan,
                                          const std::vector<EpisodeRow>& rows) {
  using Key = std::tuple<std::string, std::string, std::uint64_t>;
  std::vector<std::map<Key, bool>> reached(plan.arms.size());
  std::vector<std::map<Key, double>> times(plan.arms.size());
  for (const EpisodeRow& r : rows) {
    for (std::size_t a = 0; a < plan.arms.size(); ++a) {
      if (plan.arms[a].name != r.arm) continue;
      reached[a][{r.scenario, r.start, r.seed}] = r.outcome == "reached";
      if (r.time_to_goal_s) times[a][{r.scenario, r.start, r.seed}] = *r.time_to_goal_s;
    }
  }
  std::vector<PairedComparison> out;
  for (std::size_t i = 0; i < plan.arms.size(); ++i) {
    for (std::size_t j = i + 1; j < plan.arms.size(); ++j) {
      PairedComparison c;
      c.arm_a = plan.arms[i].name;
      c.arm_b = plan.arms[j].name;
      for (const auto& [key, a_ok] : reached[i]) {
        const auto it = reached[j].find(key);
        if (it == reached[j].end()) continue;
        ++c.pairs;
        const bool b_ok = it->second;
        if (a_ok && b_ok)
          ++c.both;
        else if (a_ok)
          ++c.only_a;
        else if (b_ok)
          ++c.only_b;
        else
          ++c.neither;
      }
      c.p_value = mcnemarExactP(c.only_a, c.only_b);
      std::vector<double> diffs;
      for (const auto& [key, t] : times[i]) {
        const auto it = times[j].find(key);
        if (it != times[j].end()) diffs.push_back(t - it->second);
      }
      c.time_pairs = static_cast<int>(diffs.size());
      c.median_time_diff_s = median(diffs);
      c.wilcoxon_p = wilcoxonSignedRank(diffs).p_value;
      out.push_back(c);
    }
  }
  return out;
}

std::string summaryMarkdown(const ExperimentPlan& plan, const RunReport& report) {
  std::ostringstream os;
  os << "# Experiment `" << plan.name << "`\n\n";
  os << "Fingerprint `" << planFingerprint(plan) << "`; " << report.rows.size() << " of "
     << report.total << " episodes finished" << (report.complete() ? "" : " (INCOMPLETE)") << "; "
     << plan.arms.size() << " arms x " << report.total / std::max<std::size_t>(1, plan.arms.size())
     << " episodes each (" << plan.scenarios.size() << " scenarios x their starts x "
     << plan.seeds.size() << " seeds, the same for every arm).\n\n";
  os << "Medians with percentile-bootstrap 95% intervals (" << kBootstrapResamples
     << " resamples, seed " << kBootstrapSeed << "). Time stuck: seconds in "
     << num(scenarios::StuckTimeParams{}.window_s, "%g")
     << " s windows in which the true torso stayed within "
     << num(scenarios::StuckTimeParams{}.radius_m, "%g")
     << " m. "
        "Replan times are wall-clock measurements (median over episodes of each episode's "
        "median / largest of any episode), so they differ between runs; every other figure is "
        "reproducible.\n\n";
  os << "## Per arm (all scenarios and starts)\n\n" << groupHeader(false);
  for (const GroupSummary& g : summariseArms(plan, report.rows)) os << groupRow(g, false);
  os << "\n## Per arm, scenario and start\n\n" << groupHeader(true);
  for (const GroupSummary& g : summariseCells(plan, report.rows)) os << groupRow(g, true);
  const auto cmp = compareArms(plan, report.rows);
  if (!cmp.empty()) {
    os << "\n## Paired comparisons (same scenario, start and seed; McNemar exact test on "
          "reached; Wilcoxon signed-rank on time to goal over the pairs where both reached, "
          "zero differences dropped)\n\n"
       << "| arm A | arm B | pairs | both reached | only A | only B | neither | reach A - B | "
          "McNemar p | median time A - B s (both reached) | Wilcoxon p |\n"
          "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const PairedComparison& c : cmp) {
      os << "| " << c.arm_a << " | " << c.arm_b << " | " << c.pairs << " | " << c.both << " | "
         << c.only_a << " | " << c.only_b << " | " << c.neither << " | "
         << num(c.pairs ? double(c.only_a - c.only_b) / c.pairs : 0.0, "%+.3f") << " | "
         << num(c.p_value, "%.4g") << " | " << num(c.median_time_diff_s, "%+.2f") << " | "
         << (c.time_pairs ? num(c.wilcoxon_p, "%.4g") : "-") << " |\n";
    }
  }
  return os.str();
}

std::string summaryJson(const ExperimentPlan& plan, const RunReport& report) {
  nlohmann::json j;
  j["experiment"] = plan.name;
  j["fingerprint"] = planFingerprint(plan);
  j["episodes_total"] = report.total;
  j["episodes_finished"] = report.rows.size();
  j["complete"] = report.complete();
  j["bootstrap"] = {{"method", "percentile"},
                    {"statistic", "median"},
                    {"level", 0.95},
                    {"resamples", kBootstrapResamples},
                    {"seed", kBootstrapSeed}};
  nlohmann::json arms = nlohmann::json::array();
  for (const GroupSummary& g : summariseArms(plan, report.rows)) arms.push_back(groupJson(g));
  j["arms"] = arms;
  nlohmann::json cells = nlohmann::json::array();
  for (const GroupSummary& g : summariseCells(plan, report.rows)) cells.push_back(groupJson(g));
  j["cells"] = cells;
  nlohmann::json cmp = nlohmann::json::array();
  for (const PairedComparison& c : compareArms(plan, report.rows)) {
    cmp.push_back({{"arm_a", c.arm_a},
                   {"arm_b", c.arm_b},
                   {"pairs", c.pairs},
                   {"both_reached", c.both},
                   {"only_a", c.only_a},
                   {"only_b", c.only_b},
                   {"neither", c.neither},
                   {"test", "mcnemar_exact"},
                   {"p_value", c.p_value},
                   {"time_pairs", c.time_pairs},
                   {"median_time_diff_s", std::isnan(c.median_time_diff_s)
                                              ? nlohmann::json()
                                              : nlohmann::json(c.median_time_diff_s)},
                   {"wilcoxon_signed_rank_p", c.wilcoxon_p}});
  }
  j["paired"] = cmp;
  return j.dump(2) + "\n";
}

std::string omplBenchmarkLog(const ExperimentPlan& plan, const std::vector<EpisodeRow>& rows,
                             const std::string& experiment, const std::string& host,
                             const std::string& date) {
  std::ostringstream os;
  std::size_t max_runs = 0;
  double total_s = 0.0;
  for (const ExperimentArm& a : plan.arms) {
    std::size_t n = 0;
    for (const EpisodeRow& r : rows) n += r.arm == a.name;
    max_runs = std::max(max_runs, n);
  }
  for (const EpisodeRow& r : rows) total_s += r.sim_time_s;
  double limit_s = plan.duration_s.value_or(0.0);
  if (!plan.duration_s)
    for (const PlanScenario& ps : plan.scenarios)
      limit_s = std::max(limit_s, ps.scenario.limits.duration_s);
  os << "turf version 0.1.0\n";
  os << "Experiment " << experiment << "\n";
  os << "3 experiment properties\n";
  os << "scenarios INTEGER = " << plan.scenarios.size() << "\n";
  os << "seeds INTEGER = " << plan.seeds.size() << "\n";
  os << "arms INTEGER = " << plan.arms.size() << "\n";
  os << "Running on " << host << "\n";
  os << "Starting at " << date << "\n";
  os << "<<<|\n";
  os << "turf closed-loop episodes (camera -> grid -> planner -> walk); time = simulated episode "
        "time s; fingerprint "
     << planFingerprint(plan) << "\n";
  for (const PlanScenario& ps : plan.scenarios) os << "scenario " << ps.label << "\n";
  os << "|>>>\n";
  os << "<<<|\n" << defaultJobs() << " online CPUs\n|>>>\n";
  os << (plan.seeds.empty() ? 0 : plan.seeds.front()) << " is the random seed\n";
  os << limit_s << " seconds per run\n";
  os << "0 MB per run\n";
  os << max_runs << " runs per planner\n";
  os << total_s << " seconds spent to collect the data\n";
  os << "1 enum type\n";
  os << "outcome";
  for (const std::string& o : outcomeNames()) os << "|" << o;
  os << "\n";
  os << plan.arms.size() << " planners\n";
  for (const ExperimentArm& a : plan.arms) {
    os << a.name << "\n";
    os << (1 + a.planner_params.size()) << " common properties\n";
    os << "planner = " << a.planner << "\n";
    for (const core::ParamText& p : a.planner_params) os << p.key << " = " << p.value << "\n";
    os << "17 properties for each run\n"
          "barn score REAL\n"
          "camera frames INTEGER\n"
          "contacts INTEGER\n"
          "episode seed INTEGER\n"
          "mean clearance REAL\n"
          "min clearance REAL\n"
          "outcome ENUM\n"
          "replan time max REAL\n"
          "replan time median REAL\n"
          "replans INTEGER\n"
          "scenario STRING\n"
          "solution length REAL\n"
          "solved BOOLEAN\n"
          "start STRING\n"
          "time REAL\n"
          "time stuck REAL\n"
          "time to goal REAL\n";
    std::size_t n = 0;
    for (const EpisodeRow& r : rows) n += r.arm == a.name;
    os << n << " runs\n";
    for (const EpisodeRow& r : rows) {
      if (r.arm != a.name) continue;
      const auto it = std::find(outcomeNames().begin(), outcomeNames().end(), r.outcome);
      const auto opt = [](const std::optional<double>& v, const char* f) {
        return v ? num(*v, f) : std::string();
      };
      os << num(r.barn_score, "%.4f") << "; " << r.camera_frames << "; " << r.contacts << "; "
         << r.seed << "; " << opt(r.mean_clearance_m, "%.4f") << "; "
         << num(r.min_clearance_m, "%.4f") << "; " << (it - outcomeNames().begin()) << "; "
         << opt(r.replan_wall_max_ms, "%.4f") << "; " << opt(r.replan_wall_median_ms, "%.4f")
         << "; " << r.replans << "; " << r.scenario << "; " << num(r.path_length_m, "%.4f") << "; "
         << (r.outcome == "reached" ? 1 : 0) << "; " << r.start << "; " << num(r.sim_time_s, "%.3f")
         << "; " << num(r.time_stuck_s, "%.3f") << "; " << opt(r.time_to_goal_s, "%.3f") << "; \n";
    }
    os << ".\n";
  }
  return os.str();
}

void writeReports(const ExperimentPlan& plan, const RunReport& report, const fs::path& dir) {
  core::writeFileAtomically(dir / "summary.md", summaryMarkdown(plan, report));
  core::writeFileAtomically(dir / "summary.json", summaryJson(plan, report));
  writeBoxPlots(plan, report.rows, dir / "boxplots.png");
  const std::string host = hostName(), date = nowText();
  core::writeFileAtomically(dir / "ompl_benchmark.log",
                            omplBenchmarkLog(plan, report.rows, plan.name, host, date));
  // per-start files for the first kMaxPlottedScenarios scenarios (generated layouts can be many)
  for (std::size_t s = 0; s < std::min(plan.scenarios.size(), kMaxPlottedScenarios); ++s) {
    for (const std::string& st : planStarts(plan, s)) {
      const std::string label = plan.scenarios[s].label + "_" + st;
      std::vector<EpisodeRow> sub;
      for (const EpisodeRow& r : report.rows)
        if (r.scenario == plan.scenarios[s].label && r.start == st) sub.push_back(r);
      core::writeFileAtomically(dir / "ompl" / (label + ".log"),
                                omplBenchmarkLog(plan, sub, plan.name + "_" + label, host, date));
      writePathsPlot(plan, s, st, report.rows, dir);
    }
  }
}

}  // namespace turf::apps
