// `turf replay FILE.mcap [SCENARIO] [--lut FILE]` (issue 14 item 6): feeds a recording's camera
// stream (/robotN/camera_raw, YUYV as the robot delivered it) and joint stream
// (/robotN/proprioception) back through the perception pipeline offline, and compares each
// frame's contour with the one the live agent published (/robotN/telemetry). The pipeline is
// rebuilt from the recording's "turf.run" metadata (scenario, start, seed, table) unless a
// scenario or table is given. Exit 0 when every contour is equal, 1 when one differs.
#include <cstdio>
#include <map>

#include "cli_util.hpp"
#include "commands.hpp"
#include "turf/agents/vision.hpp"
#include "turf/monitor/foxglove.hpp"
#include "turf/monitor/mcap.hpp"

namespace turf::cli {
namespace {

struct ReplayArgs {
  std::string file;
  std::string scenario;
  std::string lut;
};

std::string meta(const monitor::McapFile& f, const std::string& key) {
  const auto m = f.metadata.find("turf.run");
  if (m == f.metadata.end()) return "";
  const auto v = m->second.find(key);
  return v == m->second.end() ? "" : v->second;
}

/// Replays robot `r`; returns the number of frames whose contour differs.
int replayRobot(const monitor::McapFile& f, int r, agents::VisionPipeline& vision) {
  const std::string p = "/robot" + std::to_string(r);
  const monitor::McapChannel* raw = f.channel(p + "/camera_raw");
  const monitor::McapChannel* pro = f.channel(p + "/proprioception");
  const monitor::McapChannel* tel = f.channel(p + "/telemetry");
  if (!raw || !pro || !tel)
    throw core::ConfigError("replay: no " + p + " camera/joint/telemetry channels");
  std::vector<const monitor::McapMessage*> frames, joints;
  std::map<long long, nlohmann::json> live;  // frame sequence -> {contour, contour_state}
  for (const auto& m : f.messages) {
    if (m.channel_id == raw->id)
      frames.push_back(&m);
    else if (m.channel_id == pro->id)
      joints.push_back(&m);
    else if (m.channel_id == tel->id) {
      nlohmann::json j = nlohmann::json::parse(m.data);
      if (j.value("frame_sequence", -1LL) >= 0) live[j["frame_sequence"].get<long long>()] = j;
    }
  }
  if (frames.size() != joints.size())
    throw core::ConfigError("replay: " + p + ": " + std::to_string(frames.size()) + " frames but " +
                            std::to_string(joints.size()) + " joint samples");
  int equal = 0, differ = 0;
  for (std::size_t k = 0; k < frames.size(); ++k) {
    const nlohmann::json im = nlohmann::json::parse(frames[k]->data);
    const nlohmann::json jo = nlohmann::json::parse(joints[k]->data);
    hal::CameraFrame frame;
    frame.width = im.at("width").get<int>();
    frame.height = im.at("height").get<int>();
    const std::string bytes = monitor::base64Decode(im.at("data").get<std::string>());
    frame.yuyv.assign(bytes.begin(), bytes.end());
    frame.stamp_s = monitor::fromFoxTime(im.at("timestamp"));
    frame.sequence = jo.at("frame_sequence").get<std::uint64_t>();
    const auto& in = jo.at("intrinsics");
    frame.intrinsics = {in.at("fx").get<double>(), in.at("fy").get<double>(),
                        in.at("cx").get<double>(), in.at("cy").get<double>()};
    if (!frame.wellFormed())
      throw core::ConfigError("replay: " + p + ": malformed frame " + std::to_string(k));
    std::array<double, hal::kJointCount> q{};
    const auto& js = jo.at("joints");
    for (int i = 0; i < hal::kJointCount && i < static_cast<int>(js.size()); ++i)
      q[i] = js[i].get<double>();
    vision.process(frame, q);
    const auto it = live.find(static_cast<long long>(frame.sequence));
    if (it == live.end()) continue;
    nlohmann::json states = nlohmann::json::array();
    for (auto s : vision.last().contour.state) states.push_back(static_cast<int>(s));
    const bool same = it->second["contour"] == nlohmann::json(vision.last().contour.boundary_row) &&
                      it->second["contour_state"] == states;
    (same ? equal : differ)++;
    if (!same && differ <= 3)
      std::fprintf(stderr, "turf: replay: %s frame %llu: contour differs from the live run\n",
                   p.c_str(), static_cast<unsigned long long>(frame.sequence));
  }
  std::printf(
      "replay %s: %zu frames through the pipeline, contours equal to the live run: %d, differ: "
      "%d\n",
      p.c_str(), frames.size(), equal, differ);
  return differ;
}

void replay(const ReplayArgs& a) {
  monitor::McapFile f;
  try {
    f = monitor::readMcap(a.file);
  } catch (const monitor::McapError& e) {
    throw core::ConfigError(e.what());
  }
  const std::string scenario = a.scenario.empty() ? meta(f, "scenario") : a.scenario;
  const scenarios::Scenario s = loadScenarioArg(scenario);
  const std::string lut = a.lut.empty() ? meta(f, "lut") : a.lut;
  const std::string seed = meta(f, "seed").empty() ? "1" : meta(f, "seed");
  const agents::AgentConfig c = scenarios::makeAgentConfig(
      s, scenarios::findStart(s, meta(f, "start")), agentOverrides(meta(f, "planner"), {}, lut),
      scenarios::parseSeed(seed, "seed"));
  if (!c.vision.enabled) throw core::ConfigError("replay: the scenario's agent has vision off");
  int differ = 0, robots = 0;
  for (int r = 0; f.channel("/robot" + std::to_string(r) + "/camera_raw"); ++r, ++robots) {
    agents::VisionPipeline vision(c.vision, c.model.body);
    differ += replayRobot(f, r, vision);
  }
  if (robots == 0)
    throw core::ConfigError("replay: " + a.file + " has no /robotN/camera_raw channel");
  if (!f.complete)
    std::fprintf(stderr, "turf: replay: %s is truncated (no summary/footer)\n", a.file.c_str());
  if (differ > 0)
    throw std::runtime_error(std::to_string(differ) + " contours differ from the live run");
}

}  // namespace

void addReplayCommand(CLI::App& app) {
  auto a = std::make_shared<ReplayArgs>();
  CLI::App* cmd = app.add_subcommand(
      "replay",
      "Feed a recording's camera and joint streams back through the perception pipeline "
      "offline and compare the contours with the live run's.\nExample: turf replay out/run.mcap");
  cmd->add_option("file", a->file, "Recording (turf run/match/hw run --record FILE.mcap)")
      ->required();
  cmd->add_option("scenario", a->scenario, "Scenario (default: the one the recording names)");
  cmd->add_option("--lut", a->lut, "Colour table (default: the recording's)");
  cmd->callback([a] { replay(*a); });
}

}  // namespace turf::cli
