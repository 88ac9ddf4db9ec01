// `turf lut ...`: colour-table tools around perception's trainer (paper sec. III.A, Fig. 3).
//   turf lut train [--frame F.png ...] --clicks clicks.csv [--clicks more.csv] --out lut.raw
//   turf lut info lut.raw
//   turf lut label --lut lut.raw --frame F.png --out labels.png
//   turf lut sample-sim [SCENARIO] --out DIR   (rendered frames + clicks from ground truth)
// After training, the table is checked against its own clicks: a table under which one class
// covers most of a training frame while clicks of other classes in that frame come out as that
// class (region growing flooded across a border) is refused unless --force.
// Clicks file, CSV (`frame,x,y,class,sign`, '#' comments, optional header) or YAML (a list of
// {frame, x, y, class, positive}); `frame` is a 0-based index into the --frame list or one of
// its file names; class is a colour-class name (green/field, white/line, orange/ball, goal,
// robot, obstacle); sign is +/- or positive/negative. Clicks are applied in file order and the
// table is rebuilt after each, exactly as the interactive tool does.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <map>
#include <memory>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "cli_util.hpp"
#include "turf/hal/yuyv.hpp"
#include "turf/perception/color_table.hpp"
#include "turf/perception/color_training.hpp"
#include "turf/perception/free_space.hpp"
#include "turf/perception/label_image.hpp"
#include "turf/scenarios/episode.hpp"
#include "turf/scenarios/match_run.hpp"
#include "turf/scenarios/scenario.hpp"
#include "turf/scenarios/yaml_reader.hpp"
#include "turf/world/world.hpp"

namespace turf::cli {

/// Registers `turf lut train|info|label`.
void addLutCommands(CLI::App& app);

namespace {

using perception::ColorTable;
using scenarios::ConfigError;

/// One training click.
struct Click {
  int frame = 0;
  int x = 0, y = 0;
  std::uint8_t class_bit = 0;
  bool positive = true;
  std::string where;  // file:line for messages
};

/// Parses "320x240".
void parseSize(const std::string& text, int& w, int& h) {
  char x = 0;
  std::istringstream in(text);
  if (!(in >> w >> x >> h) || x != 'x' || w <= 0 || h <= 0 || w % 2 != 0) {
    throw ConfigError("--size '" + text + "': expected WIDTHxHEIGHT with an even width");
  }
}

bool endsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

/// Loads a frame: raw YUYV (.yuyv/.yuv, needs the size) or any image OpenCV reads (as RGB).
hal::CameraFrame loadFrame(const std::string& path, const std::string& size) {
  hal::CameraFrame f;
  if (endsWith(path, ".yuyv") || endsWith(path, ".yuv")) {
    if (size.empty()) throw ConfigError(path + ": raw YUYV frames need --size WIDTHxHEIGHT");
    parseSize(size, f.width, f.height);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path + ": cannot open frame");
    f.yuyv.assign(std::istreambuf_iterator<char>(in), {});
    if (!f.wellFormed()) {
      throw ConfigError(path + ": " + std::to_string(f.yuyv.size()) + " bytes, expected " +
                        std::to_string(f.width * f.height * 2) + " for " + size + " YUYV");
    }
    return f;
  }
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw ConfigError(path + ": cannot read image");
  if (bgr.cols % 2 != 0) throw ConfigError(path + ": image width must be even for YUYV");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  f.width = rgb.cols;
  f.height = rgb.rows;
  const std::span<const std::uint8_t> bytes(rgb.ptr<std::uint8_t>(), rgb.total() * 3);
  f.yuyv = hal::rgbToYuyv(bytes, f.width, f.height);
  return f;
}

/// Frames named on the command line plus those a clicks file names by path (relative to that
/// clicks file), loaded once each.
struct FrameSet {
  std::vector<std::string> names;  // as given (--frame) or as written in a clicks file
  std::vector<std::string> paths;  // file to load
  std::size_t given = 0;           // the first `given` entries came from --frame
};

int frameIndex(const std::string& token, FrameSet& frames, const std::string& base_dir,
               const std::string& where) {
  for (std::size_t i = 0; i < frames.given; ++i) {
    if (frames.names[i] == token) return static_cast<int>(i);
  }
  try {
    std::size_t used = 0;
    const int i = std::stoi(token, &used);
    if (used == token.size()) {
      if (i >= 0 && i < static_cast<int>(frames.given)) return i;
      throw ConfigError(where + ": frame index " + token + " but only " +
                        std::to_string(frames.given) + " --frame files");
    }
  } catch (const std::invalid_argument&) {
  } catch (const std::out_of_range&) {
  }
  const std::filesystem::path p = std::filesystem::path(base_dir) / token;
  std::error_code ec;
  if (!std::filesystem::is_regular_file(p, ec)) {
    throw ConfigError(where + ": frame '" + token +
                      "' is neither a --frame file, an index, nor a "
                      "file next to the clicks file");
  }
  const std::string key = p.lexically_normal().string();
  for (std::size_t i = frames.given; i < frames.paths.size(); ++i) {
    if (frames.paths[i] == key) return static_cast<int>(i);
  }
  frames.names.push_back(token);
  frames.paths.push_back(key);
  return static_cast<int>(frames.names.size()) - 1;
}

std::uint8_t classBit(const std::string& name, const std::string& where) {
  const std::uint8_t bit = perception::color::bitFromName(name);
  if (bit == 0) {
    throw ConfigError(where + ": unknown class '" + name +
                      "' (known: green, white, orange, goal, robot, obstacle)");
  }
  return bit;
}

bool parseSign(const std::string& s, const std::string& where) {
  if (s == "+" || s == "positive" || s == "pos" || s == "1" || s == "true") return true;
  if (s == "-" || s == "negative" || s == "neg" || s == "0" || s == "false") return false;
  throw ConfigError(where + ": sign '" + s + "' is not +/- or positive/negative");
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

int parseInt(const std::string& s, const std::string& what, const std::string& where) {
  try {
    std::size_t used = 0;
    const int v = std::stoi(s, &used);
    if (used == s.size()) return v;
  } catch (const std::exception&) {
  }
  throw ConfigError(where + ": " + what + " '" + s + "' is not an integer");
}

std::vector<Click> readCsvClicks(const std::string& path, FrameSet& frames) {
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  std::ifstream in(path);
  if (!in) throw ConfigError(path + ": cannot open clicks file");
  std::vector<Click> clicks;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const std::string where = path + ":" + std::to_string(n);
    line = trim(line);
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) f.push_back(trim(cell));
    if (f.size() == 5 && f[0] == "frame") continue;  // header
    if (f.size() != 5) throw ConfigError(where + ": expected 5 fields frame,x,y,class,sign");
    Click c;
    c.where = where;
    c.frame = frameIndex(f[0], frames, base_dir, where);
    c.x = parseInt(f[1], "x", where);
    c.y = parseInt(f[2], "y", where);
    c.class_bit = classBit(f[3], where);
    c.positive = parseSign(f[4], where);
    clicks.push_back(c);
  }
  return clicks;
}

std::vector<Click> readYamlClicks(const std::string& path, FrameSet& frames) {
  const std::string base_dir = std::filesystem::path(path).parent_path().string();
  const YAML::Node root = scenarios::loadYamlFile(path, scenarios::kMaxScenarioBytes);
  if (!root.IsSequence()) throw ConfigError(path + ": expected a list of clicks");
  std::vector<Click> clicks;
  int k = 0;
  for (const YAML::Node& node : root) {
    if (!node.IsMap()) {
      throw ConfigError(path + ":" + std::to_string(node.Mark().line + 1) +
                        ": each click is a mapping {frame, x, y, class, positive}");
    }
    scenarios::Reader r(node, path, "[" + std::to_string(k++) + "]");
    Click c;
    c.where = r.where(node);
    c.frame = frameIndex(r.required<std::string>("frame"), frames, base_dir, c.where);
    c.x = r.required<int>("x");
    c.y = r.required<int>("y");
    c.class_bit = classBit(r.required<std::string>("class"), c.where);
    c.positive = r.optional<bool>("positive", true);
    r.finish();
    clicks.push_back(c);
  }
  return clicks;
}

/// Default region-grow threshold of `turf lut train`. The seed GUI's 14 lets a click on the
/// rendered goalposts (within 14 of the carpet's green in Y, U and V at their shaded edges) flood
/// the carpet, so the carpet comes out as goal; 8 keeps every class of the sample-sim renders
/// apart (README, "Colour tables").
constexpr int kDefaultTrainThreshold = 8;
/// A class covering more than this share of a training frame is checked against the clicks.
constexpr double kDominantShare = 0.5;

struct TrainArgs {
  std::vector<std::string> frames;
  std::string size;
  std::vector<std::string> clicks;
  std::string out;
  int threshold = kDefaultTrainThreshold;
  bool verbose = false;
  bool force = false;
};

/// What the trained table makes of its own training data.
struct TableCheck {
  std::map<std::uint8_t, std::pair<int, int>> agree;  // class -> (clicks labelled as it, clicks)
  std::vector<std::string> problems;                  // one line per flooded frame
};

TableCheck checkTable(const ColorTable& t, const std::vector<hal::CameraFrame>& frames,
                      const FrameSet& set, const std::vector<Click>& clicks) {
  TableCheck check;
  for (const Click& c : clicks) {
    if (!c.positive) continue;
    const hal::Yuv v = hal::yuvAt(frames[c.frame], c.x, c.y);
    auto& [ok, n] = check.agree[c.class_bit];
    ++n;
    ok += (t.classify(v.y, v.u, v.v) & c.class_bit) != 0;
  }
  for (std::size_t f = 0; f < frames.size(); ++f) {
    const hal::CameraFrame& frame = frames[f];
    std::map<std::uint8_t, long> count;
    for (int r = 0; r < frame.height; ++r)
      for (int col = 0; col < frame.width; ++col) {
        const hal::Yuv v = hal::yuvAt(frame, col, r);
        ++count[t.classify(v.y, v.u, v.v)];
      }
    const double pixels = static_cast<double>(frame.width) * frame.height;
    for (const auto& [bits, n] : count) {
      if (bits == 0 || n <= kDominantShare * pixels) continue;
      std::map<std::string, int> stolen;  // other classes' clicks labelled `bits`
      for (const Click& c : clicks) {
        if (c.frame != static_cast<int>(f) || !c.positive || (c.class_bit & bits)) continue;
        const hal::Yuv v = hal::yuvAt(frame, c.x, c.y);
        if (t.classify(v.y, v.u, v.v) & bits) ++stolen[perception::color::nameOfBit(c.class_bit)];
      }
      if (stolen.empty()) continue;
      std::string line = "'" + std::string(perception::color::nameOfBit(bits)) + "' covers " +
                         std::to_string(static_cast<int>(std::lround(100.0 * n / pixels))) +
                         "% of " + set.names[f] + " and takes clicks on";
      for (const auto& [name, k] : stolen) line += " " + name + " (" + std::to_string(k) + ")";
      check.problems.push_back(line);
    }
  }
  return check;
}

void train(const TrainArgs& a) {
  FrameSet set;
  set.names = a.frames;
  set.paths = a.frames;
  set.given = a.frames.size();
  std::vector<Click> clicks;
  for (const std::string& file : a.clicks) {
    const bool yaml = endsWith(file, ".yaml") || endsWith(file, ".yml");
    auto more = yaml ? readYamlClicks(file, set) : readCsvClicks(file, set);
    if (more.empty()) throw ConfigError(file + ": no clicks");
    clicks.insert(clicks.end(), more.begin(), more.end());
  }
  std::vector<hal::CameraFrame> frames;
  for (const auto& f : set.paths) frames.push_back(loadFrame(f, a.size));

  // the table is a function of the accumulated histograms, so rebuilding once at the end gives
  // the table the interactive tool shows after the last click
  perception::ColorTrainingParams params;
  params.threshold = a.threshold;
  params.rebuild_after_click = false;
  perception::ColorTrainer trainer(params);
  for (const Click& c : clicks) {
    const hal::CameraFrame& f = frames[c.frame];
    if (c.x < 0 || c.y < 0 || c.x >= f.width || c.y >= f.height) {
      throw ConfigError(c.where + ": click (" + std::to_string(c.x) + ", " + std::to_string(c.y) +
                        ") outside the " + std::to_string(f.width) + "x" +
                        std::to_string(f.height) + " frame");
    }
    const int n = trainer.addClick(f, c.x, c.y, c.class_bit, c.positive);
    if (a.verbose) {
      std::fprintf(stderr, "turf: %s %s%s at (%d, %d) of %s: %d pixels\n", c.where.c_str(),
                   c.positive ? "+" : "-", perception::color::nameOfBit(c.class_bit), c.x, c.y,
                   set.names[c.frame].c_str(), n);
    }
  }
  trainer.rebuild();

  const TableCheck check = checkTable(trainer.table(), frames, set, clicks);
  std::string agree = "turf: clicks labelled as their class:";
  for (const auto& [bit, on] : check.agree)
    agree += " " + std::string(perception::color::nameOfBit(bit)) + " " + std::to_string(on.first) +
             "/" + std::to_string(on.second);
  std::fprintf(stderr, "%s\n", agree.c_str());
  if (!check.problems.empty()) {
    std::string msg =
        "the trained table labels one class over most of a frame where clicks of "
        "other classes come out as it (region growing at threshold " +
        std::to_string(a.threshold) + " crossed a border):";
    const std::size_t shown = std::min<std::size_t>(check.problems.size(), 3);
    for (std::size_t i = 0; i < shown; ++i) msg += "\n  " + check.problems[i];
    if (check.problems.size() > shown)
      msg += "\n  ... and " + std::to_string(check.problems.size() - shown) + " more frames";
    msg += "\nlower --threshold (default " + std::to_string(kDefaultTrainThreshold) +
           ") or drop those clicks; --force writes the table anyway";
    if (!a.force) throw ConfigError(a.out + ": not written: " + msg);
    std::fprintf(stderr, "turf: warning: %s\n", msg.c_str());
  }
  trainer.table().save(a.out);
  std::fprintf(stderr, "turf: wrote %s (%zu clicks on %zu frames, threshold %d)\n", a.out.c_str(),
               clicks.size(), frames.size(), a.threshold);
}

void info(const std::string& path) {
  const ColorTable t = ColorTable::load(path);
  std::size_t labelled = 0;
  std::size_t per_bit[8] = {};
  for (std::size_t i = 0; i < ColorTable::kSize; ++i) {
    if (t[i] != 0) ++labelled;
    for (int b = 0; b < 8; ++b) per_bit[b] += (t[i] >> b) & 1;
  }
  std::printf(
      "%s: %zu of %zu entries labelled (each entry is one 4x4x4 YUV cell; the rest are "
      "unclassified, which counts as not free)\n",
      path.c_str(), labelled, ColorTable::kSize);
  for (int b = 0; b < 8; ++b) {
    if (per_bit[b] == 0) continue;
    std::printf("  %-8s (bit value %3u): %zu entries\n",
                perception::color::nameOfBit(static_cast<std::uint8_t>(1u << b)), 1u << b,
                per_bit[b]);
  }
  std::printf(
      "(a flat-shaded render shows each material in a few shades, so a few dozen entries "
      "cover it; a table trained on real camera images labels thousands)\n");
}

/// Display colour of a label bitmask (first set bit wins), RGB.
cv::Vec3b displayColour(std::uint8_t l) {
  using namespace perception::color;
  if (l & kOrange) return {255, 140, 0};
  if (l & kWhite) return {255, 255, 255};
  if (l & kGoal) return {230, 230, 0};
  if (l & kRobot) return {40, 80, 230};
  if (l & kGreen) return {0, 160, 0};
  if (l & kObstacle) return {90, 90, 90};
  return {0, 0, 0};
}

struct LabelArgs {
  std::string lut, frame, size, out;
  std::string contour;  // "", "histogram" or "clustering"
  bool no_legend = false;
};

/// Label colours in the order the legend shows them (first set bit wins, as displayColour).
constexpr std::pair<std::uint8_t, const char*> kLegend[] = {
    {perception::color::kGreen, "green: field"},
    {perception::color::kWhite, "white: line"},
    {perception::color::kOrange, "orange: ball"},
    {perception::color::kGoal, "goal"},
    {perception::color::kRobot, "robot"},
    {perception::color::kObstacle, "obstacle"},
    {0, "unclassified"}};

void label(const LabelArgs& a) {
  const ColorTable t = ColorTable::load(a.lut);
  const hal::CameraFrame f = loadFrame(a.frame, a.size);
  perception::LabelImage la, lb;
  perception::classify(t, f, la, lb);
  constexpr int kRowPx = 16, kPerRow = 4;
  const int legend_rows = a.no_legend ? 0 : (std::size(kLegend) + kPerRow - 1) / kPerRow;
  const int legend_px = legend_rows ? legend_rows * kRowPx + 4 : 0;
  cv::Mat img(la.height + legend_px, la.width, CV_8UC3, cv::Scalar(255, 255, 255));
  for (int r = 0; r < la.height; ++r)
    for (int c = 0; c < la.width; ++c) {
      const cv::Vec3b rgb = displayColour(la.at(c, r));
      img.at<cv::Vec3b>(r, c) = {rgb[2], rgb[1], rgb[0]};
    }
  const cv::Scalar contour_bgr(0, 0, 255);
  if (!a.contour.empty()) {
    // the free-space contour of label image B (default parameters, no horizon): per column a
    // red segment at the top of the free space, i.e. just below the lowest obstacle cell
    const auto method = perception::freeSpaceMethodFromName(a.contour);
    if (!method)
      throw ConfigError("--contour '" + a.contour + "': expected histogram or clustering");
    const perception::Contour c = perception::freeSpace(lb, *method);
    for (int col = 0; col < c.columns; ++col) {
      const int y = c.state[col] == perception::ColumnState::Free
                        ? 0
                        : std::min(la.height - 1, (c.boundary_row[col] + 1) * c.scale_px);
      cv::line(img, {col * c.scale_px, y}, {(col + 1) * c.scale_px - 1, y}, contour_bgr, 2);
    }
  }
  for (int i = 0; legend_rows && i < static_cast<int>(std::size(kLegend)); ++i) {
    const int cell_w = la.width / kPerRow;
    const cv::Point at((i % kPerRow) * cell_w + 3, la.height + 4 + (i / kPerRow) * kRowPx);
    const cv::Vec3b rgb = displayColour(kLegend[i].first);
    cv::rectangle(img, at, at + cv::Point(10, 10), cv::Scalar(rgb[2], rgb[1], rgb[0]), cv::FILLED);
    cv::rectangle(img, at, at + cv::Point(10, 10), cv::Scalar(0, 0, 0), 1);
    cv::putText(img, kLegend[i].second, at + cv::Point(14, 9), cv::FONT_HERSHEY_SIMPLEX, 0.3,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  if (legend_rows && !a.contour.empty()) {
    const cv::Point at(3 * (la.width / kPerRow) + 3, la.height + 4 + (legend_rows - 1) * kRowPx);
    cv::line(img, at + cv::Point(0, 5), at + cv::Point(10, 5), contour_bgr, 2);
    cv::putText(img, "contour", at + cv::Point(14, 9), cv::FONT_HERSHEY_SIMPLEX, 0.3,
                cv::Scalar(0, 0, 0), 1, cv::LINE_AA);
  }
  if (!cv::imwrite(a.out, img)) throw ConfigError(a.out + ": cannot write image");
  std::fprintf(stderr, "turf: wrote %s (label image A, %dx%d%s%s)\n", a.out.c_str(), la.width,
               la.height, a.contour.empty() ? "" : (", " + a.contour + " contour").c_str(),
               legend_rows ? ", legend below" : "");
}

/// Colour class trained for each ground-truth label of the renderer (Unknown stays unlabelled).
std::uint8_t classOfTruth(world::TruthLabel t) {
  using perception::color::kGoal;
  switch (t) {
    case world::TruthLabel::Field:
      return perception::color::kGreen;
    case world::TruthLabel::Line:
      return perception::color::kWhite;
    case world::TruthLabel::Ball:
      return perception::color::kOrange;
    case world::TruthLabel::Obstacle:
      return perception::color::kObstacle;
    case world::TruthLabel::Goalpost:
      return kGoal;
    case world::TruthLabel::Robot:
      return perception::color::kRobot;
    default:
      return 0;
  }
}

struct SampleArgs {
  std::string scenario;
  std::string camera;
  std::string out;
  std::uint64_t seed = 1;
  int poses = 8;
  int clicks_per_class = 2;
  std::vector<double> brightness{1.0};
};

/// A robot view for sampling: which robot of the world looks, where it stands (scenario frame)
/// and where its head looks.
struct View {
  int robot = 0;
  hal::Pose2 pose;
  double pan_rad, tilt_rad;
};

/// The world of a view: a match scenario's robots (all teams and movers, the viewer moved to the
/// view's pose), otherwise one robot at the view's pose plus the scenario's movers.
world::WorldSpec viewWorld(const scenarios::Scenario& s, const View& v) {
  if (!s.match) return scenarios::episodeWorld(s, v.pose);
  world::WorldSpec spec = scenarios::matchWorld(s);
  spec.robots.at(static_cast<std::size_t>(v.robot)).start = v.pose;
  return spec;
}

/// Renders one view: RGB frame and truth labels.
std::pair<world::RgbImage, world::TruthImage> renderView(const scenarios::Scenario& s,
                                                         const View& v, std::uint64_t seed) {
  const world::WorldSpec spec = viewWorld(s, v);
  world::World w(spec, seed);
  hal::Robot& robot = w.robot(v.robot);
  robot.activate();
  auto q = world::standingPosture(spec.model);
  q[hal::index(hal::JointId::HeadPan)] = v.pan_rad;
  q[hal::index(hal::JointId::HeadTilt)] = v.tilt_rad;
  hal::Commands cmd;
  for (int j = 0; j < hal::kJointCount; ++j) cmd.joints[j].position_rad = q[j];
  // let the servos reach the head angles (the other robots hold their standing posture)
  for (int k = 0; k < 60; ++k) {
    robot.read();
    robot.write(cmd);
    w.step();
  }
  return {w.renderCamera(v.robot), w.renderTruth(v.robot)};
}

/// Pixels whose (2r+1)^2 neighbourhood has one truth label, per label.
std::map<world::TruthLabel, std::vector<std::pair<int, int>>> interiorPixels(
    const world::TruthImage& t, int r) {
  std::map<world::TruthLabel, std::vector<std::pair<int, int>>> out;
  for (int y = r; y < t.height - r; ++y)
    for (int x = r; x < t.width - r; ++x) {
      const world::TruthLabel l = t.labels[static_cast<std::size_t>(y) * t.width + x];
      if (classOfTruth(l) == 0) continue;
      bool uniform = true;
      for (int dy = -r; dy <= r && uniform; ++dy)
        for (int dx = -r; dx <= r && uniform; ++dx)
          uniform = t.labels[static_cast<std::size_t>(y + dy) * t.width + x + dx] == l;
      if (uniform) out[l].emplace_back(x, y);
    }
  return out;
}

void sampleSim(const SampleArgs& a) {
  scenarios::Scenario s =
      a.scenario.empty() ? scenarios::defaultScenario() : scenarios::loadScenario(a.scenario);
  applyCameraFlag(s, a.camera);
  std::filesystem::create_directories(a.out);
  std::mt19937_64 rng(a.seed);
  // views: every named start (a match: every robot at its kick-off pose, looking from its own
  // head), then random poses of robot 0 away from posts and other robots
  std::vector<std::pair<int, hal::Pose2>> poses;
  std::vector<Eigen::Vector2d> occupied;
  for (const auto& post : s.world.posts) occupied.push_back(post.position_m);
  if (s.match) {
    for (std::size_t i = 0; i < s.match->robots.size(); ++i) {
      poses.emplace_back(static_cast<int>(i), s.match->robots[i].kickoff);
      if (i > 0) occupied.push_back(s.match->robots[i].kickoff.position());
    }
  } else {
    for (const auto& [name, pose] : s.starts) poses.emplace_back(0, pose);
  }
  for (const auto& m : s.movers) occupied.push_back(m.start.position());
  const std::size_t fixed = poses.size();
  // a match: anywhere on the field, any heading; otherwise the slalom course, facing forward
  const double half_l = 0.5 * s.world.field.length_m - 0.5;
  const double half_w = 0.5 * s.world.field.width_m - 0.5;
  std::uniform_real_distribution<double> ux(s.match ? -half_l : -0.3, s.match ? half_l : 2.8),
      uy(s.match ? -half_w : -1.4, s.match ? half_w : 1.4),
      uh(s.match ? -3.1416 : -0.7, s.match ? 3.1416 : 0.7);
  while (poses.size() < fixed + static_cast<std::size_t>(a.poses)) {
    const hal::Pose2 p{ux(rng), uy(rng), uh(rng)};
    bool clear = true;
    for (const auto& o : occupied) clear &= (o - p.position()).norm() > 0.35;
    if (clear) poses.emplace_back(0, p);
  }
  // head tilts: the agents' default (5 deg, with the torso's lean the camera looks 25 deg down)
  // and three steeper ones toward the feet
  const double tilts[] = {0.09, 0.25, 0.55, 0.85};
  const double pans[] = {-0.5, 0.0, 0.5};

  std::ofstream clicks(std::filesystem::path(a.out) / "clicks.csv");
  clicks << "# made by: turf lut sample-sim " << (a.scenario.empty() ? "" : a.scenario + " ")
         << "--out " << a.out << " --seed " << a.seed << " --poses " << a.poses << "\n";
  clicks << "frame,x,y,class,sign\n";
  int frame_count = 0, click_count = 0;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (double tilt : tilts) {
      for (double pan : pans) {
        const auto [rgb, truth] =
            renderView(s, {poses[i].first, poses[i].second, pan, tilt}, a.seed + i);
        const auto interior = interiorPixels(truth, 2);
        for (double gain : a.brightness) {
          char name[64];
          std::snprintf(name, sizeof name, "view%02zu_t%02d_p%+03d_b%03d.png", i,
                        static_cast<int>(std::lround(tilt * 100)),
                        static_cast<int>(std::lround(pan * 100)),
                        static_cast<int>(std::lround(gain * 100)));
          cv::Mat img(rgb.height, rgb.width, CV_8UC3);
          for (int y = 0; y < rgb.height; ++y)
            for (int x = 0; x < rgb.width; ++x) {
              const std::uint8_t* p = &rgb.rgb[(static_cast<std::size_t>(y) * rgb.width + x) * 3];
              for (int ch = 0; ch < 3; ++ch) {
                img.at<cv::Vec3b>(y, x)[2 - ch] =
                    static_cast<std::uint8_t>(std::clamp(std::lround(p[ch] * gain), 0L, 255L));
              }
            }
          if (!cv::imwrite((std::filesystem::path(a.out) / name).string(), img)) {
            throw ConfigError(a.out + "/" + name + ": cannot write frame");
          }
          ++frame_count;
          for (const auto& [label, pixels] : interior) {
            std::vector<std::pair<int, int>> pick;
            std::sample(pixels.begin(), pixels.end(), std::back_inserter(pick), a.clicks_per_class,
                        rng);
            for (const auto& [x, y] : pick) {
              clicks << name << ',' << x << ',' << y << ','
                     << perception::color::nameOfBit(classOfTruth(label)) << ",+\n";
              ++click_count;
            }
          }
        }
      }
    }
  }
  std::fprintf(stderr, "turf: wrote %d frames and %d clicks to %s/clicks.csv\n", frame_count,
               click_count, a.out.c_str());
}

/// Runs a command body; colour-table errors are user-input errors (exit 2 via ConfigError).
template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const perception::ColorTableError& e) {
    throw ConfigError(e.what());
  }
}

}  // namespace

void addLutCommands(CLI::App& app) {
  CLI::App* lut = app.add_subcommand("lut", "Colour lookup tables (train, inspect, apply)");
  lut->require_subcommand(1);

  auto t = std::make_shared<TrainArgs>();
  CLI::App* train_cmd = lut->add_subcommand(
      "train",
      "Train a colour table from clicks on frames (the paper's Fig. 3 tool, batch).\n"
      "Clicks CSV: frame,x,y,class,sign per line ('#' comments, optional header); frame = a\n"
      "--frame index or name, or a file next to the clicks file; class = green|white|orange|\n"
      "goal|robot|obstacle; sign = + or -. The table is checked against its clicks and refused\n"
      "when one class floods a frame.\n"
      "Example: turf lut train --clicks build/lut_training/slalom/clicks.csv --out my.lut");
  train_cmd->add_option("--frame", t->frames,
                        "Frame file (PNG/JPEG, or raw .yuyv with --size); repeat. Frames may also "
                        "be named in the clicks file by path relative to it");
  train_cmd->add_option("--size", t->size, "Size of raw YUYV frames, e.g. 320x240");
  train_cmd
      ->add_option("--clicks", t->clicks,
                   "Clicks file (.csv: frame,x,y,class,sign or .yaml); repeat to combine")
      ->required();
  train_cmd->add_option("--out", t->out, "Colour table to write (262,144 bytes)")->required();
  train_cmd->add_option("--threshold", t->threshold, "Region-grow threshold per channel")
      ->check(CLI::Range(0, 128))
      ->capture_default_str();
  train_cmd->add_flag("--verbose", t->verbose, "Print every click and its region size");
  train_cmd->add_flag("--force", t->force,
                      "Write the table even when the check finds a class flooding a frame");
  train_cmd->callback([t] { guarded([&] { train(*t); }); });

  auto path = std::make_shared<std::string>();
  CLI::App* info_cmd = lut->add_subcommand("info", "Print how many entries each class holds");
  info_cmd->add_option("lut", *path, "Colour table file")->required();
  info_cmd->callback([path] { guarded([&] { info(*path); }); });

  auto l = std::make_shared<LabelArgs>();
  CLI::App* label_cmd =
      lut->add_subcommand("label", "Classify one frame and save label image A as PNG");
  label_cmd->add_option("--lut", l->lut, "Colour table file")->required();
  label_cmd->add_option("--frame", l->frame, "Frame file (PNG/JPEG or raw .yuyv with --size)")
      ->required();
  label_cmd->add_option("--size", l->size, "Size of a raw YUYV frame");
  label_cmd->add_option("--out", l->out, "PNG to write (label image A with a colour legend below)")
      ->required();
  label_cmd->add_option("--contour", l->contour,
                        "Also draw the free-space contour of label image B (red: the top of the "
                        "free space per column): histogram or clustering");
  label_cmd->add_flag("--no-legend", l->no_legend,
                      "Write the bare label image (frame size, no legend strip)");
  label_cmd->callback([l] { guarded([&] { label(*l); }); });

  auto sa = std::make_shared<SampleArgs>();
  CLI::App* sample_cmd = lut->add_subcommand(
      "sample-sim",
      "Render training frames of a scenario and pick clicks from the ground-truth "
      "labels (interior pixels of each class), for `turf lut train`.\n"
      "A match scenario renders every robot's view from its kick-off pose, with all teams.\n"
      "Example: turf lut sample-sim scenarios/slalom.yaml --out build/lut_training/slalom");
  sample_cmd->add_option("scenario", sa->scenario, "Scenario file. Default: the embedded slalom");
  sample_cmd->add_option("--out", sa->out, "Directory for the frames and clicks.csv")->required();
  sample_cmd->add_option("--camera", sa->camera, kCameraHelp);
  sample_cmd->add_option("--seed", sa->seed, "Seed of the random views and clicks")
      ->capture_default_str();
  sample_cmd->add_option("--poses", sa->poses, "Random robot poses besides the named starts")
      ->check(CLI::Range(0, 1000))
      ->capture_default_str();
  sample_cmd->add_option("--clicks-per-class", sa->clicks_per_class, "Clicks per class and frame")
      ->check(CLI::Range(1, 100))
      ->capture_default_str();
  sample_cmd->add_option("--brightness", sa->brightness, "Brightness gains of the saved copies")
      ->check(CLI::Range(0.1, 4.0));
  sample_cmd->callback([sa] { guarded([&] { sampleSim(*sa); }); });
}

}  // namespace turf::cli
